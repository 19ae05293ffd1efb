// Internal to the planner: the collocation layout helpers and the jets of the averaged
// dynamics that transcription*.cc share (not part of the planner's interface).
#pragma once

#include <cstdio>
#include <string>
#include <type_traits>

#include "unthrottled/planner/second_order.h"
#include "unthrottled/planner/transcription.h"
#include "unthrottled/sim/dynamics.h"

namespace unthrottled::planner_detail {


using JacobianBlock = Eigen::Matrix<double, kStateDim, Transcription::kStride>;

constexpr int kDb = kStateDim + input::kDeltaBar;        // local index of delta_bar
constexpr int kDt = kStateDim + input::kThrustIncrement;  // local index of dT

inline State state_of(const double* z, int point) {
  return Eigen::Map<const State>(z + Transcription::kStride * point);
}
inline Input input_of(const double* z, int point) {
  return Eigen::Map<const Input>(z + Transcription::kStride * point + kStateDim);
}

inline std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

// A generic point (no special values) at which the sparsity patterns are read off.
inline State generic_state() { return (State() << 0.31, 0.72, 0.23, -0.41, 0.13, 0.27).finished(); }
inline Input generic_input() { return Input(0.07, -0.53); }

constexpr int kTau = planner_detail::kJetDim;  // full-jet seed of the time since ignition

// f(x, u, P(tau)) as full jets over [x, u, tau]: each component's value, gradient and
// Hessian. Only for reading off the sparsity patterns, once per transcription.
inline StateT<MotorJet> full_jet_dynamics(const State& x, const Input& u, const Vehicle& v,
                                          const PropulsionDerivatives& p) {
  StateT<MotorJet> xj;
  InputT<MotorJet> uj;
  for (int i = 0; i < kStateDim; ++i) xj[i] = MotorJet::variable(x[i], i);
  for (int i = 0; i < kInputDim; ++i) uj[i] = MotorJet::variable(u[i], kStateDim + i);
  const InstantPropulsion<MotorJet> pj{
      MotorJet::of_seed(kTau, p.thrust, p.thrust_rate, p.thrust_curvature),
      MotorJet::of_seed(kTau, p.mass, p.mass_rate, p.mass_curvature),
      MotorJet::of_seed(kTau, p.inertia, p.inertia_rate, p.inertia_curvature)};
  return averaged_dynamics<MotorJet, MotorJet>(xj, uj, v, pj);
}

// The variables the averaged dynamics are curved in (nonzero second derivatives): the pitch
// (through sin, cos of delta_bar - theta), both inputs and, with a motor, the time since
// ignition (through T, m, J). The rest of x enters linearly, so the Hessian of the
// Lagrangian has its dynamics part on these alone, and the jets that compute it seed only
// them (Transcription's constructor checks this against the full jet at a generic point).
constexpr int kCurved[] = {state::kTheta, kDb, kDt};  // local indices of jet slots 0, 1, 2
constexpr int kCurvedCount = 3;
constexpr int kTauSlot = 3;                           // jet slot of tau
using CurvedJet = Jet<kCurvedCount>;                  // no motor: T, m, J are constants
using MotorCurvedJet = Jet<kCurvedCount + 1>;         // with a motor: and tau

// f(x, u, P(tau)) as jets: values, gradients and Hessians over (theta, delta_bar, dT), and
// tau for a MotorCurvedJet (else T, m, J are constants).
template <class J>
inline StateT<J> curved_dynamics(const State& x, const Input& u, const Vehicle& v,
                                 const PropulsionDerivatives& p) {
  StateT<J> xj;
  InputT<J> uj;
  for (int i = 0; i < kStateDim; ++i) xj[i] = J(x[i]);
  for (int i = 0; i < kInputDim; ++i) uj[i] = J(u[i]);
  xj[state::kTheta] = J::variable(x[state::kTheta], 0);
  uj[input::kDeltaBar] = J::variable(u[input::kDeltaBar], 1);
  uj[input::kThrustIncrement] = J::variable(u[input::kThrustIncrement], 2);
  if constexpr (std::is_same_v<J, MotorCurvedJet>) {
    const InstantPropulsion<J> pj{J::of_seed(kTauSlot, p.thrust, p.thrust_rate, p.thrust_curvature),
                                  J::of_seed(kTauSlot, p.mass, p.mass_rate, p.mass_curvature),
                                  J::of_seed(kTauSlot, p.inertia, p.inertia_rate, p.inertia_curvature)};
    return averaged_dynamics<J, J>(xj, uj, v, pj);
  } else {
    const InstantPropulsion<J> pj{J(p.thrust), J(p.mass), J(p.inertia)};
    return averaged_dynamics<J, J>(xj, uj, v, pj);
  }
}

// w . f(x, u, P(tau)) as one jet.
template <class J>
inline J weighted_curved_dynamics(const State& x, const Input& u, const State& w, const Vehicle& v,
                                  const PropulsionDerivatives& p) {
  const StateT<J> f = curved_dynamics<J>(x, u, v, p);
  J sum;
  for (int i = 0; i < kStateDim; ++i)
    if (w[i] != 0.0) sum = sum + f[i] * w[i];
  return sum;
}

// df/d[x, u] at a point with the thrust, mass and inertia of that instant (sim's analytic
// Jacobian of the averaged dynamics).
inline JacobianBlock point_jacobian(const State& x, const Input& u, Vehicle v,
                                    const PropulsionDerivatives& p) {
  v.thrust = p.thrust;
  v.mass = p.mass;
  v.inertia = p.inertia;
  StateMatrix a;
  InputMatrix b;
  averaged_dynamics_jacobian(x, u, v, &a, &b);
  JacobianBlock j;
  j << a, b;
  return j;
}

// Generic propulsion values (no special zeros) for the sparsity patterns.
inline PropulsionDerivatives generic_propulsion() {
  PropulsionDerivatives p;
  p.thrust = 30.7, p.thrust_rate = -1.3, p.thrust_curvature = 0.7;
  p.mass = 2.9, p.mass_rate = -0.011, p.mass_curvature = 0.003;
  p.inertia = 0.11, p.inertia_rate = -0.0004, p.inertia_curvature = 0.0002;
  return p;
}

// Ballistic coast rows x_0 - coast(x(0), t_ign): the components that depend on t_ign.
constexpr int kCoastTimeRows[] = {state::kPx, state::kPz, state::kVz, state::kTheta};


}  // namespace unthrottled::planner_detail
