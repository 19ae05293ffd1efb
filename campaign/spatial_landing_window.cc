#include "unthrottled/campaign/spatial_landing_window.h"

#include <stdexcept>

#include "unthrottled/campaign/spatial_monte_carlo.h"

namespace unthrottled::spatial {

WindowCell fly_window_cell(const WindowSetup& setup, const WindowLaw& law, const WindowGrid& grid, int cell) {
  if (!law.law.motor) throw std::invalid_argument("spatial landing window: the law has no motor");
  const LoopParts parts{setup.vehicle, law.law, Reference{}, law.tracking,
                        std::make_shared<const Motor>(window_truth_motor(*law.law.motor, grid, cell))};
  return fly_cell_loop(FullClosedLoop{parts, {}}, setup.initial_state, setup.options, grid, cell,
                       [&](const State& x) { return judge_touchdown(x, setup.target, setup.criteria); });
}

}  // namespace unthrottled::spatial
