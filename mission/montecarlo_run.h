// The parts of the `montecarlo` job that are not the work distribution: the campaign's
// setup (the landing planned once when the scenario has a planner), how the runs fly
// (open loop, guided by the scenario's guidance section, or the oracle's per-run truth
// plan), one run, the totals of the guided runs' re-plans, and summary.json.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

struct MonteCarloJob {
  CampaignSetup setup;
  RunLaw law = RunLaw::kOpenLoop;  ///< how the runs fly (guided_run.h)
  std::shared_ptr<const GuidancePlan> guidance;  ///< kGuided and the oracles
  std::optional<PlanRun> plan;                   ///< with a planner section
  /// False when the plan did not solve: the job cannot fly (report plan_failure).
  bool ready() const { return !plan || plan->solved(); }
};

/// The job of a scenario: its dispersions and law; with a planner section the landing
/// planned once (every run tracks it), guided when the scenario has a guidance section
/// (unless no_guidance) or by the oracle knowing `oracle`. InputError for an oracle without
/// a planner section, or after ignition without a motor section.
MonteCarloJob montecarlo_job(const Scenario& s, std::optional<OracleKnowledge> oracle,
                             bool no_guidance);

/// What a guided or oracle run adds to its outcome: re-plans, failures, iterations of each.
struct RunExtra {
  int replans = 0;
  int failures = 0;
  std::vector<int> iterations;
  std::vector<double> solve_ms;  ///< wall time: reported apart, never in the deterministic files
};

struct MonteCarloRun {
  RunOutcome outcome;
  RunExtra extra;
};

/// Run `run` of the job with `seed` (its draws depend only on seed and run).
MonteCarloRun fly_montecarlo_run(const MonteCarloJob& job, std::uint64_t seed, int run);

/// runs.csv's numeric columns of a run, split where the stop reason sits between them:
/// the draws (19, angles in degrees; the last three the solid motor's: thrust scale, burn
/// time stretch, ignition delay in s, 1, 1, 0 without a motor) and the outcome (10: stop
/// time, final px, pz, vx, vz, theta in degrees, position error, speed, tilt and largest
/// tilt in degrees).
inline constexpr int kRunDrawColumns = 19;
inline constexpr int kRunOutcomeColumns = 10;
extern const char* const kRunDrawColumnNames[kRunDrawColumns];
extern const char* const kRunOutcomeColumnNames[kRunOutcomeColumns];
std::array<double, kRunDrawColumns> run_draw_values(const RunDraw& d);
std::array<double, kRunOutcomeColumns> run_outcome_values(const RunOutcome& o);

/// Totals over the runs' extras: counts and iteration percentiles (deterministic) and the
/// re-plans' wall-clock solve times (not).
struct ExtraTally {
  long replans = 0, failures = 0, runs_with_failures = 0;
  std::vector<double> iterations, solve_ms;
};

/// summary.json of the campaign.
nlohmann::ordered_json montecarlo_summary_json(const Scenario& s, const MonteCarloJob& job,
                                               std::uint64_t seed, const CampaignSummary& c,
                                               const ExtraTally& extra);

/// A percentile as JSON: null when not finite (no run to take it from).
nlohmann::ordered_json optional_number(double v);

}  // namespace unthrottled
