// A planned reference of the spatial lander (x_ref(t), u_ref(t)) for the tracking law,
// interpolated as the planar one (controller/reference_trajectory.h): cubic Hermite in the
// state with end derivatives from the averaged dynamics, linear in the input; the
// interpolated quaternion renormalized. The law sees it in its reduced coordinates.
#pragma once

#include <memory>
#include <vector>

#include "unthrottled/controller/interpolation.h"
#include "unthrottled/controller/spatial_law.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {

struct ReferenceTrajectory {
  std::vector<double> t;     ///< strictly increasing sample times, s
  std::vector<State> x;      ///< reference states (unit quaternions)
  /// Reference averaged inputs [delta_bar_1, delta_bar_2, dT, tau_roll], the mean gimbal
  /// angles in the body's gimbal axes (as averaged_dynamics takes them).
  std::vector<Input> u;
  std::vector<State> xdot;   ///< averaged dynamics at (x, u), filled by make_reference_trajectory
  Vehicle vehicle;           ///< the vehicle the derivatives were taken for (loaded, with a motor)
  std::shared_ptr<const Motor> motor;  ///< set: the plan's motor, T(t), m(t), J(t)

  /// The vehicle the reference assumes at time t.
  Vehicle vehicle_at(double time) const { return motor ? spatial::vehicle_at(*motor, vehicle, time) : vehicle; }
  double start_time() const { return t.front(); }
  double final_time() const { return t.back(); }
};

/// Builds the trajectory and its interpolation data (derivatives with `motor`'s T(t), m(t),
/// J(t) when set). Throws std::invalid_argument when
/// sizes differ, there are fewer than 2 samples, time is not strictly increasing, or a
/// sample's quaternion is not of unit norm (within 1e-6).
ReferenceTrajectory make_reference_trajectory(std::vector<double> t, std::vector<State> x,
                                              std::vector<Input> u, const Vehicle& vehicle,
                                              std::shared_ptr<const Motor> motor = nullptr);

/// The interpolated state (quaternion renormalized) and input, both in the sample's layout,
/// held at the first sample before the start and at the last after the final time.
struct ReferencePoint {
  State x;
  Input u;
};
ReferencePoint reference_point_at(const ReferenceTrajectory& ref, double time);

/// What the law tracks of a state and input in body gimbal axes: the state's reduced
/// coordinates and the input with its mean deflection turned into the swing frame (the
/// law turns it back by the body's roll, so a body on the reference gets u exactly).
Reference law_reference(const State& x, const Input& u);

/// The reference at `time`: law_reference of reference_point_at. After the final time it
/// holds the final state (its reduced coordinates) as a setpoint with the hover
/// feed-forward hover_input (of the vehicle at that time), as the planar reference does.
Reference reference_at(const ReferenceTrajectory& ref, double time);

/// law_reference of sample k.
Reference sample_reference(const ReferenceTrajectory& ref, std::size_t k);

}  // namespace unthrottled::spatial
