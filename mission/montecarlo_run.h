// The `montecarlo` job as a library call: the campaign's setup (the landing planned once
// when the scenario has a planner), how the runs fly (open loop, guided by the scenario's
// guidance section, or the oracle's per-run truth plan), its runs as parallel::run_items
// items with their records, runs.csv's rows decoded from the records, the totals and
// summary.json. The CLI and the Python module only parse their arguments into a
// MonteCarloRequest, run the items and report the rows and totals.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/spatial_guidance.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/mission/spatial_plan_run.h"
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// What a campaign is asked for, validated once by request_problem.
struct MonteCarloRequest {
  int runs = 100;
  std::uint64_t seed = 1;
  std::optional<OracleKnowledge> oracle;  ///< set: each run flies its truth plan
  bool no_guidance = false;               ///< ignore the scenario's guidance section
};

/// "" when the request holds, else one line naming the option and its bound
/// ("runs: must be in [1, 1e7], got 0").
std::string request_problem(const MonteCarloRequest& r);

struct MonteCarloJob {
  CampaignSetup setup;  ///< the planar campaign (unused with `spatial`)
  /// Set for a spatial scenario: its campaign (regulation to the setpoint, or with a
  /// planner section tracking the plan).
  std::optional<spatial::CampaignSetup> spatial;
  RunLaw law = RunLaw::kOpenLoop;  ///< how the runs fly (guided_run.h)
  std::shared_ptr<const GuidancePlan> guidance;  ///< kGuided and the oracles
  std::optional<PlanRun> plan;                   ///< with a planner section
  std::shared_ptr<const spatial::GuidancePlan> spatial_guidance;  ///< spatial: guided, oracle
  std::optional<SpatialPlanRun> spatial_plan;    ///< spatial, with a planner section
  /// False when the plan did not solve: the job cannot fly (report plan_failure).
  bool ready() const { return (!plan || plan->solved()) && (!spatial_plan || spatial_plan->solved()); }
};

/// The job of a scenario: its dispersions and law; with a planner section the landing
/// planned once (every run tracks it), guided when the scenario has a guidance section
/// (unless no_guidance) or by the oracle knowing `oracle`. A spatial scenario's job is its
/// spatial campaign (spatial_montecarlo_job). InputError for an oracle without a planner
/// section, or after ignition without a motor section.
MonteCarloJob montecarlo_job(const Scenario& s, std::optional<OracleKnowledge> oracle,
                             bool no_guidance);
inline MonteCarloJob montecarlo_job(const Scenario& s, const MonteCarloRequest& r) {
  return montecarlo_job(s, r.oracle, r.no_guidance);
}

/// What a guided or oracle run adds to its outcome: re-plans, failures, iterations of each.
struct RunExtra {
  int replans = 0;
  int failures = 0;
  std::vector<int> iterations;
  std::vector<double> solve_ms;  ///< wall time: reported apart, never in the deterministic files
};

/// The extras of a guided run's re-plans (planar or spatial ReplanRecords).
template <class Replans>
RunExtra replan_extra(const Replans& replans, int failures) {
  RunExtra e;
  e.replans = static_cast<int>(replans.size());
  e.failures = failures;
  for (const auto& p : replans) {
    e.iterations.push_back(p.iterations);
    e.solve_ms.push_back(p.solve_ms);
  }
  return e;
}

/// A flight's re-plans summarized: replans, replan_failures, `applied`, iterations
/// p50/p95/max and solve_ms (wall) p50/p95/p99.
nlohmann::ordered_json replans_summary_json(const RunExtra& extra, int applied);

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

/// One run as runs.csv holds it: its draws and outcome columns (the job's run_columns),
/// stop reason and success, the touchdown figures the summary takes (unrounded, SI) and,
/// guided or oracle, its extras.
struct RunRow {
  int run = 0;
  std::vector<double> draws;
  StopReason stop_reason = StopReason::kTMax;
  std::vector<double> outcome;
  bool success = false;
  double position_error = 0.0;  ///< m
  double speed = 0.0;           ///< m/s
  double max_tilt = 0.0;        ///< rad
  RunExtra extra;
};

/// The campaign's items for parallel::run_items: item i flies run i of `job` with the
/// request's seed, its record every bit of the run's RunRow (read_run_record). The identity
/// names the seed and the law; a caller that resumes from files adds theirs.
parallel::ItemJob montecarlo_items(const MonteCarloJob& job, const MonteCarloRequest& request);

/// runs.csv's draw and outcome columns of the job's model (the spatial draws: the scales,
/// the initial p, v, tilt and roll in degrees, body rates in deg/s, the actuator, the
/// misalignment per axis, the wind 3-vector, the roll torque and the delay; its outcome:
/// stop time, final p and v, tilt, position error, speed, tilt and largest tilt).
struct RunColumns {
  std::vector<std::string> draws, outcome;
};
const RunColumns& run_columns(const MonteCarloJob& job);

/// Run `run` of the job with `seed` as its runs.csv row.
RunRow fly_montecarlo_row(const MonteCarloJob& job, std::uint64_t seed, int run);

/// A record of montecarlo_items decoded.
RunRow read_run_record(std::string_view record, const MonteCarloJob& job);

/// runs.csv's header line and a run's line (guided: re-plans and failures appended; an
/// oracle: whether its truth plan solved).
std::string runs_csv_header(const MonteCarloJob& job);
std::string runs_csv_row(const RunRow& row, RunLaw law);

/// Totals over the runs' extras: counts and iteration percentiles (deterministic) and the
/// re-plans' wall-clock solve times (not).
struct ExtraTally {
  long replans = 0, failures = 0, runs_with_failures = 0;
  std::vector<double> iterations, solve_ms;
};

/// The campaign's totals, one row at a time in run order.
struct MonteCarloTotals {
  CampaignTally tally;
  ExtraTally extra;
  void add(const RunRow& row, RunLaw law);
};

/// The guided re-plans' wall-clock solve times (p50, p95, p99, max): machine-dependent, so
/// kept apart from summary.json (replan_timing.json).
nlohmann::ordered_json replan_timing_json(const ExtraTally& extra);

/// summary.json of the campaign.
nlohmann::ordered_json montecarlo_summary_json(const Scenario& s, const MonteCarloJob& job,
                                               std::uint64_t seed, const CampaignSummary& c,
                                               const ExtraTally& extra);

/// A percentile as JSON: null when not finite (no run to take it from).
nlohmann::ordered_json optional_number(double v);

}  // namespace unthrottled
