// The vehicle: rigid-body and thrust parameters of the planar lander (paper Table 1).
// All SI; angles in radians.
#pragma once

namespace unthrottled {

struct Vehicle {
  double mass = 3.0;         ///< m, kg
  double inertia = 0.12;     ///< J, pitch inertia about the CG, kg m^2
  double lever_arm = 0.52;   ///< l, gimbal to CG, m
  double thrust = 30.3129;   ///< T, constant thrust, N
  double gravity = 9.81;     ///< g, m/s^2
  double delta_max = 0.5235987755982988;  ///< gimbal limit, rad (30 deg)
  /// A constant external force (wind) on the body, N, along x and z: the models add F / m
  /// to the accelerations. Zero for the nominal vehicle; set by models that estimate it.
  double force_x = 0.0;
  double force_z = 0.0;

  double weight() const { return mass * gravity; }
  double thrust_to_weight() const { return thrust / weight(); }
};

/// The case-study vehicle of the paper (Table 1): T/W = 1.03, m = 3 kg, delta_max = 30 deg.
Vehicle paper_vehicle();

}  // namespace unthrottled
