// Reduced coordinates of the spatial lander's attitude, in which the law and the hover LQR
// work: the attitude split as q = q_swing (x) q_twist, the swing a rotation about a
// horizontal inertial axis that tilts z_b away from vertical, the twist a rotation about
// z_b (roll). The tilt vector s is the swing's axis times its angle (|s| = tilt angle
// exactly), so a body pitched by theta in the x-z plane has s = (0, -theta) and no roll.
#pragma once

#include <Eigen/Core>

#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/state.h"

namespace unthrottled::spatial {

/// [p, v, s_x, s_y, roll, Omega_x, Omega_y, w_z]: position, velocity, tilt vector, roll
/// angle in (-pi, pi], the inertial angular rate's horizontal components and the roll rate;
/// with `roll_cos_sin`, also cos and sin of the roll (from the twist quaternion).
Error reduced_coordinates(const State& x, Eigen::Vector2d* roll_cos_sin = nullptr);

/// The tilt angle of z_b from vertical, rad.
double tilt_angle(const State& x);

/// The law's error r_ref - r(x), the roll difference wrapped into (-pi, pi].
Error tracking_error(const Error& reference, const State& x);

/// The unit quaternion of tilt vector s and roll angle psi: q_swing(s) (x) q_twist(psi), as
/// [qw, qx, qy, qz].
Eigen::Vector4d attitude_quaternion(const Eigen::Vector2d& tilt, double roll);

/// x with its attitude turned by the rotation vector `turn` (rad) about its own body axes:
/// q (x) exp(turn / 2), normalized; x itself when turn is zero.
State turned_in_body(const State& x, const Eigen::Vector3d& turn);

/// The spatial state of a planar state (the x-z plane): p = (px, 0, pz), v = (vx, 0, vz),
/// q the rotation by -theta about y, w = (0, -q, 0).
State from_planar(const unthrottled::State& planar);

/// The planar components of a spatial state (its out-of-plane part dropped).
unthrottled::State to_planar(const State& x);

/// The reduced coordinates of a planar state (from_planar, then reduced_coordinates,
/// written directly: tilt (0, -theta), tilt rate (0, -q)).
Error reduced_from_planar(const unthrottled::State& planar);

}  // namespace unthrottled::spatial
