// Re-planning a spatial solid-motor landing in flight, after ignition: the planar
// motor_replan.h's rest of the burn (remaining_curve of the estimated motor) posed to the
// spatial planner, its ignition fixed at the re-plan's own t = 0 (no coast left, so the
// planner's coast needs no principal-axis body rates: spatial_motor_phase.h).
#pragma once

#include <memory>

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/guidance/spatial_thrust_estimator.h"
#include "unthrottled/planner/spatial_plan.h"

namespace unthrottled::spatial {

/// The motor the estimate describes in flight time: `nominal`'s curve scaled by k and
/// stretched by s, lit at `ignition_time` (unthrottled::estimated_motor).
std::shared_ptr<const Motor> estimated_motor(const Motor& nominal, const ForceEstimate& estimate,
                                             double ignition_time);

/// The rest of `problem`'s landing from flight time t_active (after ignition): its motor
/// estimated_motor cut at t_active (remaining_curve), the vehicle the loaded one at t_active
/// (mass, inertia, the thrust there, the estimated force), ignition fixed at t = 0. The
/// caller sets the initial state and the time bounds.
PlanProblem remaining_motor_problem(const PlanProblem& problem, const ForceEstimate& estimate,
                                    double ignition_time, double t_active);

}  // namespace unthrottled::spatial
