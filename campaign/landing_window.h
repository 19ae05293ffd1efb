// The landing window of a solid-motor landing: the planned reference flown with
// the full model over a grid of ignition-time errors and thrust-scale errors, judged by the
// touchdown criteria, for the oscillatory law and for a plain TVC law that cannot modulate
// thrust. The law follows the plan in time and assumes the nominal motor lit on schedule;
// only the truth motor is shifted and scaled.
#pragma once

#include <memory>
#include <vector>

#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled {

/// The grid: ignition errors (s, truth ignition minus planned) by thrust scales (truth /
/// nominal), both evenly spaced with their end points included.
struct WindowGrid {
  double ignition_error_min = -0.2, ignition_error_max = 0.2;  ///< s
  int ignition_points = 21;
  double thrust_scale_min = 0.95, thrust_scale_max = 1.05;
  int thrust_points = 21;

  int cells() const { return ignition_points * thrust_points; }
  /// Cell index = ignition index * thrust_points + thrust index.
  double ignition_error(int cell) const;
  double thrust_scale(int cell) const;
  /// Area of one cell, s (the thrust scale is dimensionless); 0 for a 1-point axis.
  double cell_area() const;
};

/// One law flying its own plan: its settings and tracking reference (with gains).
struct WindowLaw {
  OscillatoryLaw law;  ///< law.motor: the nominal motor lit at the planned ignition time
  std::shared_ptr<const Tracking> tracking;
};

/// What is common to every cell.
struct WindowSetup {
  Vehicle vehicle;      ///< loaded vehicle (motor included, at ignition)
  State initial_state = State::Zero();
  SimulationOptions options;  ///< step, t_max; touchdown stops the flight
  TouchdownCriteria criteria;
  double target_px = 0.0;  ///< m
};

/// One cell's outcome for a lander whose state is `StateVector` (the planar State here,
/// spatial::State in campaign/spatial_landing_window.h); the judged figures are the
/// lander's own (planar |px - target|, |(vx, vz)|, |theta|; spatial their 3-D forms).
template <class StateVector>
struct WindowCellOf {
  int cell = 0;
  double ignition_error = 0.0;  ///< s
  double thrust_scale = 1.0;
  StopReason stop_reason = StopReason::kTMax;
  double stop_time = 0.0;       ///< s
  StateVector final_state = StateVector::Zero();
  double position_error = 0.0;  ///< m, horizontal distance to the target
  double speed = 0.0;           ///< m/s, |v|
  double tilt = 0.0;            ///< rad, of the body axis from vertical
  bool landed = false;          ///< touched down within every criterion
};
using WindowCell = WindowCellOf<State>;

/// The truth motor of cell `cell`: `nominal` with its thrust scaled and its ignition shifted
/// by the cell's errors (both landers' cells fly it).
Motor window_truth_motor(const Motor& nominal, const WindowGrid& grid, int cell);

/// Cell `cell` of `grid` flown: `loop` from `initial_state` with `options` until touchdown
/// (or t_max, no trajectory kept), its end judged by `judge(final_state)` (a
/// TouchdownJudgement); it lands when it touched down within every criterion.
template <class Loop, class StateVector, class Judge>
WindowCellOf<StateVector> fly_cell_loop(const Loop& loop, const StateVector& initial_state,
                                        SimulationOptions options, const WindowGrid& grid, int cell,
                                        Judge judge) {
  WindowCellOf<StateVector> out;
  out.cell = cell;
  out.ignition_error = grid.ignition_error(cell);
  out.thrust_scale = grid.thrust_scale(cell);
  options.stop_at_touchdown = true;
  options.keep_trajectory = false;
  const auto r = simulate(loop, 0.0, initial_state, options);
  out.stop_reason = r.stop_reason;
  out.stop_time = r.stop_time;
  out.final_state = r.final_state;
  const TouchdownJudgement j = judge(out.final_state);
  out.position_error = j.position_error;
  out.speed = j.speed;
  out.tilt = j.tilt;
  out.landed = r.stop_reason == StopReason::kTouchdown && j.within;
  return out;
}

/// Flies cell `cell` of `grid` with `law` in the full model: truth motor = the law's nominal
/// motor with its thrust scaled and its ignition shifted by the cell's errors.
WindowCell fly_window_cell(const WindowSetup& setup, const WindowLaw& law, const WindowGrid& grid,
                           int cell);

/// Every cell, in cell order, on `threads` threads (<= 0: hardware concurrency); the result
/// does not depend on the thread count.
std::vector<WindowCell> landing_window(const WindowSetup& setup, const WindowLaw& law,
                                       const WindowGrid& grid, int threads);

/// Landed cells and the area they cover (landed cells times the cell area, s).
struct WindowArea {
  int landed = 0;
  double area = 0.0;
};
template <class Cell>
WindowArea window_area(const WindowGrid& grid, const std::vector<Cell>& cells) {
  WindowArea a;
  for (const Cell& c : cells) a.landed += c.landed;
  a.area = a.landed * grid.cell_area();
  return a;
}

}  // namespace unthrottled
