#include "unthrottled/controller/tvlqr.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"

namespace unthrottled {

GainSchedule constant_gain_schedule(const GainMatrix& K) {
  GainSchedule s;
  s.t = {0.0};
  s.K = {K};
  return s;
}

GainMatrix gains_at(const GainSchedule& schedule, double time) {
  if (schedule.t.size() == 1 || time <= schedule.t.front()) return schedule.K.front();
  if (time >= schedule.t.back()) return schedule.K.back();
  const std::size_t k = segment_index(schedule.t, time);
  const double s = (time - schedule.t[k]) / (schedule.t[k + 1] - schedule.t[k]);
  return (1 - s) * schedule.K[k] + s * schedule.K[k + 1];
}

GainSchedule time_varying_lqr(const ReferenceTrajectory& ref, const State& q_diag,
                              const Input& r_diag, const StateMatrix& terminal_weight,
                              int substeps) {
  if (substeps < 1) throw std::invalid_argument("time_varying_lqr: substeps must be >= 1");
  const StateMatrix Q = q_diag.asDiagonal();
  const Eigen::Matrix2d R_inv = r_diag.cwiseInverse().asDiagonal();
  // dP/dt at time t (forward time); integrated with negative steps.
  auto riccati = [&](double t, const StateMatrix& P) {
    const Reference r = reference_at(ref, t);
    StateMatrix A;
    InputMatrix B;
    averaged_dynamics_jacobian(r.x, r.u, ref.vehicle_at(t), &A, &B);
    const StateMatrix dP = -(A.transpose() * P + P * A - P * B * R_inv * B.transpose() * P + Q);
    return StateMatrix(0.5 * (dP + dP.transpose()));
  };
  auto gain = [&](std::size_t k, const StateMatrix& P) {
    StateMatrix A;
    InputMatrix B;
    averaged_dynamics_jacobian(ref.x[k], ref.u[k], ref.vehicle_at(ref.t[k]), &A, &B);
    return GainMatrix(R_inv * B.transpose() * P);
  };
  const std::size_t n = ref.t.size();
  GainSchedule s;
  s.t = ref.t;
  s.K.resize(n);
  s.P.resize(n);
  StateMatrix P = terminal_weight;
  s.P[n - 1] = P;
  // The reference is only piecewise smooth at knots (linear input); evaluate the right-hand
  // side strictly inside each segment so every RK4 stage sees that segment's data.
  for (std::size_t k = n - 1; k > 0; --k) {
    const double t1 = ref.t[k], t0 = ref.t[k - 1];
    // The Riccati flow is stiff where P is large (a heavy terminal weight): its fastest rate
    // is about |A| + |B R^-1 B^T P|. Take enough RK4 substeps to keep h times that below 1
    // (RK4's real stability limit is 2.8), and at least `substeps`.
    StateMatrix A;
    InputMatrix B;
    averaged_dynamics_jacobian(ref.x[k], ref.u[k], ref.vehicle_at(t1), &A, &B);
    const double rate = A.norm() + (B * R_inv * B.transpose() * P).norm();
    const int n_sub = std::clamp(static_cast<int>(std::ceil((t1 - t0) * rate)), substeps, 100000);
    const double h = (t0 - t1) / n_sub;  // negative
    // The end stages are nudged 1e-9 h into the segment (guard) so they see its data.
    const double guard = 1e-9 * std::abs(h);
    double t = t1;
    for (int i = 0; i < n_sub; ++i) {
      P = rk4_combine(
          P, h, riccati(t - guard, P),
          [&](const StateMatrix& y) { return riccati(t + 0.5 * h, y); },
          [&](const StateMatrix& y) { return riccati(t + h + guard, y); });
      t = (i + 1 == n_sub) ? t0 : t + h;
    }
    s.P[k - 1] = P;
  }
  for (std::size_t k = 0; k < n; ++k) s.K[k] = gain(k, s.P[k]);
  return s;
}

}  // namespace unthrottled
