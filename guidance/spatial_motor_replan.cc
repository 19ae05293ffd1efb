#include "unthrottled/guidance/spatial_motor_replan.h"

#include <stdexcept>

namespace unthrottled::spatial {

std::shared_ptr<const Motor> estimated_motor(const Motor& nominal, const ForceEstimate& estimate,
                                             double ignition_time) {
  return unthrottled::estimated_motor(nominal, estimate.thrust_scale, estimate.burn_time_stretch, ignition_time);
}

PlanProblem remaining_motor_problem(const PlanProblem& problem, const ForceEstimate& estimate,
                                    double ignition_time, double t_active) {
  if (!problem.motor) throw std::invalid_argument("remaining_motor_problem: no motor");
  const auto motor = estimated_motor(*problem.motor, estimate, ignition_time);
  PlanProblem out = problem;
  out.vehicle = vehicle_at(*motor, problem.vehicle, t_active);
  out.vehicle.force = estimate.force;
  out.motor = Motor(remaining_curve(motor->curve(), t_active - ignition_time), 0.0, motor->scale_inertia());
  out.settings.ignition_time_min = out.settings.ignition_time_max = 0.0;
  return out;
}

}  // namespace unthrottled::spatial
