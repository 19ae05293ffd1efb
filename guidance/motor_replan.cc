#include "unthrottled/guidance/motor_replan.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace unthrottled {

ThrustCurve remaining_curve(const ThrustCurve& curve, double tau0) {
  const CurveTable table(curve);
  if (!(tau0 >= 0.0 && tau0 < table.burn_time()))
    throw std::invalid_argument("remaining_curve: tau0 outside [0, burn time)");
  ThrustCurve out = curve;
  out.points.clear();
  out.points.push_back({0.0, table.thrust(tau0)});
  const std::vector<double>& times = table.knot_time();
  const std::vector<double>& thrusts = table.knot_thrust();
  for (std::size_t k = 0; k < times.size(); ++k)
    if (times[k] > tau0) out.points.push_back({times[k] - tau0, thrusts[k]});
  const double burnt = curve.propellant_mass * table.impulse(tau0) / table.total_impulse();
  out.propellant_mass -= burnt;
  out.loaded_mass -= burnt;
  return out;
}

std::shared_ptr<const Motor> estimated_motor(const Motor& nominal, double thrust_scale,
                                             double burn_time_stretch, double ignition_time) {
  const MotorDispersion drawn{thrust_scale, burn_time_stretch, 0.0};
  return std::make_shared<const Motor>(disperse(nominal.curve(), drawn), ignition_time,
                                       nominal.scale_inertia());
}

std::shared_ptr<const Motor> estimated_motor(const Motor& nominal, const ModelEstimate& estimate,
                                             double ignition_time) {
  return estimated_motor(nominal, estimate.thrust_scale, estimate.burn_time_stretch, ignition_time);
}

PlanProblem remaining_motor_problem(const PlanProblem& problem, const ModelEstimate& estimate,
                                    double ignition_time, double t_active) {
  if (!problem.motor) throw std::invalid_argument("remaining_motor_problem: no motor");
  const auto motor = estimated_motor(*problem.motor, estimate, ignition_time);
  PlanProblem out = problem;
  Vehicle now = motor->vehicle_at(problem.vehicle, t_active);
  now.force_x = estimate.force[0];
  now.force_z = estimate.force[1];
  out.vehicle = now;
  out.motor = Motor(remaining_curve(motor->curve(), t_active - ignition_time), 0.0,
                    motor->scale_inertia());
  out.settings.ignition_time_min = out.settings.ignition_time_max = 0.0;
  return out;
}

namespace {

PlannerSettings touchdown_window_down_to(PlannerSettings settings, double speed_fraction,
                                         double speed_max, const char* caller) {
  if (!(speed_max > 0.0)) throw std::invalid_argument(std::string(caller) + ": speed_max > 0 required");
  settings.touchdown_vz_min = std::min(settings.touchdown_vz_min, -speed_fraction * speed_max);
  return settings;
}

}  // namespace

PlannerSettings widened_touchdown_window(PlannerSettings settings, double speed_max) {
  return touchdown_window_down_to(settings, kWidenedTouchdownSpeedFraction, speed_max,
                                  "widened_touchdown_window");
}

PlannerSettings last_resort_touchdown_window(PlannerSettings settings, double speed_max) {
  return touchdown_window_down_to(settings, kLastResortTouchdownSpeedFraction, speed_max,
                                  "last_resort_touchdown_window");
}

}  // namespace unthrottled
