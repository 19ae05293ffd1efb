// Re-planning a solid-motor landing in flight, after ignition: the rest of the burn with
// the nominal thrust curve scaled by the estimated thrust scale k, stretched in time by the
// estimated burn-time stretch s and lit at the estimated
// ignition time, posed to the planner as a motor problem whose ignition is the re-plan's
// own t = 0 (the coast is over; the ignition time is fixed there).
#pragma once

#include <memory>

#include "unthrottled/guidance/thrust_estimator.h"
#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/propulsion.h"

namespace unthrottled {

/// The part of `curve` from tau0 s after ignition on as a curve of its own (its tau = 0 at
/// tau0; 0 <= tau0 < burn time): a first point (0, T(tau0)) (a step at its ignition), then
/// the later knots shifted by -tau0; its propellant and motor mass reduced by what burned
/// by tau0, m_prop I(tau0) / I_total, so its m(tau) for the vehicle's mass at tau0 is the
/// original's m(tau0 + tau) (and J(tau), with the inertia scaled with the mass).
ThrustCurve remaining_curve(const ThrustCurve& curve, double tau0);

/// The motor the estimate describes in flight time: `nominal`'s curve scaled by k and
/// stretched in time by s as the dispersion draws a motor (disperse, sim/motor.h), lit at
/// `ignition_time`.
std::shared_ptr<const Motor> estimated_motor(const Motor& nominal, const ModelEstimate& estimate,
                                             double ignition_time);

/// The rest of `problem`'s landing from flight time t_active (after ignition): its motor
/// estimated_motor(k, s, ignition_time) cut at t_active (remaining_curve), the vehicle the
/// loaded one at t_active (mass, inertia, the thrust there, the estimated force), ignition
/// fixed at t = 0 of the new plan (ignition_time_min = ignition_time_max = 0). The caller
/// sets the initial state and the time bounds.
PlanProblem remaining_motor_problem(const PlanProblem& problem, const ModelEstimate& estimate,
                                    double ignition_time, double t_active);

/// The touchdown vz a weak motor's landing may take where the plan's window leaves it none
/// (a solid motor cannot be throttled up): any touchdown the criteria accept, with a tenth
/// of their speed bound left for tracking, vz >= -kWidenedTouchdownSpeedFraction x
/// speed_max.
inline constexpr double kWidenedTouchdownSpeedFraction = 0.9;

/// `settings` with the touchdown vz window widened down to -kWidenedTouchdownSpeedFraction x
/// speed_max (m/s, the criteria's speed bound; a window already wider is kept). The first
/// fallback of the oracle's truth plan and of the guided re-plans.
PlannerSettings widened_touchdown_window(PlannerSettings settings, double speed_max);

/// The last fallback where even the widened window has no landing: any touchdown the
/// criteria accept with 2 % of their speed bound left for tracking, vz >=
/// -kLastResortTouchdownSpeedFraction x speed_max (docs/results.md: how it was chosen).
inline constexpr double kLastResortTouchdownSpeedFraction = 0.98;

/// `settings` with the touchdown vz window widened down to -kLastResortTouchdownSpeedFraction
/// x speed_max (a window already wider is kept).
PlannerSettings last_resort_touchdown_window(PlannerSettings settings, double speed_max);

}  // namespace unthrottled
