// `plan`: a direct-collocation landing trajectory on the averaged dynamics, solved with
// Ipopt. Writes DIR/reference.csv (the transcription's own interpolant, sampled
// finely, for the tracker) and DIR/plan.json; a failed solve exits 3 and writes nothing.
// With a solid motor the plan includes the ignition time.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/scenario/scenario.h"
#include "app/plan_files.h"

namespace unthrottled {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string out;
  std::string warm_start;
  bool json = false;
  bool verbose = false;
};

void run_spatial_plan(const Scenario& s, const PlanOptions& o) {
  if (!o.warm_start.empty()) throw CliError("--warm-start: not available for a spatial scenario (" + s.file + ")");
  const SpatialPlanRun run = plan_spatial_scenario(s, o.verbose);
  const std::string dir = o.out.empty() ? "out/" + s.name + "/plan" : o.out;
  require_solved(s, run, dir);
  write_plan(dir, s, run);
  const spatial::PlanResult& r = run.result;
  if (o.json) {
    std::cout << json_text(spatial_plan_json(s, run));
    return;
  }
  const spatial::State& x = r.trajectory.x.back();
  namespace st = spatial::state;
  std::printf("%s: %s (%s) in %d iterations, %.1f ms; tf = %.4f s, objective = %.6g, "
              "max defect = %.2e; touchdown p = (%+.4f, %+.4f) m, vz = %+.4f m/s -> %s\n",
              s.name.c_str(), to_string(r.status), attempts_text(r).c_str(), r.iterations, r.solve_time_ms,
              r.trajectory.tf, r.objective, r.max_defect, x[st::kPx], x[st::kPy], x[st::kVz], dir.c_str());
}

void run_plan(const PlanOptions& o) {
  const Scenario s = load_scenario(o.scenario);
  if (s.spatial) return run_spatial_plan(s, o);
  const PlanRun run = plan_scenario(s, o.warm_start, o.verbose);
  const std::string dir = o.out.empty() ? "out/" + s.name + "/plan" : o.out;
  require_solved(s, run, dir);
  write_plan(dir, s, run);
  const PlanResult& r = run.result;
  if (o.json) {
    std::cout << json_text(plan_json(s, run));
  } else {
    const State& x = r.trajectory.x.back();
    std::printf("%s: %s (%s) in %d iterations, %.1f ms; tf = %.4f s, objective = %.6g, "
                "max defect = %.2e; touchdown px = %+.4f m, vz = %+.4f m/s -> %s\n",
                s.name.c_str(), to_string(r.status), attempts_text(r).c_str(), r.iterations,
                r.solve_time_ms, r.trajectory.tf, r.objective, r.max_defect, x[state::kPx],
                x[state::kVz], dir.c_str());
    if (run.problem.motor) {
      const State& ignition = r.trajectory.x.front();
      std::printf("  ignition at t = %.4f s, pz = %.3f m, vz = %+.3f m/s; powered %.4f s, "
                  "touchdown %.3f s before burnout\n",
                  r.ignition_time(), ignition[state::kPz], ignition[state::kVz],
                  r.trajectory.powered_duration(),
                  r.ignition_time() + run.problem.motor->burn_time() - r.trajectory.tf);
    }
  }
}

const CommandRegistration kPlan(50, [](CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Optimal landing trajectory (direct collocation + Ipopt); writes reference.csv and plan.json");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file with a planner: section")->required();
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/plan)");
  cmd->add_option("--warm-start", o->warm_start,
                  "Start from a previous plan's reference.csv (overrides planner.initial_guess)");
  cmd->add_flag("--json", o->json, "Print plan.json to stdout instead of a summary line");
  cmd->add_flag("--verbose", o->verbose, "Show the planner's iteration log (the interior point's, Ipopt's where it runs)");
  cmd->callback([o] { run_plan(*o); });
});

}  // namespace
}  // namespace unthrottled
