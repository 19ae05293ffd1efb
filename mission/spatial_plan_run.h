// Running the spatial planner on a scenario (planner/spatial_plan.h), and what its result
// holds as samples, a tracking reference and plan.json: shared by `plan`, `track` and `fly`
// on spatial scenarios and by library users.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/controller/spatial_reference.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

struct SpatialPlanRun {
  spatial::PlanProblem problem;
  spatial::PlanResult result;
  InitialGuessKind guess = InitialGuessKind::kLqrFlight;
  bool solved() const { return result.status == PlanStatus::kSolved; }
};

/// Plans the spatial scenario from its configured initial guess (lqr or straight_line). A
/// failed solve is reported in result.status, not thrown; bad input throws InputError.
SpatialPlanRun plan_spatial_scenario(const Scenario& s, bool verbose = false);

/// The reference samples (the rows of reference.csv) at the plan's sample_times, from the
/// transcription's own interpolants (with a motor, its inputs for the motor's T(t)); the attitude also as tilt vector and
/// roll (the planner's own state, the roll unwrapped).
struct SpatialPlannedSamples {
  std::vector<double> t;
  std::vector<spatial::State> x;
  std::vector<spatial::PlanState> plan_x;
  std::vector<spatial::Input> u;      ///< delta_bar_1, delta_bar_2 (rad), dT (N), 0
  std::vector<double> amplitude;      ///< A, rad
  bool motor = false;                 ///< with a motor, per row:
  std::vector<double> tau;            ///< s, t - t_ign
  std::vector<double> thrust, mass;   ///< nominal T(t) (N) and m(t) (kg)
};
SpatialPlannedSamples spatial_planned_samples(const SpatialPlanRun& run);

/// reference.csv: t, the 13 state components, sx, sy, roll, delta_bar_1, delta_bar_2, dT, A;
/// with a motor also tau (t - t_ign), T and m, as the planar reference.csv.
std::string spatial_reference_csv(const SpatialPlanRun& run);

/// plan.json: as the planar plan's (status, attempts, objective, tf, timings, defects,
/// sizes, final state) with the spatial final state and the touchdown's horizontal distance.
nlohmann::ordered_json spatial_plan_json(const Scenario& s, const SpatialPlanRun& run);

/// The samples as a tracking reference for the scenario's spatial vehicle.
spatial::ReferenceTrajectory spatial_planned_reference(const Scenario& s, const SpatialPlanRun& run);

}  // namespace unthrottled
