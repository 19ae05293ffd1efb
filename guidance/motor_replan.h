// Re-planning a solid-motor landing in flight, after ignition: the rest of the burn with
// the nominal thrust curve scaled by the estimated thrust scale k, stretched in time by the
// estimated burn-time stretch s and lit at the estimated
// ignition time, posed to the planner as a motor problem whose ignition is the re-plan's
// own t = 0 (the coast is over; the ignition time is fixed there).
#pragma once

#include <algorithm>
#include <cmath>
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
std::shared_ptr<const Motor> estimated_motor(const Motor& nominal, double thrust_scale,
                                             double burn_time_stretch, double ignition_time);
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

/// A re-plan solved in the widened touchdown vz window is tried once more, from the same
/// guess, with vz >= -kSoftTouchdownSpeedFraction x speed_max, and that plan flown where it
/// solves: the widened plans touch down at the window's edge (the centered objective keeps
/// thrust to shed), 0.1 x speed_max inside the criteria, less than the burn's tail can be off
/// by (the re-plans extrapolate the early thrust ratio); it lands more of the solid campaign
/// (montecarlo solid_landing_guided.yaml; docs/results.md).
inline constexpr double kSoftTouchdownSpeedFraction = 0.7;

/// While no re-plan of the flight has solved, the reference is the pre-flight plan's, made
/// for the commanded ignition; a motor lit early may leave its re-plans no landing even in
/// the widened window. Such a re-plan is solved once more with any touchdown the criteria
/// accept (last_resort_touchdown_window), allowed this many times max_iterations: a cold
/// start in that window needs more than max_iterations (window --guided of
/// solid_landing_guided.yaml; docs/results.md).
inline constexpr double kLastResortIterationFactor = 2.5;

/// What a motor re-plan's fallbacks need from the flight.
struct MotorReplanFallbacks {
  double speed_max = 0.0;           ///< m/s, the touchdown criteria's speed bound
  double plan_vz_min = 0.0;         ///< m/s, the pre-flight plan's touchdown vz_min
  bool on_pre_flight_plan = false;  ///< no re-plan of the flight has solved yet
};

/// The fallbacks of a solid-motor re-plan whose first solve gave `result` (planar
/// in_flight_guidance.h, spatial spatial_guidance.h; one copy for both models): where it did
/// not solve and the flight has not widened yet (*widened_flight), the widened window from
/// the same guess (*widened_flight set where that solves); where it still does not solve on
/// the pre-flight plan, the last resort with kLastResortIterationFactor x the iterations; a
/// widened solution (not the last resort's) once more in the soft window. `solve()` solves
/// *problem as it stands; iterations and solve times add to *iterations and *solve_ms.
/// Returns whether the re-plan's window is wider than the plan's.
template <class Problem, class Result, class Solve>
bool solve_motor_fallbacks(Problem* problem, Result* result, const Solve& solve, const MotorReplanFallbacks& f,
                           bool* widened_flight, int* iterations, double* solve_ms) {
  PlannerSettings& ps = problem->settings;
  if (result->status != PlanStatus::kSolved && !*widened_flight) {
    // The weak motor's fallback: once it solves, the later re-plans of this flight start in
    // the widened window (the motor will not get stronger).
    ps = widened_touchdown_window(ps, f.speed_max);
    *result = solve();
    *widened_flight = result->status == PlanStatus::kSolved;
    *iterations += result->iterations;
    *solve_ms += result->solve_time_ms;
  }
  // Solved once more with vz >= vz_min and `max_iterations`: taken where it solves (the
  // bound stays), else the bound is restored.
  auto solve_again = [&](double vz_min, int max_iterations) {
    const double kept_vz_min = ps.touchdown_vz_min;
    const int kept_iterations = ps.max_iterations;
    ps.touchdown_vz_min = vz_min;
    ps.max_iterations = max_iterations;
    Result again = solve();
    *iterations += again.iterations;
    *solve_ms += again.solve_time_ms;
    ps.max_iterations = kept_iterations;
    if (again.status != PlanStatus::kSolved) {
      ps.touchdown_vz_min = kept_vz_min;
      return false;
    }
    *result = std::move(again);
    return true;
  };
  bool last_resort = false;
  if (result->status != PlanStatus::kSolved && f.on_pre_flight_plan)
    last_resort = solve_again(last_resort_touchdown_window(ps, f.speed_max).touchdown_vz_min,
                              static_cast<int>(std::lround(kLastResortIterationFactor * ps.max_iterations)));
  const bool widened = ps.touchdown_vz_min != f.plan_vz_min;
  if (widened && !last_resort && result->status == PlanStatus::kSolved)
    solve_again(std::max(ps.touchdown_vz_min, -kSoftTouchdownSpeedFraction * f.speed_max), ps.max_iterations);
  return widened;
}

}  // namespace unthrottled
