// Second-order gimbal actuator (paper Sec. 3.2, scenario 3):
//   delta_act'' = wn^2 (delta_cmd - delta_act) - 2 zeta wn delta_act'.
#pragma once

namespace unthrottled {

struct Actuator {
  double natural_frequency = 50.0;  ///< wn, rad/s
  double damping = 0.7;             ///< zeta, dimensionless
};

/// delta_act'' for commanded angle `command` (rad), angle `angle` and rate `rate`.
inline double actuator_acceleration(const Actuator& act, double command, double angle,
                                    double rate) {
  const double wn = act.natural_frequency;
  return wn * wn * (command - angle) - 2.0 * act.damping * wn * rate;
}

}  // namespace unthrottled
