// `fly`: the whole job in one command: plan the landing, fly the plan with every model the
// scenario's tracking section lists, and compare planned with flown.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/flight_report.h"
#include "app/guided_report.h"
#include "app/output.h"
#include "app/plan_files.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

struct FlyOptions {
  std::string scenario, out;
  bool json = false, verbose = false;
  bool no_guidance = false;
  int dispersed_run = -1;  // >= 0: the guided flight flies this run of the dispersions
  std::uint64_t seed = 1;
};

nlohmann::ordered_json outcome_json(const RunOutcome& o) {
  return {{"stop_reason", to_string(o.flight.stop_reason)}, {"stop_time_s", o.flight.stop_time},
          {"position_error_m", o.position_error}, {"speed_m_s", o.speed},
          {"tilt_deg", o.tilt * 180.0 / 3.141592653589793}, {"success", o.success}};
}

// The guided flight (and, on the same draw, the open-loop one) in the dispersed closed loop:
// nominal truth, or run `o.dispersed_run` of the scenario's dispersions. Writes DIR/guided/.
nlohmann::ordered_json fly_guided(const FlyOptions& o, const Scenario& s, const LqrResult& hover,
                                  const PlanRun& run, const std::string& dir,
                                  const std::shared_ptr<const Tracking>& tracking) {
  CampaignSetup setup = scenario_campaign(s, gain_matrix(hover));
  if (o.dispersed_run < 0) setup.dispersions = without_spreads(setup.dispersions);
  setup.tracking = tracking;
  setup.target_px = s.planner->target_px;
  const auto plan = scenario_guidance_plan(s, hover, run.problem, run.result);
  const int index = std::max(0, o.dispersed_run);
  std::vector<DispersedSample> guided_trace, open_trace;
  const GuidedRun guided = fly_guided_run(setup, plan, o.seed, index, &guided_trace);
  RunRandom random(o.seed, static_cast<std::uint64_t>(index));
  const RunDraw draw = draw_run(setup, &random);
  const RunOutcome open = fly_drawn(setup, index, draw, &random, nullptr, &open_trace);
  const std::string guided_dir = dir + "/guided";
  make_directories(guided_dir);
  write_file_atomic(guided_dir + "/trajectory.csv", guided_trajectory_csv(guided_trace, setup.law));
  write_file_atomic(guided_dir + "/open_loop_trajectory.csv", guided_trajectory_csv(open_trace, setup.law));
  write_file_atomic(guided_dir + "/replans.csv", replans_csv(guided.replans));
  nlohmann::ordered_json j;
  j["truth"] = o.dispersed_run < 0 ? "nominal" : "dispersed";
  if (o.dispersed_run >= 0) {
    j["run"] = index;
    j["seed"] = o.seed;
  }
  j["guided"] = outcome_json(guided.outcome);
  j["open_loop"] = outcome_json(open);
  j["replans"] = replans_json(guided.replans);
  const CsvTable planned = read_csv(dir + "/plan/reference.csv");
  j["compare"] = comparison_json(compare_trajectories(trajectory_samples(planned),
                                                      trajectory_samples(read_csv(guided_dir + "/trajectory.csv"))));
  return j;
}

void run_fly(const FlyOptions& o) {
  const Scenario s = load_scenario(o.scenario);
  const std::string dir = o.out.empty() ? "out/" + s.name + "/fly" : o.out;
  const PlanRun run = plan_scenario(s, "", o.verbose);
  require_solved(s, run, dir + "/plan");
  const std::vector<TrackedFlight> flights = fly_plan(s, run);

  write_plan(dir + "/plan", s, run);
  for (const TrackedFlight& f : flights)
    write_flight(dir + "/" + to_string(f.flight.record.model), s, f.flight.setup, f.flight.record);
  nlohmann::ordered_json summary = fly_json(s, run, flights);
  if (s.guidance && !o.no_guidance && !flights.empty())
    summary["guidance"] = fly_guided(o, s, scenario_lqr(s), run, dir, flights.front().flight.setup.tracking);
  const nlohmann::ordered_json& comparisons = summary["compare"];
  write_file_atomic(dir + "/compare.json", json_text(summary));

  if (o.json) {
    std::cout << json_text(summary);
    return;
  }
  const PlanResult& r = run.result;
  std::printf("plan: %s in %d iterations (%.0f ms), tf = %.3f s, touchdown px = %+.4f m, vz = %+.4f m/s\n",
              r.ipopt_status.c_str(), r.iterations, r.solve_time_ms, r.trajectory.tf,
              r.trajectory.x.back()[state::kPx], r.trajectory.x.back()[state::kVz]);
  std::printf("%-9s %-10s %9s %10s %12s %10s %10s %10s\n", "model", "stop", "t [s]", "dt [s]",
              "dpos_td [m]", "vz [m/s]", "max dev [m]", "rms px,pz");
  for (const TrackedFlight& f : flights) {
    const FlightRecord& flight = f.flight.record;
    const auto& c = comparisons[to_string(flight.model)];
    std::printf("%-9s %-10s %9.3f %+10.4f %12.4f %+10.4f %10.4f %6.4f,%.4f\n",
                to_string(flight.model), to_string(flight.stop_reason), flight.t.back(), c["touchdown_time_error_s"].get<double>(),
                c["touchdown_position_error_m"].get<double>(), c["touchdown_vz_mps"].get<double>(),
                c["max_position_deviation_m"].get<double>(), c["rms"]["px"].get<double>(),
                c["rms"]["pz"].get<double>());
  }
  if (summary.contains("guidance")) {
    const auto& g = summary["guidance"];
    for (const char* law : {"open_loop", "guided"})
      std::printf("%-9s %-10s %9.3f  position error %.4f m, speed %.4f m/s, %s\n", law,
                  g[law]["stop_reason"].get<std::string>().c_str(), g[law]["stop_time_s"].get<double>(),
                  g[law]["position_error_m"].get<double>(), g[law]["speed_m_s"].get<double>(),
                  g[law]["success"].get<bool>() ? "success" : "FAILS the touchdown criteria");
    std::printf("re-plans: %d (%d failed)\n", g["replans"]["replans"].get<int>(),
                g["replans"]["replan_failures"].get<int>());
  }
  std::printf("-> %s (plan/, one folder per model, %scompare.json)\n", dir.c_str(),
              summary.contains("guidance") ? "guided/, " : "");
}

const CommandRegistration kFly(55, [](CLI::App& app) {
  auto o = std::make_shared<FlyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fly", "Plan, fly the plan with every model of tracking.models, compare planned vs flown");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file with a planner: section")->required();
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/fly)");
  cmd->add_flag("--json", o->json, "Print compare.json instead of a table");
  cmd->add_flag("--verbose", o->verbose, "Show Ipopt's iteration log");
  cmd->add_flag("--no-guidance", o->no_guidance, "Skip the guided flight of a guidance: section");
  cmd->add_option("--dispersed-run", o->dispersed_run,
                  "Guided flight: fly this run of the dispersions instead of the nominal truth");
  cmd->add_option("--seed", o->seed, "Seed of --dispersed-run (as montecarlo --seed)");
  cmd->callback([o] { run_fly(*o); });
});

}  // namespace
}  // namespace unthrottled
