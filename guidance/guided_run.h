// Dispersed landings (campaign/monte_carlo.h) flown with in-flight guidance, and the
// oracle that bounds what any guidance could do: each run planned once for its own truth
// vehicle and tracked. A run's draws and noise are those of the unguided run of the same
// (seed, index), so the three laws fly the same vehicles.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/in_flight_guidance.h"

namespace unthrottled {

struct GuidedRun {
  RunOutcome outcome;
  std::vector<ReplanRecord> replans;
  int failures = 0;  ///< re-plans that did not solve
  /// Motor problems: the ignition estimator's fit (empty before it ran or without a motor).
  std::optional<double> ignition_time;   ///< s, flight time
  std::optional<double> ignition_thrust_scale;
};

/// Run `run` of the campaign with `seed`, guided by `plan` (setup.tracking must be the
/// pre-flight plan's). `trace` as in fly_dispersed (may be null).
GuidedRun fly_guided_run(const CampaignSetup& setup, std::shared_ptr<const GuidancePlan> plan,
                         std::uint64_t seed, int run, std::vector<DispersedSample>* trace = nullptr);

/// The vehicle of a run's draws: the nominal one scaled, with the drawn wind force.
Vehicle truth_vehicle(const CampaignSetup& setup, const RunDraw& draw);

/// Run `run` planned before the flight for its truth vehicle (thrust, mass, inertia, lever
/// arm, wind force and initial state known; the gimbal misalignment, actuator, sensor noise
/// and delay not), warm-started from the nominal plan, and tracked with a law that knows
/// the truth vehicle (its thrust, dT_min, and the gains make_tracking designs for the
/// truth reference). With a solid motor the truth curve (scaled and stretched as drawn) is
/// planned with its ignition free, the motor commanded the drawn delay before the plan's
/// ignition so that it lights there, and the law knows the truth motor; where the plan's
/// touchdown vz window makes the truth problem infeasible (a weak motor), the window is
/// widened as widened_touchdown_window (motor_replan.h) does for the criteria's speed bound,
/// and where that fails too, to last_resort_touchdown_window's, as the guided re-plans do
/// (the oracle bounds what a guidance with the same fallbacks could do). A run whose truth
/// plan does not solve flies the nominal plan (outcome.success then says what that gives)
/// and is reported with plan_solved false. Throws std::invalid_argument where the plan and
/// the law disagree on having a motor.
///
/// With kAfterIgnition (solid motors only) the oracle knows the truth only from the moment
/// the motor lights: the bound of a causal guidance, which learns the motor from its burn
/// and commands the ignition before it. The motor is commanded at the pre-flight plan's
/// ignition (setup.law.motor's) and lights the drawn delay later, at t_a; the truth problem
/// is planned from the true state at t_a (the coast from the drawn initial state with the
/// drawn wind force, exact for the constant acceleration) with the ignition fixed there, and
/// tracked by the law knowing the truth motor lit at t_a. The same warm start and widened
/// fallback as above. std::invalid_argument without a motor.
enum class OracleKnowledge { kBeforeFlight, kAfterIgnition };

/// How a campaign's run or a window's cell flies: the scenario's law (open-loop tracking or
/// regulation), guided in flight, or by an oracle's truth plan (knowing the truth before the
/// flight, or a solid motor's from its ignition on).
enum class RunLaw { kOpenLoop, kGuided, kOracle, kOracleAfterIgnition };
const char* to_string(RunLaw law);
/// What the oracle of `law` knows; nullopt for the open-loop and guided laws.
std::optional<OracleKnowledge> oracle_knowledge(RunLaw law);
RunLaw oracle_law(OracleKnowledge knows);
struct OracleRun {
  RunOutcome outcome;
  bool plan_solved = false;
  PlanStatus plan_status = PlanStatus::kFailed;
  double ignition_time = 0.0;  ///< s, motor problems: the truth plan's (if solved)
};
OracleRun fly_oracle_run(const CampaignSetup& setup, const GuidancePlan& plan, std::uint64_t seed,
                         int run, OracleKnowledge knows = OracleKnowledge::kBeforeFlight);
/// The same for a given draw, with `random` positioned after it (as fly_drawn takes it).
OracleRun fly_oracle_drawn(const CampaignSetup& setup, const GuidancePlan& plan, int run,
                           const RunDraw& draw, RunRandom* random,
                           OracleKnowledge knows = OracleKnowledge::kBeforeFlight);

/// The state after a coast of `dt` s from `x` (no thrust): gravity and `vehicle`'s constant
/// force (a wind) over its mass, integrated exactly.
State coast_state(const State& x, double dt, const Vehicle& vehicle);

}  // namespace unthrottled
