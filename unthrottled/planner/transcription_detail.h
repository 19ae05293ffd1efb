// Internal to the planner: the collocation layout helpers and the jets of the averaged
// dynamics that transcription*.cc share (not part of the planner's interface).
#pragma once

#include <cstdio>
#include <string>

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

// w . f(x, u) with its gradient and Hessian over [x, u].
inline Jet2 weighted_dynamics(const State& x, const Input& u, const State& w, const Vehicle& v) {
  StateT<Jet2> xj;
  InputT<Jet2> uj;
  for (int i = 0; i < kStateDim; ++i) xj[i] = Jet2::variable(x[i], i);
  for (int i = 0; i < kInputDim; ++i) uj[i] = Jet2::variable(u[i], kStateDim + i);
  const StateT<Jet2> f = averaged_dynamics<Jet2>(xj, uj, v);
  Jet2 sum;
  for (int i = 0; i < kStateDim; ++i)
    if (w[i] != 0.0) sum = sum + f[i] * w[i];
  return sum;
}

constexpr int kTau = planner_detail::kJetDim;  // jet seed of the time since ignition

// f(x, u, P(tau)) as jets over [x, u, tau]: each component's value, gradient and Hessian.
inline StateT<MotorJet> motor_dynamics(const State& x, const Input& u, const Vehicle& v,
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

inline MotorJet weighted_motor_dynamics(const State& x, const Input& u, const State& w,
                                 const Vehicle& v, const PropulsionDerivatives& p) {
  const StateT<MotorJet> f = motor_dynamics(x, u, v, p);
  MotorJet sum;
  for (int i = 0; i < kStateDim; ++i)
    if (w[i] != 0.0) sum = sum + f[i] * w[i];
  return sum;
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
