// `montecarlo`: N dispersed closed-loop landings of a scenario. The truth vehicle,
// actuator, disturbances, sensor noise and delay are drawn from the scenario's
// `dispersions:` section (unthrottled/scenario/scenario_dispersions.h); the law keeps the nominal vehicle.
// With a planner section the landing is planned once and every run flies that reference.
// Writes DIR/runs.csv (draws and outcome per run) and DIR/summary.json; the bytes depend
// only on the scenario, N and the seed, not on --threads or the number of MPI ranks (runs
// are parallel::run_items items; chunks are committed to DIR/chunks, --resume DIR goes on).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <algorithm>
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
#include "unthrottled/parallel/record.h"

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

// One line of runs.csv: the run's draws and outcome (and, guided or oracle, one more
// column group before the newline).
std::string runs_row(const RunOutcome& o, RunLaw law, const RunExtra& extra) {
  std::string csv = std::to_string(o.run) + ",";
  for (double v : run_draw_values(o.draw)) csv += number_text(v) + ",";
  csv += std::string(to_string(o.flight.stop_reason)) + ",";
  for (double v : run_outcome_values(o)) csv += number_text(v) + ",";
  csv += o.success ? "1" : "0";
  if (law == RunLaw::kGuided)
    csv += "," + std::to_string(extra.replans) + "," + std::to_string(extra.failures);
  if (oracle_knowledge(law)) csv += extra.failures == 0 ? ",1" : ",0";
  return csv + "\n";
}

std::string runs_header(RunLaw law) {
  std::string h = "run,";
  for (const char* name : kRunDrawColumnNames) h += std::string(name) + ",";
  h += "stop_reason,";
  for (const char* name : kRunOutcomeColumnNames) h += std::string(name) + ",";
  h += "success";
  if (law == RunLaw::kGuided) h += ",replans,replan_failures";
  if (oracle_knowledge(law)) h += ",oracle_plan_solved";
  return h + "\n";
}

// A run's record: its runs.csv line and, bit for bit, what the summary needs.
std::string run_record(const RunOutcome& o, RunLaw law, const RunExtra& extra) {
  parallel::RecordWriter w;
  w.text(runs_row(o, law, extra)).i64(static_cast<int>(o.flight.stop_reason)).f64(o.position_error);
  w.f64(o.speed).f64(o.flight.max_tilt).boolean(o.success);
  if (law == RunLaw::kOpenLoop) return w.take();  // the records of unguided campaigns as before
  w.i64(extra.replans).i64(extra.failures).i64(static_cast<std::int64_t>(extra.iterations.size()));
  for (int it : extra.iterations) w.i64(it);
  for (double ms : extra.solve_ms) w.f64(ms);
  return w.take();
}

// Streams runs.csv through a temporary file and a rename (the campaign may not fit in memory).
CampaignSummary write_runs(const parallel::Records& records, const std::string& path, RunLaw law,
                           ExtraTally* extra) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  CampaignTally tally;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << runs_header(law);
    records.for_each([&](std::int64_t, std::string_view record) {
      parallel::RecordReader r(record);
      const std::string_view row = r.text();
      out.write(row.data(), static_cast<std::streamsize>(row.size()));
      const auto stop = static_cast<StopReason>(r.i64());
      const double position_error = r.f64(), speed = r.f64(), max_tilt = r.f64();
      tally.add(stop, position_error, speed, max_tilt, r.boolean());
      if (law == RunLaw::kOpenLoop) return;
      const std::int64_t replans = r.i64(), failures = r.i64(), solves = r.i64();
      extra->replans += replans;
      extra->failures += failures;
      extra->runs_with_failures += failures > 0;
      for (std::int64_t i = 0; i < solves; ++i) extra->iterations.push_back(static_cast<double>(r.i64()));
      for (std::int64_t i = 0; i < solves; ++i) extra->solve_ms.push_back(r.f64());
    });
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw CliError(path + ": cannot write output file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw CliError(path + ": cannot rename temporary file: " + ec.message());
  return tally.summary();
}

void run_montecarlo(const MonteCarloOptions& o) {
  if (o.runs < 1 || o.runs > 10000000) throw CliError("--runs: must be in [1, 1e7], got " + std::to_string(o.runs));
  campaign_directory(o.campaign, o.out, "");  // the flags' checks, before reading the scenario
  const Scenario s = load_planar_scenario(o.scenario, "montecarlo");
  const std::string dir = campaign_directory(o.campaign, o.out, "out/" + s.name + "/montecarlo");
  const MonteCarloJob mc =
      montecarlo_job(s,
                     o.oracle_after_ignition ? std::optional(OracleKnowledge::kAfterIgnition)
                     : o.oracle              ? std::optional(OracleKnowledge::kBeforeFlight)
                                             : std::nullopt,
                     o.no_guidance);
  if (!mc.ready()) require_solved(s, *mc.plan, dir + "/plan");
  const RunLaw law = mc.law;

  parallel::ItemJob job;
  job.name = "montecarlo";
  job.items = o.runs;
  job.identity = {{"scenario", parallel::file_hash(o.scenario)}, {"seed", std::to_string(o.seed)}};
  if (s.motor) job.identity.emplace_back("motor", parallel::file_hash(s.motor_file));
  if (law != RunLaw::kOpenLoop) job.identity.emplace_back("law", to_string(law));
  job.run = [&](std::int64_t index) {
    const MonteCarloRun r = fly_montecarlo_run(mc, o.seed, static_cast<int>(index));
    return run_record(r.outcome, law, r.extra);
  };
  const std::optional<parallel::Records> records =
      parallel::run_items(job, campaign_run_options(o.campaign, dir));
  if (!records) return;  // rank 0 writes the files
  make_directories(dir);
  ExtraTally extra;
  const CampaignSummary c = write_runs(*records, dir + "/runs.csv", law, &extra);
  const nlohmann::ordered_json j = montecarlo_summary_json(s, mc, o.seed, c, extra);
  write_file_atomic(dir + "/summary.json", json_text(j));
  if (law == RunLaw::kGuided) {
    // Wall-clock solve times of the re-plans: machine-dependent, so kept out of summary.json.
    nlohmann::ordered_json t;
    t["replans"] = extra.replans;
    t["solve_ms"] = {{"p50", optional_number(percentile(extra.solve_ms, 50.0))},
                     {"p95", optional_number(percentile(extra.solve_ms, 95.0))},
                     {"p99", optional_number(percentile(extra.solve_ms, 99.0))},
                     {"max", optional_number(extra.solve_ms.empty() ? NAN
                                             : *std::max_element(extra.solve_ms.begin(), extra.solve_ms.end()))}};
    write_file_atomic(dir + "/replan_timing.json", json_text(t));
  }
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
