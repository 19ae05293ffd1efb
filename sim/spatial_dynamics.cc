#include "unthrottled/sim/spatial_dynamics.h"

#include <unsupported/Eigen/AutoDiff>

namespace unthrottled::spatial {
namespace {

template <int N>
using Derivatives = Eigen::Matrix<double, N, 1>;
template <int N>
using AD = Eigen::AutoDiffScalar<Derivatives<N>>;

// x (13) then the inputs (M): seeds for a forward-mode Jacobian of f(x, inputs).
template <int M>
StateT<AD<kStateDim + M>> seeded_state(const State& x) {
  StateT<AD<kStateDim + M>> xs;
  for (int i = 0; i < kStateDim; ++i) xs[i] = AD<kStateDim + M>(x[i], kStateDim + M, i);
  return xs;
}

template <int M>
void split(const StateT<AD<kStateDim + M>>& f, StateMatrix* a,
           Eigen::Matrix<double, kStateDim, M>* b) {
  for (int i = 0; i < kStateDim; ++i) {
    a->row(i) = f[i].derivatives().template head<kStateDim>().transpose();
    b->row(i) = f[i].derivatives().template tail<M>().transpose();
  }
}

}  // namespace

Vehicle axisymmetric(const unthrottled::Vehicle& planar, double roll_inertia) {
  Vehicle v;
  v.mass = planar.mass;
  v.inertia = Eigen::Vector3d(planar.inertia, planar.inertia, roll_inertia);
  v.lever_arm = planar.lever_arm;
  v.thrust = planar.thrust;
  v.gravity = planar.gravity;
  v.delta_max = planar.delta_max;
  v.force = Eigen::Vector3d(planar.force_x, 0.0, planar.force_z);
  return v;
}

Vehicle paper_vehicle() {
  const unthrottled::Vehicle planar = unthrottled::paper_vehicle();
  const double radius = 0.05;  // m
  return axisymmetric(planar, 0.5 * planar.mass * radius * radius);
}

void full_dynamics_jacobian(const State& x, const Gimbal& delta, double roll_torque,
                            const Vehicle& v, StateMatrix* a,
                            Eigen::Matrix<double, kStateDim, kGimbalDim>* b) {
  constexpr int kN = kStateDim + kGimbalDim + 1;
  const auto xs = seeded_state<kGimbalDim + 1>(x);
  const GimbalT<AD<kN>> ds(AD<kN>(delta[0], kN, kStateDim), AD<kN>(delta[1], kN, kStateDim + 1));
  const AD<kN> tau(roll_torque, kN, kStateDim + 2);
  const StateT<AD<kN>> f = full_dynamics<AD<kN>>(xs, ds, tau, v);
  Eigen::Matrix<double, kStateDim, kGimbalDim + 1> bt;
  split<kGimbalDim + 1>(f, a, &bt);
  *b = bt.leftCols<kGimbalDim>();
}

void averaged_dynamics_jacobian(const State& x, const Input& u, const Vehicle& v, StateMatrix* a,
                                InputMatrix* b) {
  constexpr int kN = kStateDim + kInputDim;
  const auto xs = seeded_state<kInputDim>(x);
  InputT<AD<kN>> us;
  for (int i = 0; i < kInputDim; ++i) us[i] = AD<kN>(u[i], kN, kStateDim + i);
  split<kInputDim>(averaged_dynamics<AD<kN>>(xs, us, v), a, b);
}

State upright_at_rest(const Eigen::Vector3d& p) {
  State x = State::Zero();
  x.segment<3>(state::kPx) = p;
  x[state::kQw] = 1.0;
  return x;
}

}  // namespace unthrottled::spatial
