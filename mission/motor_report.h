// What a solid motor's thrust curve offers a lander (the `motor` command): total impulse,
// burn time, average and peak thrust of a RASP `.eng` motor; with a scenario (its vehicle
// mass taken as the loaded mass at ignition, its gravity and delta_max) also the
// thrust-to-weight range over the burn with the mass depletion, and the time intervals in
// which the oscillation can hold hover, 1 < T(t) / (m(t) g) < 1 / a(delta_max) (eq. 29),
// found exactly on the curve. motor_json is the file `motor --json` prints.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/motor.h"

namespace unthrottled {

/// The certification burn time: thrust at or above 5 % of the peak (NFPA 1125).
inline constexpr double kBurnThresholdFraction = 0.05;

/// The motor on the scenario's vehicle.
struct MotorVehicleAnalysis {
  std::string scenario;
  double loaded_mass = 0.0;   ///< kg at ignition, motor included
  double burnout_mass = 0.0;  ///< kg
  double gravity = 0.0;       ///< m/s^2
  double delta_max = 0.0;     ///< rad
  ThrustFactorModel factor = ThrustFactorModel::kPaper;
  double hover_tw_max = 0.0;  ///< 1 / a(delta_max)
  RatioRange tw_range;        ///< over the 5 % burn window
  std::vector<TimeInterval> hover;
  double hover_time = 0.0;    ///< s, total of `hover`
};

/// "paper" or "bessel", the word of controller.thrust_factor.
const char* thrust_factor_name(ThrustFactorModel m);

/// Throws InputError when the vehicle's mass does not exceed the propellant mass.
MotorVehicleAnalysis analyse_motor_vehicle(const ThrustCurve& curve, const Scenario& s,
                                           const TimeInterval& burn_window);

/// The motor's report with the curve's knots and 400 uniform samples over the burn (plus
/// the knots and the hover interval ends); `vehicle` adds the vehicle's fields and, per
/// sample, m(t) and T/W.
nlohmann::ordered_json motor_json(const std::string& file, const ThrustCurve& curve,
                                  const TimeInterval& burn_window,
                                  const MotorVehicleAnalysis* vehicle);

}  // namespace unthrottled
