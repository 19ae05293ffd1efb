// `window`: the landing window of a solid-motor scenario. Plans the landing
// twice, for the oscillatory law and for a plain TVC law that cannot modulate thrust (its
// plan holds dT = 0), flies both plans in the full model over the scenario's grid of
// ignition-time and thrust-scale errors, and reports where each lands. --guided adds the
// oscillatory law re-planning in flight (the scenario's guidance section), --oracle the
// landing planned for each cell's truth motor, --oracle-after-ignition the same planned only
// from the motor's actual ignition (the commanded one kept: the causal limit). The cells of
// every law are parallel::run_items items (MPI ranks x threads, chunked, resumable).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>

#include "app/commands.h"
#include "app/distributed_command.h"
#include "app/errors.h"
#include "app/output.h"
#include "app/plan_files.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/mission/window_run.h"
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/parallel/record.h"

namespace unthrottled {
namespace {

struct WindowOptions {
  std::string scenario, out;
  bool json = false, verbose = false, guided = false, oracle = false, after_ignition = false;
  CampaignFlags campaign;
};

// A cell's outcome as a record (every bit of the doubles), and back.
std::string cell_record(const WindowCell& c) {
  parallel::RecordWriter w;
  w.i64(static_cast<std::int64_t>(c.stop_reason)).f64(c.stop_time);
  for (int i = 0; i < kStateDim; ++i) w.f64(c.final_state[i]);
  w.f64(c.position_error).f64(c.speed).f64(c.tilt).boolean(c.landed);
  return w.take();
}

WindowCell read_cell(std::string_view record, const WindowGrid& grid, int cell) {
  parallel::RecordReader r(record);
  WindowCell c;
  c.cell = cell;
  c.ignition_error = grid.ignition_error(cell);
  c.thrust_scale = grid.thrust_scale(cell);
  c.stop_reason = static_cast<StopReason>(r.i64());
  c.stop_time = r.f64();
  for (int i = 0; i < kStateDim; ++i) c.final_state[i] = r.f64();
  c.position_error = r.f64();
  c.speed = r.f64();
  c.tilt = r.f64();
  c.landed = r.boolean();
  return c;
}

std::string window_csv(const std::vector<LawWindow>& laws) {
  std::ostringstream out;
  out << "law,ignition_error_s,thrust_scale,landed,stop,t_stop,px,vx,vz,theta,position_error,"
         "speed,tilt\n";
  for (const LawWindow& l : laws)
    for (const WindowCell& c : l.cells) {
      const State& x = c.final_state;
      out << l.name << ',' << number_text(c.ignition_error) << ',' << number_text(c.thrust_scale)
          << ',' << (c.landed ? 1 : 0) << ',' << to_string(c.stop_reason) << ','
          << number_text(c.stop_time) << ',' << number_text(x[state::kPx]) << ','
          << number_text(x[state::kVx]) << ',' << number_text(x[state::kVz]) << ','
          << number_text(x[state::kTheta]) << ',' << number_text(c.position_error) << ','
          << number_text(c.speed) << ',' << number_text(c.tilt) << '\n';
    }
  return out.str();
}

void run_window(const WindowOptions& o) {
  campaign_directory(o.campaign, o.out, "");  // the flags' checks, before reading the scenario
  const Scenario s = load_planar_scenario(o.scenario, "window");
  const WindowSettings settings = window_settings(s);
  const std::string dir = campaign_directory(o.campaign, o.out, "out/" + s.name + "/window");

  const Scenario plain_scenario = plain_tvc_scenario(s);
  std::vector<LawWindow> laws(2);
  laws[0].name = "oscillatory";
  laws[0].plan = plan_scenario(s, "", o.verbose);
  require_solved(s, laws[0].plan, dir + "/plan_oscillatory");
  laws[0].law = window_law(s, laws[0].plan, true);
  laws[1].name = "plain";
  laws[1].plan = plan_scenario(plain_scenario, "", o.verbose);
  require_solved(plain_scenario, laws[1].plan, dir + "/plan_plain");
  laws[1].law = window_law(plain_scenario, laws[1].plan, false);
  std::optional<GuidedWindowSetup> guided;
  if (o.guided || o.oracle || o.after_ignition)
    guided = guided_window_setup(s, settings, o.guided);
  std::string law_names = "oscillatory,plain";
  for (const auto& [wanted, name, how] :
       {std::tuple{o.guided, "guided", RunLaw::kGuided},
        std::tuple{o.oracle, "oracle", RunLaw::kOracle},
        std::tuple{o.after_ignition, "oracle_after_ignition",
                   RunLaw::kOracleAfterIgnition}}) {
    if (!wanted) continue;
    LawWindow& l = laws.emplace_back();
    l.name = name;
    l.plan = how == RunLaw::kOracle ? guided->pre_flight : guided->commanded_pre_flight;
    l.law = laws[0].law;
    l.guidance = how;
    law_names += std::string(",") + name;
  }

  const WindowSetup setup = window_setup(s, settings);
  const WindowGrid& grid = settings.grid;
  const int cells = grid.cells();

  // Items: the cells of each law in turn (oscillatory, plain, then guided and the oracles).
  parallel::ItemJob job;
  job.name = "window";
  job.items = static_cast<std::int64_t>(laws.size()) * cells;
  job.identity = {{"scenario", parallel::file_hash(o.scenario)},
                  {"motor", parallel::file_hash(s.motor_file)}};
  if (guided) job.identity.emplace_back("laws", law_names);  // the two-law job's identity kept
  job.run = [&](std::int64_t item) {
    const LawWindow& l = laws[static_cast<std::size_t>(item / cells)];
    const int cell = static_cast<int>(item % cells);
    if (l.guidance == RunLaw::kOpenLoop) return cell_record(fly_window_cell(setup, l.law, grid, cell));
    // The guided law and the after-ignition oracle command the design plan's ignition.
    const bool commanded = l.guidance != RunLaw::kOracle;
    return cell_record(fly_guided_window_cell(
        commanded ? guided->commanded_setup : guided->setup,
        commanded ? guided->commanded_plan : guided->plan, l.guidance, grid, cell));
  };
  const std::optional<parallel::Records> records =
      parallel::run_items(job, campaign_run_options(o.campaign, dir));
  if (!records) return;  // rank 0 writes the files
  for (LawWindow& l : laws) l.cells.reserve(cells);
  records->for_each([&](std::int64_t item, std::string_view record) {
    const int law = static_cast<int>(item / cells), cell = static_cast<int>(item % cells);
    laws[law].cells.push_back(read_cell(record, grid, cell));
  });
  for (LawWindow& l : laws) l.area = window_area(grid, l.cells);

  make_directories(dir);
  write_plan(dir + "/plan_oscillatory", s, laws[0].plan);
  write_plan(dir + "/plan_plain", plain_scenario, laws[1].plan);
  write_file_atomic(dir + "/window.csv", window_csv(laws));
  const nlohmann::ordered_json j = window_json(s, settings, laws);
  write_file_atomic(dir + "/window.json", json_text(j));
  records->discard();
  if (o.json) {
    std::cout << json_text(j);
    return;
  }
  const WindowGrid& g = settings.grid;
  std::printf("grid: ignition error [%+.3f, %+.3f] s x %d, thrust scale [%.3f, %.3f] x %d\n",
              g.ignition_error_min, g.ignition_error_max, g.ignition_points, g.thrust_scale_min,
              g.thrust_scale_max, g.thrust_points);
  for (const LawWindow& l : laws)
    std::printf("%-12s plan ignition t = %.3f s: lands in %4d of %d cells, area %.5f s\n", l.name,
                l.plan.result.trajectory.ignition_time, l.area.landed, g.cells(), l.area.area);
  if (laws[1].area.area > 0.0)
    std::printf("area ratio oscillatory / plain = %.2f\n", laws[0].area.area / laws[1].area.area);
  else
    std::printf("area ratio: the plain TVC law lands nowhere on this grid\n");
  if (j.contains("guided_cells_ratio"))
    for (const auto& [key, value] : j["guided_cells_ratio"].items())
      if (value.is_number())
        std::printf("landed cells guided / %s = %.2f\n", key.c_str(), value.get<double>());
  std::printf("-> %s (window.csv, window.json, plan_oscillatory/, plan_plain/)\n", dir.c_str());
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
