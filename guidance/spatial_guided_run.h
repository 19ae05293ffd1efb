// Dispersed spatial landings (campaign/spatial_monte_carlo.h) flown with in-flight guidance
// (spatial_guidance.h), and the oracle that bounds what any guidance could do: each run
// planned once for its own truth vehicle and tracked. The spatial counterparts of
// guided_run.h (its RunLaw and OracleKnowledge): a run's draws and noise are those of the
// open-loop run of the same (seed, index), so the three laws fly the same vehicles.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/guidance/spatial_guidance.h"

namespace unthrottled::spatial {

struct GuidedRun {
  RunOutcome outcome;
  std::vector<ReplanRecord> replans;
  int failures = 0;  ///< re-plans that did not solve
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
OracleRun fly_oracle_run(const CampaignSetup& setup, const GuidancePlan& plan, std::uint64_t seed, int run);
/// The same for a given draw, with `random` positioned after it (as fly_drawn takes it).
OracleRun fly_oracle_drawn(const CampaignSetup& setup, const GuidancePlan& plan, int run, const RunDraw& draw,
                           RunRandom* random);

}  // namespace unthrottled::spatial
