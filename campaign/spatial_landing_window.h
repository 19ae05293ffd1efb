// The landing window (campaign/landing_window.h) of the spatial lander: its planned reference
// flown with the full spatial model over the same grid of ignition-time and thrust-scale
// errors, judged in 3-D: the horizontal distance to the target, |v| and the tilt of z_b from
// vertical. The law follows the plan in time with the nominal motor lit on schedule; only
// the truth motor is shifted and scaled (window_truth_motor).
#pragma once

#include <Eigen/Core>

#include <memory>

#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/controller/spatial_closed_loop.h"
#include "unthrottled/controller/spatial_law.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled::spatial {

/// One law flying its own plan: its settings and tracking reference (with gains).
struct WindowLaw {
  Law law;  ///< law.motor: the nominal motor lit at the planned ignition time
  std::shared_ptr<const Tracking> tracking;
};

/// What is common to every cell.
struct WindowSetup {
  Vehicle vehicle;  ///< loaded vehicle (motor included, at ignition)
  State initial_state = State::Zero();
  SimulationOptions options;  ///< step, t_max; touchdown stops the flight
  TouchdownCriteria criteria;  ///< position: the horizontal distance to `target`
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  ///< m, touchdown point (px, py)
};

using WindowCell = WindowCellOf<State>;

/// Flies cell `cell` of `grid` with `law` in the full spatial model: truth motor =
/// window_truth_motor of the law's nominal motor.
WindowCell fly_window_cell(const WindowSetup& setup, const WindowLaw& law, const WindowGrid& grid, int cell);

}  // namespace unthrottled::spatial
