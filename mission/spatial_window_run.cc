#include "unthrottled/mission/spatial_window_run.h"

#include <stdexcept>

#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled {

void require_spatial_window_laws(const Scenario& s, const WindowLaws& which) {
  std::string flags;
  for (const auto& [wanted, flag] : {std::pair{which.guided, "--guided"}, std::pair{which.oracle, "--oracle"},
                                     std::pair{which.oracle_after_ignition, "--oracle-after-ignition"}})
    if (wanted) flags += (flags.empty() ? "" : ", ") + std::string(flag);
  if (!flags.empty())
    throw InputError(s.file + ": window " + flags +
                     ": the guided and oracle laws are not available yet for a spatial scenario (window flies "
                     "its oscillatory and plain TVC plans open loop)");
}

spatial::WindowLaw spatial_window_law(const Scenario& s, const SpatialPlanRun& run, bool thrust_modulation) {
  const spatial::FlightSetup f =
      spatial_tracking_setups(s, spatial_planned_reference(s, run), {PlantModel::kFull}).front();
  spatial::WindowLaw w{f.law, f.tracking};
  w.law.thrust_modulation = thrust_modulation;
  return w;
}

spatial::WindowSetup spatial_window_setup(const Scenario& s, const WindowSettings& settings) {
  spatial::WindowSetup setup;
  setup.vehicle = s.spatial->vehicle;
  setup.initial_state = s.spatial->initial_state;
  setup.options.step = s.step;
  setup.options.t_max = s.t_max;
  setup.criteria = settings.criteria;
  setup.target = {s.planner->target_px, s.planner->target_py};
  return setup;
}

SpatialWindowJob spatial_window_job(const Scenario& s, const WindowLaws& which, bool verbose) {
  if (!s.spatial) throw InputError(s.file + ": the spatial window needs a spatial section");
  SpatialWindowJob job;
  job.settings = window_settings(s);
  require_spatial_window_laws(s, which);
  job.plain = plain_tvc_scenario(s);
  const Scenario* scenarios[2] = {&s, &job.plain};
  const char* names[2] = {"oscillatory", "plain"};
  for (int i = 0; i < 2; ++i) {
    SpatialLawWindow& l = job.laws.emplace_back();
    l.name = names[i];
    l.plan = plan_spatial_scenario(*scenarios[i], verbose);
    if (!l.plan.solved()) {
      job.unsolved = i;
      return job;
    }
    l.law = spatial_window_law(*scenarios[i], l.plan, i == 0);
  }
  job.setup = spatial_window_setup(s, job.settings);
  return job;
}

parallel::ItemJob window_items(const SpatialWindowJob& job) {
  return window_item_job(static_cast<int>(job.laws.size()), job.settings.grid.cells(), "",
                         [&job](int law, int cell) {
                           const SpatialLawWindow& l = job.laws[static_cast<std::size_t>(law)];
                           if (l.guidance != RunLaw::kOpenLoop)  // spatial_window_job plans none
                             throw std::logic_error("spatial window: only the open-loop laws fly");
                           return window_cell_record(spatial::fly_window_cell(job.setup, l.law, job.settings.grid, cell));
                         });
}

void collect_window_cells(const parallel::Records& records, SpatialWindowJob* job) {
  collect_window_laws(records, job->settings.grid, &job->laws);
}

std::array<double, 7> spatial_window_state_columns(const spatial::State& x) {
  namespace st = spatial::state;
  const spatial::Error r = spatial::reduced_coordinates(x);
  return {x[st::kPx], x[st::kPy], x[st::kVx], x[st::kVy], x[st::kVz], r[spatial::error::kTiltX],
          r[spatial::error::kTiltY]};
}

std::string window_csv(const std::vector<SpatialLawWindow>& laws) {
  return window_csv_rows(laws, kSpatialWindowStateColumns, spatial_window_state_columns);
}

nlohmann::ordered_json window_json(const Scenario& s, const WindowSettings& settings,
                                   const std::vector<SpatialLawWindow>& laws) {
  return window_json(s, settings, window_law_figures(laws), "spatial");
}

}  // namespace unthrottled
