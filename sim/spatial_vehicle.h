// The spatial vehicle: rigid body with a diagonal inertia tensor, a two-axis gimbal (outer
// about body x, inner about body y) at lever arm l below the CG, constant thrust, and the
// disturbances a real vehicle flies with. SI units; angles in radians.
#pragma once

#include <Eigen/Core>

#include "unthrottled/sim/vehicle.h"

namespace unthrottled::spatial {

/// How the two gimbal angles are limited.
enum class GimbalLimit {
  kCone,     ///< |delta|_2 <= delta_max (a round nozzle boot)
  kPerAxis,  ///< |delta_1|, |delta_2| <= delta_max each (two independent servos)
};

struct Vehicle {
  double mass = 3.0;  ///< m, kg
  /// diag(Jx, Jy, Jz) about the CG in body axes, kg m^2; z_b is the roll axis.
  Eigen::Vector3d inertia{0.12, 0.12, 0.00375};
  double lever_arm = 0.52;  ///< l, gimbal to CG along -z_b, m
  double thrust = 30.3129;  ///< T, N
  double gravity = 9.81;    ///< g, m/s^2
  double delta_max = 0.5235987755982988;  ///< gimbal limit, rad
  GimbalLimit gimbal_limit = GimbalLimit::kCone;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< external force (wind), inertial, N
  /// Thrust misalignment: angles added to both gimbal angles, rad.
  Eigen::Vector2d misalignment = Eigen::Vector2d::Zero();
  double roll_torque = 0.0;  ///< roll-torque disturbance about z_b, N m
  bool roll_actuator = false;     ///< a roll torque input (reaction wheel, vanes)
  double roll_torque_max = 0.0;   ///< its limit, N m

  double weight() const { return mass * gravity; }
};

/// The planar vehicle made axisymmetric: Jx = Jy = the planar pitch inertia, Jz = `roll_inertia`.
Vehicle axisymmetric(const unthrottled::Vehicle& planar, double roll_inertia);

/// The paper's vehicle (Table 1) made axisymmetric; Jz of a uniform cylinder of 0.1 m
/// diameter, m r^2 / 2 = 3.75e-3 kg m^2.
Vehicle paper_vehicle();

}  // namespace unthrottled::spatial
