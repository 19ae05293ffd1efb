#include "unthrottled/mission/window_tables.h"

#include <utility>

#include "unthrottled/sim/units.h"

namespace unthrottled {

parallel::ItemJob window_item_job(int laws, int cells, const std::string& law_names,
                                  std::function<std::string(int law, int cell)> cell_record) {
  parallel::ItemJob items;
  items.name = "window";
  items.items = static_cast<std::int64_t>(laws) * cells;
  if (!law_names.empty()) items.identity.emplace_back("laws", law_names);
  items.run = [cells, record = std::move(cell_record)](std::int64_t item) {
    return record(static_cast<int>(item / cells), static_cast<int>(item % cells));
  };
  return items;
}

nlohmann::ordered_json window_json(const Scenario& s, const WindowSettings& w,
                                   const std::vector<WindowLawFigures>& laws, const char* model) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  if (model) j["model"] = model;
  j["motor"] = s.motor->curve().name;
  const WindowGrid& g = w.grid;
  j["grid"] = {{"ignition_error_s", {g.ignition_error_min, g.ignition_error_max}},
               {"ignition_points", g.ignition_points},
               {"thrust_scale", {g.thrust_scale_min, g.thrust_scale_max}},
               {"thrust_points", g.thrust_points},
               {"cell_area_s", g.cell_area()}};
  j["touchdown"] = {{"position_error_max_m", w.criteria.position_error_max},
                    {"speed_max_m_s", w.criteria.speed_max},
                    {"tilt_max_deg", w.criteria.tilt_max * kRadToDeg}};
  for (const WindowLawFigures& l : laws)
    j["laws"][l.name] = {{"plan_ignition_time_s", l.plan_ignition_time},
                         {"plan_touchdown_time_s", l.plan_touchdown_time},
                         {"plan_objective", l.plan_objective},
                         {"landed_cells", l.area.landed},
                         {"cells", g.cells()},
                         {"area_s", l.area.area}};
  const double plain = laws[1].area.area, osc = laws[0].area.area;
  if (plain > 0.0) j["area_ratio"] = osc / plain;
  else j["area_ratio"] = nullptr;  // the plain law lands nowhere on the grid
  const WindowLawFigures* guided = nullptr;
  const WindowLawFigures* oracle = nullptr;
  const WindowLawFigures* after_ignition = nullptr;
  for (const WindowLawFigures& l : laws) {
    if (l.guidance == RunLaw::kGuided) guided = &l;
    if (l.guidance == RunLaw::kOracle) oracle = &l;
    if (l.guidance == RunLaw::kOracleAfterIgnition) after_ignition = &l;
  }
  auto ratio = [](int a, int b) {
    return b > 0 ? nlohmann::ordered_json(static_cast<double>(a) / b) : nlohmann::ordered_json(nullptr);
  };
  if (guided) {
    j["guided_cells_ratio"]["oscillatory"] = ratio(guided->area.landed, laws[0].area.landed);
    if (oracle) j["guided_cells_ratio"]["oracle"] = ratio(guided->area.landed, oracle->area.landed);
    if (after_ignition)
      j["guided_cells_ratio"]["oracle_after_ignition"] = ratio(guided->area.landed, after_ignition->area.landed);
  }
  return j;
}

}  // namespace unthrottled
