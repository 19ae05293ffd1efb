#include "unthrottled/campaign/landing_window.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/parallel/worker_pool.h"


namespace unthrottled {
namespace {

double grid_value(double lo, double hi, int points, int k) {
  return points == 1 ? lo : lo + (hi - lo) * k / (points - 1);
}

}  // namespace

double WindowGrid::ignition_error(int cell) const {
  return grid_value(ignition_error_min, ignition_error_max, ignition_points, cell / thrust_points);
}

double WindowGrid::thrust_scale(int cell) const {
  return grid_value(thrust_scale_min, thrust_scale_max, thrust_points, cell % thrust_points);
}

double WindowGrid::cell_area() const {
  if (ignition_points < 2 || thrust_points < 2) return 0.0;
  return (ignition_error_max - ignition_error_min) / (ignition_points - 1) *
         ((thrust_scale_max - thrust_scale_min) / (thrust_points - 1));
}

Motor window_truth_motor(const Motor& nominal, const WindowGrid& grid, int cell) {
  return Motor(scale_thrust(nominal.curve(), grid.thrust_scale(cell)),
               nominal.ignition_time() + grid.ignition_error(cell), nominal.scale_inertia());
}

WindowCell fly_window_cell(const WindowSetup& setup, const WindowLaw& law, const WindowGrid& grid,
                           int cell) {
  if (!law.law.motor) throw std::invalid_argument("landing window: the law has no motor");
  FullClosedLoop loop;
  loop.plant = setup.vehicle;
  loop.plant_motor = std::make_shared<const Motor>(window_truth_motor(*law.law.motor, grid, cell));
  loop.law = law.law;
  loop.tracking = law.tracking;
  return fly_cell_loop(loop, setup.initial_state, setup.options, grid, cell, [&](const State& x) {
    return judge_touchdown(x, setup.target_px, setup.criteria);
  });
}

std::vector<WindowCell> landing_window(const WindowSetup& setup, const WindowLaw& law,
                                       const WindowGrid& grid, int threads) {
  const int n = grid.cells();
  std::vector<WindowCell> cells(n);
  parallel::for_each_item(n, threads, [&](std::int64_t i) {
    cells[i] = fly_window_cell(setup, law, grid, static_cast<int>(i));
  });
  return cells;
}

}  // namespace unthrottled
