// `montecarlo`: N dispersed closed-loop landings of a scenario. The truth vehicle,
// actuator, disturbances, sensor noise and delay are drawn from the scenario's
// `dispersions:` section (unthrottled/scenario/scenario_dispersions.h); the law keeps the nominal vehicle.
// With a planner section the landing is planned once and every run flies that reference
// (planar and spatial alike: tracked open loop, guided, or by the oracle).
// Writes DIR/runs.csv (draws and outcome per run) and DIR/summary.json; the bytes depend
// only on the scenario, N and the seed, not on --threads or the number of MPI ranks (runs
// are parallel::run_items items; chunks are committed to DIR/chunks, --resume DIR goes on).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/distributed_command.h"
#include "app/errors.h"
#include "app/output.h"
#include "app/plan_files.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/parallel/item_runner.h"

namespace unthrottled {
namespace {

struct MonteCarloOptions {
  std::string scenario, out;
  int runs = 100;
  std::uint64_t seed = 1;
  bool json = false;
  bool oracle = false;      // plan each run for its truth vehicle, then track
  bool oracle_after_ignition = false;  // the same, the truth known from the motor's ignition on
  bool no_guidance = false;  // ignore the scenario's guidance section
  CampaignFlags campaign;
};

// Streams runs.csv (the campaign may not fit in memory) and totals the runs on the way.
MonteCarloTotals write_runs(const parallel::Records& records, const std::string& path,
                            const MonteCarloJob& job) {
  MonteCarloTotals totals;
  write_file_atomic(path, [&](std::ostream& out) {
    out << runs_csv_header(job);
    records.for_each([&](std::int64_t, std::string_view record) {
      const RunRow row = read_run_record(record, job);
      out << runs_csv_row(row, job.law);
      totals.add(row, job.law);
    });
  });
  return totals;
}

void run_montecarlo(const MonteCarloOptions& o) {
  const MonteCarloRequest request{
      .runs = o.runs,
      .seed = o.seed,
      .oracle = o.oracle_after_ignition ? std::optional(OracleKnowledge::kAfterIgnition)
                : o.oracle              ? std::optional(OracleKnowledge::kBeforeFlight)
                                        : std::nullopt,
      .no_guidance = o.no_guidance};
  if (const std::string problem = request_problem(request); !problem.empty())
    throw CliError("--" + problem);
  campaign_directory(o.campaign, o.out, "");  // the flags' checks, before reading the scenario
  const Scenario s = load_scenario(o.scenario);
  const std::string dir = campaign_directory(o.campaign, o.out, "out/" + s.name + "/montecarlo");
  const MonteCarloJob mc = montecarlo_job(s, request);
  if (!mc.ready()) {
    if (mc.spatial_plan) require_solved(s, *mc.spatial_plan, dir + "/plan");
    require_solved(s, *mc.plan, dir + "/plan");
  }
  const RunLaw law = mc.law;
  const std::optional<parallel::Records> records =
      parallel::run_items(with_file_identity(montecarlo_items(mc, request), o.scenario,
                                            s.motor ? s.motor_file : ""),
                          campaign_run_options(o.campaign, dir));
  if (!records) return;  // rank 0 writes the files
  make_directories(dir);
  const MonteCarloTotals totals = write_runs(*records, dir + "/runs.csv", mc);
  const CampaignSummary c = totals.tally.summary();
  const ExtraTally& extra = totals.extra;
  const nlohmann::ordered_json j = montecarlo_summary_json(s, mc, o.seed, c, extra);
  write_file_atomic(dir + "/summary.json", json_text(j));
  if (law == RunLaw::kGuided) write_file_atomic(dir + "/replan_timing.json", json_text(replan_timing_json(extra)));
  records->discard();
  if (o.json) {
    std::cout << json_text(j);
    return;
  }
  std::printf("Monte Carlo of %s: %d runs, seed %llu, %s model, %s reference\n", s.name.c_str(),
              c.runs, static_cast<unsigned long long>(o.seed), j["model"].get<std::string>().c_str(),
              j["reference"].get<std::string>().c_str());
  std::printf("success rate %.2f%% (%d of %d; %d touchdowns, %d diverged)\n",
              100.0 * c.success_rate, c.successes, c.runs, c.touchdowns, c.diverged);
  std::printf("touchdown position error p50/p95/p99: %.4f / %.4f / %.4f m\n",
              c.position_error_p[0], c.position_error_p[1], c.position_error_p[2]);
  std::printf("touchdown speed          p50/p95/p99: %.4f / %.4f / %.4f m/s\n", c.speed_p[0],
              c.speed_p[1], c.speed_p[2]);
  std::printf("max tilt %.3f deg (p99 of runs %.3f deg)\n", c.max_tilt * kRadToDeg,
              c.max_tilt_p99 * kRadToDeg);
  if (law == RunLaw::kGuided)
    std::printf("guided: %ld re-plans, %ld failed (%ld runs with a failure)\n", extra.replans,
                extra.failures, extra.runs_with_failures);
  if (oracle_knowledge(law)) std::printf("%s: %ld runs' truth plans failed\n", to_string(law), extra.failures);
  std::printf("-> %s (runs.csv, summary.json%s)\n", dir.c_str(),
              law == RunLaw::kGuided ? ", replan_timing.json" : "");
}

const CommandRegistration kMonteCarlo(80, [](CLI::App& app) {
  auto o = std::make_shared<MonteCarloOptions>();
  CLI::App* cmd = app.add_subcommand("montecarlo", "Dispersed closed-loop landings of a scenario");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file (spreads in its dispersions: section)")->required();
  cmd->add_option("--runs", o->runs, "Number of runs")->required();
  cmd->add_option("--seed", o->seed, "Random seed (a run's draws depend only on seed and index)");
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/montecarlo)");
  cmd->add_flag("--json", o->json, "Print summary.json instead of the text report");
  CLI::Option* oracle = cmd->add_flag(
      "--oracle", o->oracle,
      "Plan each run for its own truth vehicle and track it (the physical limit)");
  cmd->add_flag("--oracle-after-ignition", o->oracle_after_ignition,
                "Solid motors: the oracle knowing the truth only from the motor's ignition on, "
                "commanded at the pre-flight plan's ignition (the causal limit)")
      ->excludes(oracle);
  cmd->add_flag("--no-guidance", o->no_guidance, "Ignore the scenario's guidance section");
  add_campaign_flags(cmd, &o->campaign, "Runs");
  cmd->callback([o] { run_distributed([&] { run_montecarlo(*o); }); });
});

}  // namespace
}  // namespace unthrottled
