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

#include "app/commands.h"
#include "app/distributed_command.h"
#include "app/errors.h"
#include "app/output.h"
#include "app/plan_files.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/monte_carlo.h"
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
  CampaignFlags campaign;
};

nlohmann::ordered_json optional_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

constexpr const char* kRunsHeader =
    "run,thrust_scale,mass_scale,inertia_scale,lever_arm_scale,px0,pz0,vx0,vz0,theta0_deg,"
    "q0_deg_s,actuator_wn_rad_s,actuator_damping,misalignment_deg,wind_x_n,wind_z_n,delay_s,"
    "stop_reason,stop_time_s,px,pz,vx,vz,theta_deg,position_error_m,speed_m_s,tilt_deg,"
    "max_tilt_deg,success\n";

// One line of runs.csv: the run's draws and outcome.
std::string runs_row(const RunOutcome& o) {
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
  csv += o.success ? "1\n" : "0\n";
  return csv;
}

// A run's record: its runs.csv line and, bit for bit, what the summary needs.
std::string run_record(const RunOutcome& o) {
  parallel::RecordWriter w;
  w.text(runs_row(o)).i64(static_cast<int>(o.flight.stop_reason)).f64(o.position_error);
  w.f64(o.speed).f64(o.flight.max_tilt).boolean(o.success);
  return w.take();
}

// Streams runs.csv through a temporary file and a rename (the campaign may not fit in memory).
CampaignSummary write_runs(const parallel::Records& records, const std::string& path) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  CampaignTally tally;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << kRunsHeader;
    records.for_each([&](std::int64_t, std::string_view record) {
      parallel::RecordReader r(record);
      const std::string_view row = r.text();
      out.write(row.data(), static_cast<std::streamsize>(row.size()));
      const auto stop = static_cast<StopReason>(r.i64());
      const double position_error = r.f64(), speed = r.f64(), max_tilt = r.f64();
      tally.add(stop, position_error, speed, max_tilt, r.boolean());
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
                                    std::uint64_t seed, bool planned,
                                    const CampaignSummary& c) {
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
  nlohmann::ordered_json pos, speed;
  for (int i = 0; i < 3; ++i) {
    pos[names[i]] = optional_number(c.position_error_p[i]);
    speed[names[i]] = optional_number(c.speed_p[i]);
  }
  j["touchdown_position_error_m"] = pos;
  j["touchdown_speed_m_s"] = speed;
  j["max_tilt_deg"] = c.max_tilt * kRadToDeg;
  j["max_tilt_p99_deg"] = optional_number(c.max_tilt_p99 * kRadToDeg);
  return j;
}

void run_montecarlo(const MonteCarloOptions& o) {
  if (o.runs < 1 || o.runs > 10000000) throw CliError("--runs: must be in [1, 1e7], got " + std::to_string(o.runs));
  campaign_directory(o.campaign, o.out, "");  // the flags' checks, before reading the scenario
  const Scenario s = load_scenario(o.scenario);
  const std::string dir = campaign_directory(o.campaign, o.out, "out/" + s.name + "/montecarlo");
  const LqrResult hover = scenario_lqr(s);
  CampaignSetup setup = scenario_campaign(s, gain_matrix(hover));
  if (s.planner) {
    const PlanRun plan = plan_scenario(s);
    require_solved(s, plan, dir + "/plan");
    setup.tracking = scenario_tracking(s, hover, planned_reference(s, plan));
    if (s.motor) setup.law.motor = setup.tracking->reference.motor;  // lit at the plan's ignition
    setup.target_px = s.planner->target_px;
  }

  parallel::ItemJob job;
  job.name = "montecarlo";
  job.items = o.runs;
  job.identity = {{"scenario", parallel::file_hash(o.scenario)}, {"seed", std::to_string(o.seed)}};
  if (s.motor) job.identity.emplace_back("motor", parallel::file_hash(s.motor_file));
  job.run = [&](std::int64_t run) { return run_record(fly_run(setup, o.seed, static_cast<int>(run))); };
  const std::optional<parallel::Records> records =
      parallel::run_items(job, campaign_run_options(o.campaign, dir));
  if (!records) return;  // rank 0 writes the files
  make_directories(dir);
  const CampaignSummary c = write_runs(*records, dir + "/runs.csv");
  const nlohmann::ordered_json j = summary_json(s, setup, o.seed, static_cast<bool>(s.planner), c);
  write_file_atomic(dir + "/summary.json", json_text(j));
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
  std::printf("-> %s (runs.csv, summary.json)\n", dir.c_str());
}

const CommandRegistration kMonteCarlo(80, [](CLI::App& app) {
  auto o = std::make_shared<MonteCarloOptions>();
  CLI::App* cmd = app.add_subcommand("montecarlo", "Dispersed closed-loop landings of a scenario");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file (spreads in its dispersions: section)")->required();
  cmd->add_option("--runs", o->runs, "Number of runs")->required();
  cmd->add_option("--seed", o->seed, "Random seed (a run's draws depend only on seed and index)");
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/montecarlo)");
  cmd->add_flag("--json", o->json, "Print summary.json instead of the text report");
  add_campaign_flags(cmd, &o->campaign, "Runs");
  cmd->callback([o] { run_distributed([&] { run_montecarlo(*o); }); });
});

}  // namespace
}  // namespace unthrottled
