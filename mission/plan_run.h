// Running the planner on a scenario, and what its result holds as samples, a tracking
// reference and plan.json: shared by `plan`, `fly`, campaigns that fly a planned reference,
// and library users.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

struct PlanRun {
  PlanProblem problem;
  PlanResult result;
  InitialGuessKind guess = InitialGuessKind::kLqrFlight;
  bool solved() const { return result.status == PlanStatus::kSolved; }
};

/// Plans the scenario from its configured initial guess, or from `warm_start` (a previous
/// reference.csv) when not empty. A failed solve is reported in result.status, not thrown;
/// bad input (no planner section, unreadable guess file) throws InputError.
PlanRun plan_scenario(const Scenario& s, const std::string& warm_start = "", bool verbose = false);

/// One line naming the last solver's status, the iterations and the constraint most violated.
std::string plan_failure(const Scenario& s, const PlanRun& run);
std::string plan_failure(const Scenario& s, const PlanSummary& summary);

/// The attempts of a plan in one phrase, e.g. "interior_point/ldl: line search failed;
/// ipopt/ldl: SUCCESS".
std::string attempts_text(const PlanSummary& summary);
/// The attempts as plan.json lists them: solver, linear_solver, status, message, iterations
/// and solve_time_ms each.
nlohmann::ordered_json attempts_json(const PlanSummary& summary);

/// The reference samples (the rows of reference.csv): samples_per_segment per segment on
/// [0, tf], from the transcription's own interpolant. With a motor, t is flight time from
/// 0: the coast (ballistic, inputs and A 0) up to the planned ignition, then the powered
/// phase, and tau (t - ignition time), T and m are filled (the motor lit at the planned
/// ignition; A from T(t)).
struct PlannedSamples {
  bool motor = false;
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;             ///< delta_bar (rad), dT (N) as planned
  std::vector<double> amplitude;    ///< A(dT) for the thrust at t, rad
  std::vector<double> tau, thrust, mass;  ///< with a motor only
};
PlannedSamples planned_samples(const PlanRun& run);

/// The fields every plan.json starts with, planar or spatial: scenario, status, attempts,
/// iterations, objective, tf, timings, defects, transcription and sizes, initial guess, a(A).
nlohmann::ordered_json plan_summary_json(const Scenario& s, const PlanSummary& summary,
                                         const PlannerSettings& settings, ThrustFactorModel model,
                                         InitialGuessKind guess, double tf, std::size_t points);

/// plan.json: status, attempts, iterations, objective, tf, timings, defects, sizes, final
/// state; with a motor also ignition_time, powered_duration, touchdown_time, burnout_time,
/// ignition_altitude, ignition_speed, ignition_state, touchdown_thrust and touchdown_mass.
nlohmann::ordered_json plan_json(const Scenario& s, const PlanRun& run);

/// The same samples as a tracking reference for the scenario's vehicle (dT clipped to
/// <= 0; with a motor: the motor lit at the planned ignition time).
ReferenceTrajectory planned_reference(const Scenario& s, const PlanRun& run);

}  // namespace unthrottled
