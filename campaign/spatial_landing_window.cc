#include "unthrottled/campaign/spatial_landing_window.h"

#include <stdexcept>

#include "unthrottled/campaign/spatial_monte_carlo.h"

namespace unthrottled::spatial {

WindowCell fly_window_cell(const WindowSetup& setup, const WindowLaw& law, const WindowGrid& grid, int cell) {
  if (!law.law.motor) throw std::invalid_argument("spatial landing window: the law has no motor");
  WindowCell out;
  out.cell = cell;
  out.ignition_error = grid.ignition_error(cell);
  out.thrust_scale = grid.thrust_scale(cell);
  const LoopParts parts{setup.vehicle, law.law, Reference{}, law.tracking,
                        std::make_shared<const Motor>(window_truth_motor(*law.law.motor, grid, cell))};
  const FullClosedLoop loop{parts, {}};
  SimulationOptions options = setup.options;
  options.stop_at_touchdown = true;
  options.keep_trajectory = false;
  const auto r = simulate(loop, 0.0, setup.initial_state, options);
  out.stop_reason = r.stop_reason;
  out.stop_time = r.stop_time;
  out.final_state = r.final_state;
  const TouchdownJudgement j = judge_touchdown(out.final_state, setup.target, setup.criteria);
  out.position_error = j.position_error;
  out.speed = j.speed;
  out.tilt = j.tilt;
  out.landed = r.stop_reason == StopReason::kTouchdown && j.within;
  return out;
}

}  // namespace unthrottled::spatial
