// The spreads of a Monte Carlo campaign (the scenario's `dispersions:` section) and the
// touchdown criteria a dispersed landing is judged by. Every spread is a 1-sigma value of
// a normal draw truncated at `truncation_sigma`, except the control delay (uniform on
// [0, delay_max]). Relative spreads scale the nominal value: p = p_nom (1 + sigma n).
// SI units, angles in radians (the YAML file uses degrees).
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "unthrottled/campaign/motor_dispersion.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

/// What makes a touchdown a success: every bound must hold at the touchdown instant.
struct TouchdownCriteria {
  double position_error_max = 0.5;  ///< m, |px - target px|
  double speed_max = 1.0;           ///< m/s, |(vx, vz)|
  double tilt_max = 0.17453292519943295;  ///< rad, |theta| (10 deg)
};

/// A final state measured against the criteria: position error |px - target px|, speed
/// |(vx, vz)|, tilt |theta| and whether all three are within their bounds (a success when
/// the flight also stopped at touchdown).
struct TouchdownJudgement {
  double position_error = 0.0;  ///< m
  double speed = 0.0;           ///< m/s
  double tilt = 0.0;            ///< rad
  bool within = false;
};

inline TouchdownJudgement judge_touchdown(const State& xf, double target_px,
                                          const TouchdownCriteria& c) {
  TouchdownJudgement j;
  j.position_error = std::abs(xf[state::kPx] - target_px);
  j.speed = std::hypot(xf[state::kVx], xf[state::kVz]);
  j.tilt = std::abs(xf[state::kTheta]);
  j.within = j.position_error <= c.position_error_max && j.speed <= c.speed_max &&
             j.tilt <= c.tilt_max;
  return j;
}

/// The model the truth vehicle is flown with in a campaign.
enum class DispersedModel { kFull, kActuator };

struct Dispersions {
  double thrust_scale = 0.01;     ///< relative 1-sigma of T (truth), -
  double mass_scale = 0.01;       ///< relative 1-sigma of m
  double inertia_scale = 0.05;    ///< relative 1-sigma of J
  double lever_arm_scale = 0.02;  ///< relative 1-sigma of l
  /// Absolute 1-sigma of each initial state component (px, pz, vx, vz, theta, q).
  State initial_state = (State() << 0.1, 0.1, 0.05, 0.05, 0.017453292519943295,
                         0.017453292519943295).finished();
  double actuator_natural_frequency_scale = 0.1;  ///< relative 1-sigma of wn
  double actuator_damping_scale = 0.1;            ///< relative 1-sigma of zeta
  double misalignment = 0.0034906585039886592;    ///< rad, 1-sigma gimbal bias (0.2 deg)
  Eigen::Vector2d wind_force{0.1, 0.05};  ///< N, 1-sigma constant force along x and z
  /// 1-sigma white noise added to each component of the state the law sees, drawn anew
  /// at every control (RK4) step.
  State sensor_noise = (State() << 0.005, 0.005, 0.005, 0.005, 0.0017453292519943296,
                        0.0087266462599716477).finished();
  double delay_max = 0.01;        ///< s, control delay drawn uniformly in [0, delay_max]
  double truncation_sigma = 3.0;  ///< normal draws are clipped to +/- this many sigma
  // A solid motor's (used only when the law has a motor; sim/motor.h `disperse`):
  double motor_thrust_scale = 0.02;   ///< relative 1-sigma of T(t) (the impulse scales with it)
  double burn_time_stretch = 0.02;    ///< relative 1-sigma of the burn time, same impulse
  double ignition_delay = 0.02;       ///< s, 1-sigma of (actual - commanded) ignition time
  DispersedModel model = DispersedModel::kFull;  ///< kActuator needs the scenario's actuator
  TouchdownCriteria touchdown;
};

/// The motor's three spreads of `d`.
inline MotorSpreads motor_spreads(const Dispersions& d) {
  return {d.motor_thrust_scale, d.burn_time_stretch, d.ignition_delay};
}

/// `d` with every spread zero (nominal truth, ideal gimbal, no noise or delay), its
/// truncation and touchdown criteria kept: a campaign run then flies the nominal draw.
inline Dispersions without_spreads(Dispersions d) {
  d.thrust_scale = d.mass_scale = d.inertia_scale = d.lever_arm_scale = 0.0;
  d.initial_state.setZero();
  d.actuator_natural_frequency_scale = d.actuator_damping_scale = 0.0;
  d.misalignment = 0.0;
  d.wind_force.setZero();
  d.sensor_noise.setZero();
  d.delay_max = 0.0;
  d.motor_thrust_scale = d.burn_time_stretch = d.ignition_delay = 0.0;
  d.model = DispersedModel::kFull;
  return d;
}

}  // namespace unthrottled
