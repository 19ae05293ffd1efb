// The `spatial:` section of a scenario: a spatial (6-DoF) lander built from the scenario's
// vehicle (mass, lever arm, thrust, gravity, gimbal limit; its pitch inertia is Jx = Jy
// unless given) with a roll inertia, the gimbal's limit shape, the oscillation, an optional
// roll actuator, disturbances, the LQR weights in the law's error coordinates, and the
// initial state and setpoint in 3-D. A scenario with it is flown by the spatial model.
#pragma once

#include <Eigen/Core>

#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

class YamlReader;

/// What a spatial campaign draws besides the `dispersions:` section's spreads (which it
/// applies to every axis alike, campaign/spatial_monte_carlo.h `matched`): 1-sigma, SI.
struct SpatialSpreads {
  double roll = 0.0;         ///< rad, of the initial roll
  double roll_rate = 0.0;    ///< rad/s, of the initial roll rate
  double roll_torque = 0.0;  ///< N m, of a constant roll-torque disturbance
};

struct SpatialSettings {
  spatial::Vehicle vehicle;
  spatial::Oscillation oscillation = spatial::Oscillation::kInnerAxis;
  /// LQR weights on p (3), v (3), tilt (2), roll, tilt rates (2), roll rate (SI, rad).
  spatial::Error q_diag = (spatial::Error() << 1, 1, 1, 1, 1, 100, 1, 1, 1, 0.1, 0.1, 0.1).finished();
  /// LQR weights on delta_bar_1, delta_bar_2 (rad), dT (N), roll torque (N m).
  spatial::Input r_diag = spatial::Input(10, 10, 1, 1);
  spatial::State initial_state;
  Eigen::Vector3d setpoint_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d setpoint_velocity = Eigen::Vector3d::Zero();  ///< feeds the law's error
  double setpoint_roll = 0.0;  ///< rad (used with a roll actuator)
  SpatialSpreads spreads;      ///< `spatial.dispersions`
};

/// Reads the `spatial:` section for a scenario whose planar vehicle is `planar`: the section's
/// key rows, and the attitude from the initial state's tilt and roll.
SpatialSettings read_spatial_settings(YamlReader& reader, const Vehicle& planar);

}  // namespace unthrottled
