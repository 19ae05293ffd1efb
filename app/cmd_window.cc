// `window`: the landing window of a solid-motor scenario. Plans the landing
// twice, for the oscillatory law and for a plain TVC law that cannot modulate thrust (its
// plan holds dT = 0), flies both plans in the full model over the scenario's grid of
// ignition-time and thrust-scale errors, and reports where each lands. --guided adds the
// oscillatory law re-planning in flight (the scenario's guidance section), --oracle the
// landing planned for each cell's truth motor, --oracle-after-ignition the same planned only
// from the motor's actual ignition (the commanded one kept: the causal limit). The cells of
// every law are parallel::run_items items (MPI ranks x threads, chunked, resumable). A spatial
// scenario flies its two plans with the full spatial model (mission/spatial_window_run.h);
// its guided and oracle laws are refused for now.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.h"
#include "app/distributed_command.h"
#include "app/errors.h"
#include "app/output.h"
#include "app/plan_files.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/mission/spatial_window_run.h"
#include "unthrottled/mission/window_run.h"
#include "unthrottled/parallel/item_runner.h"

namespace unthrottled {
namespace {

struct WindowOptions {
  std::string scenario, out;
  bool json = false, verbose = false, guided = false, oracle = false, after_ignition = false;
  CampaignFlags campaign;
};

// A planar WindowJob or a SpatialWindowJob: planned, flown and written alike.
template <class Job>
void run_window_job(const WindowOptions& o, const Scenario& s, const std::string& dir, Job& job) {
  const char* plan_dirs[2] = {"/plan_oscillatory", "/plan_plain"};
  if (!job.ready())
    require_solved(job.unsolved == 0 ? s : job.plain, job.laws[job.unsolved].plan,
                   dir + plan_dirs[job.unsolved]);
  const std::optional<parallel::Records> records =
      parallel::run_items(with_file_identity(window_items(job), o.scenario, s.motor_file),
                          campaign_run_options(o.campaign, dir));
  if (!records) return;  // rank 0 writes the files
  collect_window_cells(*records, &job);
  const auto& laws = job.laws;

  make_directories(dir);
  write_plan(dir + plan_dirs[0], s, laws[0].plan);
  write_plan(dir + plan_dirs[1], job.plain, laws[1].plan);
  write_file_atomic(dir + "/window.csv", window_csv(laws));
  const nlohmann::ordered_json j = window_json(s, job.settings, laws);
  write_file_atomic(dir + "/window.json", json_text(j));
  records->discard();
  if (o.json) {
    std::cout << json_text(j);
    return;
  }
  const WindowGrid& g = job.settings.grid;
  std::printf("grid: ignition error [%+.3f, %+.3f] s x %d, thrust scale [%.3f, %.3f] x %d\n",
              g.ignition_error_min, g.ignition_error_max, g.ignition_points, g.thrust_scale_min,
              g.thrust_scale_max, g.thrust_points);
  for (const auto& l : laws)
    std::printf("%-12s plan ignition t = %.3f s: lands in %4d of %d cells, area %.5f s\n", l.name,
                l.plan.result.trajectory.ignition_time, l.area.landed, g.cells(), l.area.area);
  if (laws[1].area.area > 0.0)
    std::printf("area ratio oscillatory / plain = %.2f\n", laws[0].area.area / laws[1].area.area);
  else
    std::printf("area ratio: the plain TVC law lands nowhere on this grid\n");
  if (j.contains("guided_cells_ratio"))
    for (const auto& [key, value] : j["guided_cells_ratio"].items())
      if (value.is_number())
        std::printf("landed cells guided / %s = %.2f\n", key.c_str(), value.template get<double>());
  std::printf("-> %s (window.csv, window.json, plan_oscillatory/, plan_plain/)\n", dir.c_str());
}

void run_window(const WindowOptions& o) {
  campaign_directory(o.campaign, o.out, "");  // the flags' checks, before reading the scenario
  const Scenario s = load_scenario(o.scenario);
  window_settings(s);  // a scenario without a motor refused before anything is planned
  const WindowLaws which{.guided = o.guided, .oracle = o.oracle,
                         .oracle_after_ignition = o.after_ignition};
  if (s.spatial) require_spatial_window_laws(s, which);  // refused before anything is planned
  const std::string dir = campaign_directory(o.campaign, o.out, "out/" + s.name + "/window");
  if (s.spatial) {
    SpatialWindowJob job = spatial_window_job(s, which, o.verbose);
    return run_window_job(o, s, dir, job);
  }
  WindowJob job = window_job(s, which, o.verbose);
  run_window_job(o, s, dir, job);
}

const CommandRegistration kWindow(58, [](CLI::App& app) {
  auto o = std::make_shared<WindowOptions>();
  CLI::App* cmd = app.add_subcommand(
      "window", "Landing window of a solid-motor scenario over ignition-time and thrust errors, "
                "oscillatory law vs. plain TVC (optionally guided and oracle)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file with motor: and planner: sections")
      ->required();
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/window)");
  cmd->add_flag("--json", o->json, "Print window.json instead of a table");
  cmd->add_flag("--verbose", o->verbose, "Show the planner's iteration logs");
  cmd->add_flag("--guided", o->guided,
                "Add the oscillatory law re-planning in flight (the scenario's guidance section)");
  cmd->add_flag("--oracle", o->oracle,
                "Add the oracle: each cell planned before the flight for its truth motor");
  cmd->add_flag("--oracle-after-ignition", o->after_ignition,
                "Add the oracle knowing each cell's truth motor only from its ignition on "
                "(commanded at the pre-flight plan's ignition: the causal limit)");
  add_campaign_flags(cmd, &o->campaign, "Cells");
  cmd->callback([o] { run_distributed([&] { run_window(*o); }); });
});

}  // namespace
}  // namespace unthrottled
