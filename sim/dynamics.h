// Equations of motion of the planar lander: the full model (paper eq. 12), driven by the
// instantaneous gimbal angle delta, and the averaged model (eq. 35), driven by the mean
// gimbal angle delta_bar and the mean thrust increment dT. Written once, used everywhere.
#pragma once

#include <cmath>

#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// Full dynamics x' = f(x, delta) (eq. 12) for thrust T = v.thrust and gimbal angle delta
/// (rad), plus the vehicle's constant external force over its mass. Templated on the scalar so automatic differentiation can use it.
template <typename Scalar>
StateT<Scalar> full_dynamics(const StateT<Scalar>& x, const Scalar& delta, const Vehicle& v) {
  using std::cos;
  using std::sin;
  const Scalar angle = delta - x[state::kTheta];
  const double accel = v.thrust / v.mass;
  StateT<Scalar> dx;
  dx[state::kPx] = x[state::kVx];
  dx[state::kPz] = x[state::kVz];
  dx[state::kVx] = accel * sin(angle);
  dx[state::kVz] = accel * cos(angle) - v.gravity;
  dx[state::kTheta] = x[state::kQ];
  dx[state::kQ] = (v.thrust * v.lever_arm / v.inertia) * sin(delta);
  if (v.force_x != 0.0 || v.force_z != 0.0) {
    dx[state::kVx] = dx[state::kVx] + v.force_x / v.mass;
    dx[state::kVz] = dx[state::kVz] + v.force_z / v.mass;
  }
  return dx;
}

/// The parts of the vehicle a solid motor makes time-varying, at one instant: thrust (N),
/// mass (kg) and pitch inertia (kg m^2). `Param` is double, or a differentiable scalar when
/// a planner differentiates through T(t), m(t), J(t) (sim/propulsion.h).
template <typename Param>
struct InstantPropulsion {
  Param thrust;
  Param mass;
  Param inertia;
};

/// Averaged dynamics (eq. 35) with thrust, mass and inertia given as `p` (the rest of `v`:
/// lever arm, gravity, external force). Param is double or Scalar.
template <typename Scalar, typename Param>
StateT<Scalar> averaged_dynamics(const StateT<Scalar>& x, const InputT<Scalar>& u,
                                 const Vehicle& v, const InstantPropulsion<Param>& p) {
  using std::cos;
  using std::sin;
  const Scalar& delta_bar = u[input::kDeltaBar];
  const Scalar mean_thrust = p.thrust + u[input::kThrustIncrement];
  const Scalar angle = delta_bar - x[state::kTheta];
  StateT<Scalar> dx;
  dx[state::kPx] = x[state::kVx];
  dx[state::kPz] = x[state::kVz];
  dx[state::kVx] = (mean_thrust / p.mass) * sin(angle);
  dx[state::kVz] = (mean_thrust / p.mass) * cos(angle) - v.gravity;
  dx[state::kTheta] = x[state::kQ];
  dx[state::kQ] = (mean_thrust * v.lever_arm / p.inertia) * sin(delta_bar);
  if (v.force_x != 0.0 || v.force_z != 0.0) {  // the mass may be a differentiable p.mass
    dx[state::kVx] = dx[state::kVx] + v.force_x / p.mass;
    dx[state::kVz] = dx[state::kVz] + v.force_z / p.mass;
  }
  return dx;
}

/// Averaged dynamics x' = f_bar(x, u) (eq. 35), u = [delta_bar (rad), dT (N)]: the full
/// dynamics with delta -> delta_bar and T -> T + dT.
template <typename Scalar>
StateT<Scalar> averaged_dynamics(const StateT<Scalar>& x, const InputT<Scalar>& u,
                                 const Vehicle& v) {
  return averaged_dynamics(x, u, v, InstantPropulsion<double>{v.thrust, v.mass, v.inertia});
}

/// Analytic Jacobians of full_dynamics: a = df/dx (6x6), b = df/d(delta) (6).
void full_dynamics_jacobian(const State& x, double delta, const Vehicle& v, StateMatrix* a,
                            State* b);

/// Analytic Jacobians of averaged_dynamics: a = df/dx (6x6), b = df/du (6x2).
void averaged_dynamics_jacobian(const State& x, const Input& u, const Vehicle& v,
                                StateMatrix* a, InputMatrix* b);

/// The hover equilibrium input u_eq = [0, m g - T] (eq. 49).
inline Input hover_input(const Vehicle& v) { return Input(0.0, v.weight() - v.thrust); }

}  // namespace unthrottled
