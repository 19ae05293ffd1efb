// Equations of motion of the spatial lander: the full model, driven by the instantaneous
// gimbal angles, and the averaged model, driven by the mean gimbal angles and the mean
// thrust increment (docs/model.md, "The spatial lander"). Written once, templated on the
// scalar so automatic differentiation can use them. With the body in the x-z plane and the
// outer gimbal angle at zero they are the planar models (sim/dynamics.h) with
// theta = -(rotation about y) and q = -w_y (test SpatialModel.PlanarEmbedding*).
#pragma once

#include <cmath>
#include <type_traits>

#include <Eigen/Geometry>

#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {

/// Thrust, mass and inertia at one instant (a solid motor makes them vary; `Param` is
/// double or a differentiable scalar).
template <typename Param>
struct Propulsion {
  Param thrust;
  Param mass;
  Eigen::Matrix<Param, 3, 1> inertia;  ///< diag(Jx, Jy, Jz), kg m^2
};

inline Propulsion<double> constant_propulsion(const Vehicle& v) {
  return {v.thrust, v.mass, v.inertia};
}

/// The nozzle's thrust direction in body axes for gimbal angles (delta_1 about x, then
/// delta_2 about the once-rotated y): n = R_x(delta_1) R_y(delta_2) e_z.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> nozzle_direction(const GimbalT<Scalar>& delta) {
  using std::cos;
  using std::sin;
  const Scalar c2 = cos(delta[1]);
  return {sin(delta[1]), -sin(delta[0]) * c2, cos(delta[0]) * c2};
}

/// Whether Scalar can be made from a number (double, AutoDiffScalar nested at most twice):
/// those take Eigen's own rotation matrix and products; a thrice-nested AutoDiffScalar
/// (analysis/spatial_controllability.cc) cannot, and takes them written out.
template <typename Scalar>
inline constexpr bool kFromNumber = std::is_constructible_v<Scalar, int>;

/// The rotation body -> inertial of the attitude components of x (normalized: RK4 moves
/// |q| off 1 by rounding only, test SpatialModel.TorqueFreeBody*).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> body_to_inertial(const StateT<Scalar>& x) {
  using std::sqrt;
  const Scalar norm = sqrt(x[state::kQw] * x[state::kQw] + x[state::kQx] * x[state::kQx] +
                           x[state::kQy] * x[state::kQy] + x[state::kQz] * x[state::kQz]);
  const Scalar w = x[state::kQw] / norm, qx = x[state::kQx] / norm;
  const Scalar qy = x[state::kQy] / norm, qz = x[state::kQz] / norm;
  if constexpr (kFromNumber<Scalar>) {
    return Eigen::Quaternion<Scalar>(w, qx, qy, qz).toRotationMatrix();
  } else {  // Eigen's toRotationMatrix without its Scalar(2), Scalar(1)
    const Scalar tx = 2.0 * qx, ty = 2.0 * qy, tz = 2.0 * qz;
    const Scalar twx = tx * w, twy = ty * w, twz = tz * w;
    const Scalar txx = tx * qx, txy = ty * qx, txz = tz * qx;
    const Scalar tyy = ty * qy, tyz = tz * qy, tzz = tz * qz;
    Eigen::Matrix<Scalar, 3, 3> r;
    r(0, 0) = 1.0 - (tyy + tzz);
    r(0, 1) = txy - twz;
    r(0, 2) = txz + twy;
    r(1, 0) = txy + twz;
    r(1, 1) = 1.0 - (txx + tzz);
    r(1, 2) = tyz - twx;
    r(2, 0) = txz - twy;
    r(2, 1) = tyz + twx;
    r(2, 2) = 1.0 - (txx + tyy);
    return r;
  }
}

/// x' of the rigid body under thrust `thrust` along the nozzle direction n (body axes) at
/// the gimbal point -l z_b, plus the roll torque `roll_torque` about z_b: p' = v,
/// v' = (T R n + F) / m - g e_z, q' = q (x) (0, w) / 2, J w' = l T (n_y, -n_x, 0) + tau e_z - w x J w.
template <typename Scalar, typename Param>
StateT<Scalar> rigid_body_dynamics(const StateT<Scalar>& x, const Scalar& thrust,
                                   const Eigen::Matrix<Scalar, 3, 1>& n, const Scalar& roll_torque,
                                   const Vehicle& v, const Propulsion<Param>& p) {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  StateT<Scalar> dx;
  dx.template segment<3>(state::kPx) = x.template segment<3>(state::kVx);
  Vec3 force;
  if constexpr (kFromNumber<Scalar>) {
    force = body_to_inertial(x) * (thrust * n) + v.force.template cast<Scalar>();
  } else {  // Eigen's sums start from a Scalar(0)
    const Eigen::Matrix<Scalar, 3, 3> r = body_to_inertial(x);
    const Vec3 tn = thrust * n;
    for (int i = 0; i < 3; ++i) force[i] = r(i, 0) * tn[0] + r(i, 1) * tn[1] + r(i, 2) * tn[2] + v.force[i];
  }
  dx.template segment<3>(state::kVx) = force / Scalar(p.mass);
  dx[state::kVz] = dx[state::kVz] - v.gravity;
  const Scalar qw = x[state::kQw], qx = x[state::kQx], qy = x[state::kQy], qz = x[state::kQz];
  const Scalar wx = x[state::kWx], wy = x[state::kWy], wz = x[state::kWz];
  dx[state::kQw] = 0.5 * (-qx * wx - qy * wy - qz * wz);
  dx[state::kQx] = 0.5 * (qw * wx + qy * wz - qz * wy);
  dx[state::kQy] = 0.5 * (qw * wy + qz * wx - qx * wz);
  dx[state::kQz] = 0.5 * (qw * wz + qx * wy - qy * wx);
  const Vec3 w = x.template segment<3>(state::kWx);
  const Vec3 jw(Scalar(p.inertia[0]) * wx, Scalar(p.inertia[1]) * wy, Scalar(p.inertia[2]) * wz);
  const Scalar arm_thrust = v.lever_arm * thrust;
  const Vec3 torque(arm_thrust * n[1], -arm_thrust * n[0], roll_torque + v.roll_torque);
  const Vec3 gyroscopic = w.cross(jw);
  for (int i = 0; i < 3; ++i)
    dx[state::kWx + i] = (torque[i] - gyroscopic[i]) / Scalar(p.inertia[i]);
  return dx;
}

/// Full dynamics x' = f(x, delta, tau_roll) at thrust p.thrust, gimbal angles `delta` (rad,
/// the vehicle's misalignment added) and roll actuator torque `roll_torque` (N m).
template <typename Scalar, typename Param>
StateT<Scalar> full_dynamics(const StateT<Scalar>& x, const GimbalT<Scalar>& delta,
                             const Scalar& roll_torque, const Vehicle& v,
                             const Propulsion<Param>& p) {
  GimbalT<Scalar> aimed;
  if constexpr (kFromNumber<Scalar>) aimed = delta + v.misalignment.template cast<Scalar>();
  else aimed = GimbalT<Scalar>(delta[0] + v.misalignment[0], delta[1] + v.misalignment[1]);
  return rigid_body_dynamics<Scalar, Param>(x, Scalar(p.thrust), nozzle_direction(aimed),
                                            roll_torque, v, p);
}

template <typename Scalar>
StateT<Scalar> full_dynamics(const StateT<Scalar>& x, const GimbalT<Scalar>& delta,
                             const Scalar& roll_torque, const Vehicle& v) {
  return full_dynamics<Scalar, double>(x, delta, roll_torque, v, constant_propulsion(v));
}

/// Averaged dynamics x' = f_bar(x, u), u = [delta_bar_1, delta_bar_2, dT, tau_roll]: the
/// full dynamics with delta -> delta_bar and T -> T + dT. Exact for the period mean of the
/// full model at a frozen state under the inner-axis and the conical oscillation
/// (test SpatialAveraging.*).
template <typename Scalar, typename Param>
StateT<Scalar> averaged_dynamics(const StateT<Scalar>& x, const InputT<Scalar>& u,
                                 const Vehicle& v, const Propulsion<Param>& p) {
  const GimbalT<Scalar> aimed(u[input::kDeltaBar1] + v.misalignment[0],
                              u[input::kDeltaBar2] + v.misalignment[1]);
  const Scalar mean_thrust = Scalar(p.thrust) + u[input::kThrustIncrement];
  return rigid_body_dynamics<Scalar, Param>(x, mean_thrust, nozzle_direction(aimed),
                                            u[input::kRollTorque], v, p);
}

template <typename Scalar>
StateT<Scalar> averaged_dynamics(const StateT<Scalar>& x, const InputT<Scalar>& u,
                                 const Vehicle& v) {
  return averaged_dynamics<Scalar, double>(x, u, v, constant_propulsion(v));
}

/// Jacobians of full_dynamics: a = df/dx (13x13), b = df/d(delta) (13x2), by automatic
/// differentiation.
void full_dynamics_jacobian(const State& x, const Gimbal& delta, double roll_torque,
                            const Vehicle& v, StateMatrix* a,
                            Eigen::Matrix<double, kStateDim, kGimbalDim>* b);

/// Jacobians of averaged_dynamics: a = df/dx (13x13), b = df/du (13x4).
void averaged_dynamics_jacobian(const State& x, const Input& u, const Vehicle& v, StateMatrix* a,
                                InputMatrix* b);

/// The hover equilibrium input [0, 0, m g - T, 0] (no misalignment, no wind).
inline Input hover_input(const Vehicle& v) { return Input(0.0, 0.0, v.weight() - v.thrust, 0.0); }

/// The state at rest at position `p` with the body upright (q = 1, w = 0).
State upright_at_rest(const Eigen::Vector3d& p);

}  // namespace unthrottled::spatial
