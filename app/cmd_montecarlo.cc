// `montecarlo`: N dispersed closed-loop landings of a scenario (issue 6). The truth vehicle,
// actuator, disturbances, sensor noise and delay are drawn from the scenario's
// `dispersions:` section (app/scenario_dispersions.h); the law keeps the nominal vehicle.
// With a planner section the landing is planned once and every run flies that reference.
// Writes DIR/runs.csv (draws and outcome per run) and DIR/summary.json; the bytes depend
// only on the scenario, N and the seed, not on --threads.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <numbers>
#include <string>

#include "app/commands.h"
#include "app/errors.h"
#include "app/output.h"
#include "app/plan_run.h"
#include "app/scenario.h"
#include "app/scenario_dispersions.h"
#include "app/setup.h"
#include "campaign/monte_carlo.h"

namespace unthrottled {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct MonteCarloOptions {
  std::string scenario, out;
  int runs = 100;
  std::uint64_t seed = 1;
  int threads = 0;
  bool json = false;
};

nlohmann::ordered_json optional_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

std::string runs_csv(const std::vector<RunOutcome>& outcomes) {
  std::string csv =
      "run,thrust_scale,mass_scale,inertia_scale,lever_arm_scale,px0,pz0,vx0,vz0,theta0_deg,"
      "q0_deg_s,actuator_wn_rad_s,actuator_damping,misalignment_deg,wind_x_n,wind_z_n,delay_s,"
      "stop_reason,stop_time_s,px,pz,vx,vz,theta_deg,position_error_m,speed_m_s,tilt_deg,"
      "max_tilt_deg,success\n";
  for (const RunOutcome& o : outcomes) {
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
  }
  return csv;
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
  if (o.threads < 0) throw CliError("--threads: must be >= 0 (0: all cores)");
  const Scenario s = load_scenario(o.scenario);
  const std::string dir = o.out.empty() ? "out/" + s.name + "/montecarlo" : o.out;
  const LqrResult hover = scenario_lqr(s);
  CampaignSetup setup = scenario_campaign(s, gain_matrix(hover));
  if (s.planner) {
    const PlanRun plan = plan_scenario(s);
    require_solved(s, plan, dir + "/plan");
    setup.tracking = scenario_tracking(s, hover, planned_reference(s, plan));
    setup.target_px = s.planner->target_px;
  }

  const bool bar = isatty(STDERR_FILENO) != 0;
  std::mutex print;
  int shown = -1;
  auto progress = [&](int done) {
    if (!bar) return;
    const int percent = static_cast<int>(100LL * done / o.runs);
    std::lock_guard lock(print);
    if (percent == shown) return;
    shown = percent;
    const int width = 40, filled = width * percent / 100;
    std::fprintf(stderr, "\r[%s%s] %3d%% %d/%d", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), percent, done, o.runs);
    if (done == o.runs) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
  const std::vector<RunOutcome> outcomes = run_campaign(setup, o.seed, o.runs, o.threads, progress);
  const CampaignSummary c = summarize(outcomes);
  const nlohmann::ordered_json j = summary_json(s, setup, o.seed, static_cast<bool>(s.planner), c);
  make_directories(dir);
  write_file_atomic(dir + "/runs.csv", runs_csv(outcomes));
  write_file_atomic(dir + "/summary.json", json_text(j));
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
  cmd->add_option("--threads", o->threads, "Worker threads (0: all cores); results do not depend on it");
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/montecarlo)");
  cmd->add_flag("--json", o->json, "Print summary.json instead of the text report");
  cmd->callback([o] { run_montecarlo(*o); });
});

}  // namespace
}  // namespace unthrottled
