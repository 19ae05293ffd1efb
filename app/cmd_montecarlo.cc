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
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/parallel/record.h"

namespace unthrottled {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct MonteCarloOptions {
  std::string scenario, out;
  int runs = 100;
  std::uint64_t seed = 1;
  bool json = false;
  bool oracle = false;      // plan each run for its truth vehicle, then track
  bool no_guidance = false;  // ignore the scenario's guidance section
  CampaignFlags campaign;
};

// How the runs fly: the scenario's law (open-loop tracking or regulation), guided, or the
// oracle's per-run truth plan.
enum class RunLaw { kOpenLoop, kGuided, kOracle };

const char* to_string(RunLaw law) {
  switch (law) {
    case RunLaw::kOpenLoop: return "open_loop";
    case RunLaw::kGuided: return "guided";
    case RunLaw::kOracle: return "oracle";
  }
  return "?";
}

// What a guided or oracle run adds to its record: re-plans, failures, iterations of each.
struct RunExtra {
  int replans = 0;
  int failures = 0;
  std::vector<int> iterations;
  std::vector<double> solve_ms;  // wall time: reported apart, never in the deterministic files
};

nlohmann::ordered_json optional_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

constexpr const char* kRunsHeader =
    "run,thrust_scale,mass_scale,inertia_scale,lever_arm_scale,px0,pz0,vx0,vz0,theta0_deg,"
    "q0_deg_s,actuator_wn_rad_s,actuator_damping,misalignment_deg,wind_x_n,wind_z_n,delay_s,"
    "stop_reason,stop_time_s,px,pz,vx,vz,theta_deg,position_error_m,speed_m_s,tilt_deg,"
    "max_tilt_deg,success\n";

// One line of runs.csv: the run's draws and outcome (and, guided or oracle, one more
// column group before the newline).
std::string runs_row(const RunOutcome& o, RunLaw law, const RunExtra& extra) {
  std::string csv;
  const RunDraw& d = o.draw;
  const State& x = o.flight.final_state;
  auto add = [&csv](double v) { csv += number_text(v) + ","; };
  csv += std::to_string(o.run) + ",";
  add(d.thrust_scale);
  add(d.mass_scale);
  add(d.inertia_scale);
  add(d.lever_arm_scale);
  for (int i = 0; i < kStateDim; ++i)
    add(i >= state::kTheta ? d.initial_state[i] * kRadToDeg : d.initial_state[i]);
  add(d.actuator_natural_frequency);
  add(d.actuator_damping);
  add(d.misalignment * kRadToDeg);
  add(d.wind_force[0]);
  add(d.wind_force[1]);
  add(d.delay);
  csv += std::string(to_string(o.flight.stop_reason)) + ",";
  add(o.flight.stop_time);
  for (int i = 0; i < state::kQ; ++i) add(i == state::kTheta ? x[i] * kRadToDeg : x[i]);
  add(o.position_error);
  add(o.speed);
  add(o.tilt * kRadToDeg);
  add(o.flight.max_tilt * kRadToDeg);
  csv += o.success ? "1" : "0";
  if (law == RunLaw::kGuided)
    csv += "," + std::to_string(extra.replans) + "," + std::to_string(extra.failures);
  if (law == RunLaw::kOracle) csv += extra.failures == 0 ? ",1" : ",0";
  return csv + "\n";
}

std::string runs_header(RunLaw law) {
  std::string h = kRunsHeader;
  h.pop_back();
  if (law == RunLaw::kGuided) h += ",replans,replan_failures";
  if (law == RunLaw::kOracle) h += ",oracle_plan_solved";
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

// Totals over the runs' extras: counts and iteration percentiles (deterministic) and the
// re-plans' wall-clock solve times (not).
struct ExtraTally {
  long replans = 0, failures = 0, runs_with_failures = 0;
  std::vector<double> iterations, solve_ms;
};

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

nlohmann::ordered_json summary_json(const Scenario& s, const CampaignSetup& setup,
                                    std::uint64_t seed, bool planned, RunLaw law,
                                    const CampaignSummary& c, const ExtraTally& extra) {
  const Dispersions& d = setup.dispersions;
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["runs"] = c.runs;
  j["seed"] = seed;
  j["model"] = d.model == DispersedModel::kActuator ? "actuator" : "full";
  j["reference"] = planned ? "planned" : "setpoint";
  j["target_px_m"] = setup.target_px;
  j["criteria"] = {{"position_error_max_m", d.touchdown.position_error_max},
                   {"speed_max_m_s", d.touchdown.speed_max},
                   {"tilt_max_deg", d.touchdown.tilt_max * kRadToDeg}};
  j["success_rate"] = c.success_rate;
  j["successes"] = c.successes;
  j["touchdowns"] = c.touchdowns;
  j["diverged"] = c.diverged;
  j["no_touchdown"] = c.runs - c.touchdowns - c.diverged;
  const char* names[3] = {"p50", "p95", "p99"};
  const double levels[3] = {50.0, 95.0, 99.0};
  nlohmann::ordered_json pos, speed;
  for (int i = 0; i < 3; ++i) {
    pos[names[i]] = optional_number(c.position_error_p[i]);
    speed[names[i]] = optional_number(c.speed_p[i]);
  }
  j["touchdown_position_error_m"] = pos;
  j["touchdown_speed_m_s"] = speed;
  j["max_tilt_deg"] = c.max_tilt * kRadToDeg;
  j["max_tilt_p99_deg"] = optional_number(c.max_tilt_p99 * kRadToDeg);
  if (law != RunLaw::kOpenLoop) j["law"] = to_string(law);
  if (law == RunLaw::kGuided) {
    const GuidanceSettings& g = *s.guidance;
    nlohmann::ordered_json gj;
    gj["rate_hz"] = g.rate_hz;
    gj["latency_s"] = g.latency;
    gj["segments"] = g.segments;
    gj["replans"] = extra.replans;
    gj["replan_failures"] = extra.failures;
    gj["runs_with_failures"] = extra.runs_with_failures;
    nlohmann::ordered_json it;
    for (int i = 0; i < 3; ++i) it[names[i]] = optional_number(percentile(extra.iterations, levels[i]));
    gj["iterations"] = it;
    j["guidance"] = gj;
  }
  if (law == RunLaw::kOracle) {
    j["oracle_plans_failed"] = extra.failures;
  }
  return j;
}

void run_montecarlo(const MonteCarloOptions& o) {
  if (o.runs < 1 || o.runs > 10000000) throw CliError("--runs: must be in [1, 1e7], got " + std::to_string(o.runs));
  campaign_directory(o.campaign, o.out, "");  // the flags' checks, before reading the scenario
  const Scenario s = load_scenario(o.scenario);
  const std::string dir = campaign_directory(o.campaign, o.out, "out/" + s.name + "/montecarlo");
  const LqrResult hover = scenario_lqr(s);
  CampaignSetup setup = scenario_campaign(s, gain_matrix(hover));
  RunLaw law = RunLaw::kOpenLoop;
  std::shared_ptr<const GuidancePlan> guidance;
  if (o.oracle && !s.planner) throw CliError("--oracle: " + s.file + " has no planner section");
  if (s.planner) {
    const PlanRun plan = plan_scenario(s);
    require_solved(s, plan, dir + "/plan");
    setup.tracking = scenario_tracking(s, hover, planned_reference(s, plan));
    if (s.motor) setup.law.motor = setup.tracking->reference.motor;  // lit at the plan's ignition
    setup.target_px = s.planner->target_px;
    if (o.oracle || (s.guidance && !o.no_guidance)) {
      Scenario with_guidance = s;
      if (!with_guidance.guidance) with_guidance.guidance.emplace();
      guidance = scenario_guidance_plan(with_guidance, hover, plan.problem, plan.result);
      law = o.oracle ? RunLaw::kOracle : RunLaw::kGuided;
    }
  }

  parallel::ItemJob job;
  job.name = "montecarlo";
  job.items = o.runs;
  job.identity = {{"scenario", parallel::file_hash(o.scenario)}, {"seed", std::to_string(o.seed)}};
  if (s.motor) job.identity.emplace_back("motor", parallel::file_hash(s.motor_file));
  if (law != RunLaw::kOpenLoop) job.identity.emplace_back("law", to_string(law));
  job.run = [&](std::int64_t index) {
    const int run = static_cast<int>(index);
    RunExtra extra;
    if (law == RunLaw::kGuided) {
      const GuidedRun g = fly_guided_run(setup, guidance, o.seed, run);
      extra.replans = static_cast<int>(g.replans.size());
      extra.failures = g.failures;
      for (const ReplanRecord& r : g.replans) {
        extra.iterations.push_back(r.iterations);
        extra.solve_ms.push_back(r.solve_ms);
      }
      return run_record(g.outcome, law, extra);
    }
    if (law == RunLaw::kOracle) {
      const OracleRun oracle = fly_oracle_run(setup, *guidance, o.seed, run);
      extra.failures = oracle.plan_solved ? 0 : 1;
      return run_record(oracle.outcome, law, extra);
    }
    return run_record(fly_run(setup, o.seed, run), law, extra);
  };
  const std::optional<parallel::Records> records =
      parallel::run_items(job, campaign_run_options(o.campaign, dir));
  if (!records) return;  // rank 0 writes the files
  make_directories(dir);
  ExtraTally extra;
  const CampaignSummary c = write_runs(*records, dir + "/runs.csv", law, &extra);
  const nlohmann::ordered_json j =
      summary_json(s, setup, o.seed, static_cast<bool>(s.planner), law, c, extra);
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
  if (law == RunLaw::kOracle) std::printf("oracle: %ld runs' truth plans failed\n", extra.failures);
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
  cmd->add_flag("--oracle", o->oracle,
                "Plan each run for its own truth vehicle and track it (the physical limit)");
  cmd->add_flag("--no-guidance", o->no_guidance, "Ignore the scenario's guidance section");
  add_campaign_flags(cmd, &o->campaign, "Runs");
  cmd->callback([o] { run_distributed([&] { run_montecarlo(*o); }); });
});

}  // namespace
}  // namespace unthrottled
