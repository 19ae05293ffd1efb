// What the planar window (window_run.h) and the spatial one (spatial_window_run.h) share past
// their cells: a law's cells, a cell as a parallel::run_items record (every bit) and back,
// the item job over every law's cells, the records collected into the laws, window.csv's
// rows (the lander's final-state columns between the shared ones) and window.json.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/mission/number_text.h"
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/parallel/record.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// One law of a window: its plan, its law with tracking, its cells and their area.
template <class Plan, class Law, class Cell>
struct LawWindowOf {
  const char* name = "";
  Plan plan;
  Law law;                              ///< the open-loop laws'
  RunLaw guidance = RunLaw::kOpenLoop;  ///< otherwise the cells fly guided or by an oracle
  std::vector<Cell> cells;
  WindowArea area;
};

/// A cell's outcome as a record (every bit of the doubles), and back.
template <class StateVector>
std::string window_cell_record(const WindowCellOf<StateVector>& c) {
  parallel::RecordWriter w;
  w.i64(static_cast<std::int64_t>(c.stop_reason)).f64(c.stop_time);
  for (int i = 0; i < c.final_state.size(); ++i) w.f64(c.final_state[i]);
  w.f64(c.position_error).f64(c.speed).f64(c.tilt).boolean(c.landed);
  return w.take();
}

template <class StateVector>
WindowCellOf<StateVector> read_window_cell(std::string_view record, const WindowGrid& grid, int cell) {
  parallel::RecordReader r(record);
  WindowCellOf<StateVector> c;
  c.cell = cell;
  c.ignition_error = grid.ignition_error(cell);
  c.thrust_scale = grid.thrust_scale(cell);
  c.stop_reason = static_cast<StopReason>(r.i64());
  c.stop_time = r.f64();
  for (int i = 0; i < c.final_state.size(); ++i) c.final_state[i] = r.f64();
  c.position_error = r.f64();
  c.speed = r.f64();
  c.tilt = r.f64();
  c.landed = r.boolean();
  return c;
}

/// The cells of `laws` laws in turn as items (item = law * cells + cell), each record
/// `cell_record(law, cell)`; `law_names` (comma-separated) joins the identity when not empty.
parallel::ItemJob window_item_job(int laws, int cells, const std::string& law_names,
                                  std::function<std::string(int law, int cell)> cell_record);

/// The records of window_item_job into each law's cells and area.
template <class LawWindow>
void collect_window_laws(const parallel::Records& records, const WindowGrid& grid, std::vector<LawWindow>* laws) {
  using Cell = typename decltype(LawWindow::cells)::value_type;
  using StateVector = decltype(Cell::final_state);
  const int cells = grid.cells();
  for (LawWindow& l : *laws) {
    l.cells.clear();
    l.cells.reserve(cells);
  }
  records.for_each([&](std::int64_t item, std::string_view record) {
    const int law = static_cast<int>(item / cells), cell = static_cast<int>(item % cells);
    (*laws)[law].cells.push_back(read_window_cell<StateVector>(record, grid, cell));
  });
  for (LawWindow& l : *laws) l.area = window_area(grid, l.cells);
}

/// window.csv: a row per law and cell, `law,ignition_error_s,thrust_scale,landed,stop,
/// t_stop,` then `state_header` (the final-state columns `state_columns(x)` gives), then
/// `position_error,speed,tilt`.
template <class LawWindow, class StateColumns>
std::string window_csv_rows(const std::vector<LawWindow>& laws, const char* state_header,
                            StateColumns state_columns) {
  std::string out = std::string("law,ignition_error_s,thrust_scale,landed,stop,t_stop,") + state_header +
                    ",position_error,speed,tilt\n";
  for (const LawWindow& l : laws)
    for (const auto& c : l.cells) {
      out += std::string(l.name) + ',' + number_text(c.ignition_error) + ',' + number_text(c.thrust_scale) + ',' +
             (c.landed ? "1" : "0") + ',' + to_string(c.stop_reason) + ',' + number_text(c.stop_time);
      for (double v : state_columns(c.final_state)) out += ',' + number_text(v);
      out += ',' + number_text(c.position_error) + ',' + number_text(c.speed) + ',' + number_text(c.tilt) + '\n';
    }
  return out;
}

/// What window.json shows of one law.
struct WindowLawFigures {
  const char* name = "";
  RunLaw guidance = RunLaw::kOpenLoop;
  double plan_ignition_time = 0.0, plan_touchdown_time = 0.0, plan_objective = 0.0;  ///< s, s, -
  WindowArea area;
};

template <class LawWindow>
std::vector<WindowLawFigures> window_law_figures(const std::vector<LawWindow>& laws) {
  std::vector<WindowLawFigures> out;
  for (const LawWindow& l : laws)
    out.push_back({l.name, l.guidance, l.plan.result.trajectory.ignition_time, l.plan.result.trajectory.t.back(),
                   l.plan.result.objective, l.area});
  return out;
}

/// window.json: scenario (and `model` when given: "spatial"), motor, grid, criteria, per law
/// its plan's ignition and touchdown, landed cells and area; the area ratio oscillatory /
/// plain (null when the plain law lands nowhere); with a guided law its landed cells over
/// the oscillatory law's and over each oracle's.
nlohmann::ordered_json window_json(const Scenario& s, const WindowSettings& settings,
                                   const std::vector<WindowLawFigures>& laws, const char* model = nullptr);

}  // namespace unthrottled
