// Dispersed spatial landings (campaign/spatial_monte_carlo.h) flown with in-flight guidance
// (spatial_guidance.h), and the oracle that bounds what any guidance could do: each run
// planned once for its own truth vehicle and tracked. The spatial counterparts of
// guided_run.h (its RunLaw and OracleKnowledge): a run's draws and noise are those of the
// open-loop run of the same (seed, index), so the three laws fly the same vehicles.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/spatial_guidance.h"

namespace unthrottled::spatial {

struct GuidedRun {
  RunOutcome outcome;
  std::vector<ReplanRecord> replans;
  int failures = 0;  ///< re-plans that did not solve
  /// Motor problems: the ignition estimator's fit (empty before it ran or without a motor).
  std::optional<double> ignition_time;  ///< s, flight time
  std::optional<double> ignition_thrust_scale;
};

/// Run `run` of the campaign with `seed`, guided by `plan` (setup.tracking must be the
/// pre-flight plan's) with the campaign's sensor noise and delay, re-plans the touchdown
/// vz window leaves no landing widened for the criteria's speed bound. `trace` as in
/// fly_dispersed (may be null).
GuidedRun fly_guided_run(const CampaignSetup& setup, std::shared_ptr<const GuidancePlan> plan,
                         std::uint64_t seed, int run, std::vector<DispersedSample>* trace = nullptr);

struct OracleRun {
  RunOutcome outcome;
  bool plan_solved = false;
  PlanStatus plan_status = PlanStatus::kFailed;
  double ignition_time = 0.0;  ///< s, motor problems: the truth plan's (if solved)
};

/// Run `run` planned before the flight for its truth vehicle (truth_vehicle: thrust, mass,
/// inertia, lever arm and wind 3-vector known, and the initial state; the misalignment,
/// roll torque, actuator, sensor noise and delay not), warm-started from the nominal plan's
/// iterate, and tracked with a law that knows the truth vehicle (its thrust, dT_min, mass,
/// inertia, lever arm, and the gains make_tracking designs for the truth reference). Where
/// the plan's touchdown vz window leaves the truth no landing (a thrust deficit cannot be
/// throttled up), the window is widened as widened_touchdown_window (motor_replan.h) does
/// for the criteria's speed bound, and where that fails too, to
/// last_resort_touchdown_window's, as the planar oracle does. A run whose truth plan does
/// not solve flies the nominal plan (outcome.success then says what that gives) and is
/// reported with plan_solved false.
///
/// With a solid motor (the planar oracle's, guided_run.h): the truth curve (scaled and
/// stretched as drawn) on the truth vehicle, planned as the powered phase from the true
/// state at ignition (coast_flight from the drawn initial state), the ignition fixed there,
/// and tracked by a law knowing the truth motor lit there (the plant's, so no motor error is
/// drawn on top). kBeforeFlight: the ignition the planner chooses for the truth, on its
/// coast model (spatial_motor_phase.h: exact where the drawn body rates lie along a
/// principal axis, the truth plan then solved once; else chosen with their horizontal part
/// dropped); kAfterIgnition: the drawn delay after the commanded (setup.law.motor's).
/// Throws std::invalid_argument where the plan and the law disagree on having a motor, or
/// kAfterIgnition without one.
OracleRun fly_oracle_run(const CampaignSetup& setup, const GuidancePlan& plan, std::uint64_t seed, int run,
                         OracleKnowledge knows = OracleKnowledge::kBeforeFlight);
/// The same for a given draw, with `random` positioned after it (as fly_drawn takes it).
OracleRun fly_oracle_drawn(const CampaignSetup& setup, const GuidancePlan& plan, int run, const RunDraw& draw,
                           RunRandom* random, OracleKnowledge knows = OracleKnowledge::kBeforeFlight);

/// The state `duration` s after x with no thrust: the rigid body under `vehicle`'s force
/// (wind) and gravity, torque free (RK4 at `step`, as a flight's coast).
State coast_flight(const State& x, double duration, const Vehicle& vehicle, double step);

/// A plan whose powered phase starts at its t = 0 (ignition fixed there) as the same plan
/// lit at flight time `ignition_time`: its times shifted, preceded by the coast of
/// `coast_acceleration` (m/s^2) that ends in its first point.
PlannedTrajectory lit_later(PlannedTrajectory plan, double ignition_time, const Eigen::Vector3d& coast_acceleration);

}  // namespace unthrottled::spatial
