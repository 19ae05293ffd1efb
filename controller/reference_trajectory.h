// A planned landing reference (x_ref(t), u_ref(t)) for the tracking law, interpolated the
// way the planner's Hermite-Simpson transcription represents it between samples: cubic
// Hermite in the state (end derivatives from the averaged dynamics), linear in the input.
#pragma once

#include <memory>
#include <vector>

#include "unthrottled/controller/interpolation.h"
#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

struct ReferenceTrajectory {
  std::vector<double> t;   ///< strictly increasing sample times, s
  std::vector<State> x;    ///< reference states
  std::vector<Input> u;    ///< reference averaged inputs [delta_bar, dT]
  std::vector<State> xdot;  ///< averaged dynamics at (x, u), filled by make_reference_trajectory
  Vehicle vehicle;          ///< the vehicle the derivatives were taken for (loaded, with a motor)
  std::shared_ptr<const Motor> motor;  ///< set: the plan's motor, T(t), m(t), J(t)

  /// The vehicle the reference assumes at time t.
  Vehicle vehicle_at(double time) const { return motor ? motor->vehicle_at(vehicle, time) : vehicle; }
  double start_time() const { return t.front(); }
  double final_time() const { return t.back(); }
};

/// Builds the trajectory and its interpolation data (derivatives with `motor`'s T(t), m(t),
/// J(t) when set). Throws std::invalid_argument when sizes differ, there are fewer than 2
/// samples, or time is not strictly increasing.
ReferenceTrajectory make_reference_trajectory(std::vector<double> t, std::vector<State> x,
                                              std::vector<Input> u, const Vehicle& vehicle,
                                              std::shared_ptr<const Motor> motor = nullptr);

/// The reference at `time`. Before the start it holds the first sample; after the final
/// time it holds the final state as a setpoint with the hover feed-forward u = [0, m g - T]
/// (of the vehicle at that time).
Reference reference_at(const ReferenceTrajectory& ref, double time);

}  // namespace unthrottled
