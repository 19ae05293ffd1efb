// `fly`: the whole job in one command: plan the landing, fly the plan with every model the
// scenario's tracking section lists, and compare planned with flown.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/errors.h"
#include "app/flight_report.h"
#include "app/guided_report.h"
#include "app/output.h"
#include "app/plan_files.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/mission/spatial_guided_fly.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

struct FlyOptions {
  std::string scenario, out;
  bool json = false, verbose = false;
  bool no_guidance = false;
  GuidedTruth truth;
};

void run_spatial_fly(const Scenario& s, const FlyOptions& o, const std::string& dir) {
  const SpatialPlanRun run = plan_spatial_scenario(s, o.verbose);
  require_solved(s, run, dir + "/plan");
  const std::vector<SpatialTrackedFlight> flights = fly_spatial_plan(s, run);
  write_plan(dir + "/plan", s, run);
  for (const SpatialTrackedFlight& f : flights)
    write_spatial_flight(dir + "/" + to_string(f.flight.record.model), s, f.flight.setup, f.flight.record);
  nlohmann::ordered_json summary = spatial_fly_json(s, run, flights);
  const bool dispersed = o.truth.dispersed_run >= 0;
  if (s.guidance && !o.no_guidance)
    summary["guidance"] = dispersed ? fly_spatial_dispersed_guided(s, run, o.truth.dispersed_run, o.truth.seed,
                                                                   dir + "/guided")
                                    : spatial_guided_json(s, run);
  write_file_atomic(dir + "/compare.json", json_text(summary));
  if (o.json) {
    std::cout << json_text(summary);
    return;
  }
  const spatial::PlanResult& r = run.result;
  const spatial::State& xf = r.trajectory.x.back();
  std::printf("plan: %s in %d iterations (%.0f ms), tf = %.3f s, touchdown p = (%+.4f, %+.4f) m, vz = %+.4f m/s\n",
              to_string(r.status), r.iterations, r.solve_time_ms, r.trajectory.tf, xf[spatial::state::kPx],
              xf[spatial::state::kPy], xf[spatial::state::kVz]);
  std::printf("%-9s %-10s %9s %10s %12s %10s %10s %9s\n", "model", "stop", "t [s]", "dt [s]", "dpos_td [m]",
              "vz [m/s]", "max dev [m]", "tilt [deg]");
  for (const SpatialTrackedFlight& f : flights) {
    const SpatialComparison& c = f.comparison;
    std::printf("%-9s %-10s %9.3f %+10.4f %12.4f %+10.4f %10.4f %9.2f\n", to_string(f.flight.record.model),
                to_string(f.flight.record.stop_reason), f.flight.record.t.back(), c.touchdown_time_error_s,
                c.touchdown_position_error_m, c.touchdown_vz_mps, c.max_position_deviation_m, c.max_tilt_deg);
  }
  if (summary.contains("guidance") && dispersed) {
    print_guided_summary(summary["guidance"]);
  } else if (summary.contains("guidance")) {
    const nlohmann::ordered_json& g = summary["guidance"];
    std::printf("guided   %-10s %9.3f %10s %12.4f  speed %.4f m/s, %zu re-plans\n",
                g["stop_reason"].get<std::string>().c_str(), g["stop_time_s"].get<double>(), "",
                g["touchdown_position_error_m"].get<double>(), g["touchdown_speed_mps"].get<double>(),
                g["replans"].size());
  }
  std::printf("-> %s (plan/, one folder per model, %scompare.json)\n", dir.c_str(),
              summary.contains("guidance") && dispersed ? "guided/, " : "");
}

void run_fly(const FlyOptions& o) {
  const Scenario s = load_scenario(o.scenario);
  const std::string dir = o.out.empty() ? "out/" + s.name + "/fly" : o.out;
  if (s.spatial) return run_spatial_fly(s, o, dir);
  const PlanRun run = plan_scenario(s, "", o.verbose);
  require_solved(s, run, dir + "/plan");
  const std::vector<TrackedFlight> flights = fly_plan(s, run);

  write_plan(dir + "/plan", s, run);
  for (const TrackedFlight& f : flights)
    write_flight(dir + "/" + to_string(f.flight.record.model), s, f.flight.setup, f.flight.record);
  nlohmann::ordered_json summary = fly_json(s, run, flights);
  if (s.guidance && !o.no_guidance && !flights.empty())
    summary["guidance"] = fly_guided(s, run, flights.front().flight.setup.tracking, o.truth,
                                     dir + "/plan/reference.csv", dir + "/guided");
  const nlohmann::ordered_json& comparisons = summary["compare"];
  write_file_atomic(dir + "/compare.json", json_text(summary));

  if (o.json) {
    std::cout << json_text(summary);
    return;
  }
  const PlanResult& r = run.result;
  const SolveAttempt& last = r.final_attempt();
  const std::string how = last.solver == NlpSolver::kInteriorPoint ? "solved by the interior point"
                                                                  : last.message + " (Ipopt)";
  std::printf("plan: %s in %d iterations (%.0f ms), tf = %.3f s, touchdown px = %+.4f m, vz = %+.4f m/s\n",
              how.c_str(), r.iterations, r.solve_time_ms, r.trajectory.tf,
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
  if (summary.contains("guidance")) print_guided_summary(summary["guidance"]);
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
  cmd->add_flag("--verbose", o->verbose, "Show the planner's iteration log (the interior point's, Ipopt's where it runs)");
  cmd->add_flag("--no-guidance", o->no_guidance, "Skip the guided flight of a guidance: section");
  cmd->add_option("--dispersed-run", o->truth.dispersed_run,
                  "Guided flight: fly this run of the dispersions instead of the nominal truth");
  cmd->add_option("--seed", o->truth.seed, "Seed of --dispersed-run (as montecarlo --seed)");
  cmd->callback([o] { run_fly(*o); });
});

}  // namespace
}  // namespace unthrottled
