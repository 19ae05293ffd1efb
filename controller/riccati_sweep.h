// The backward sweep of the finite-horizon Riccati equation along a sampled reference, for
// any lander model (N error coordinates, M inputs):
//   -P' = A(t)^T P + P A(t) - P B(t) R^-1 B(t)^T P + Q,  P(tf) = P_f,
// integrated with classical RK4 segment by segment, at least `substeps` steps per segment.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "unthrottled/sim/rk4.h"

namespace unthrottled {

/// P at the knot times t. `along(time, &A, &B)` gives the linearization at the interpolated
/// reference (called strictly inside segments), `at_knot(k, &A, &B)` at sample k.
template <int N, int M, class Along, class AtKnot>
std::vector<Eigen::Matrix<double, N, N>> riccati_sweep(
    const std::vector<double>& times, const Along& along, const AtKnot& at_knot,
    const Eigen::Matrix<double, N, N>& Q, const Eigen::Matrix<double, M, M>& R_inv,
    const Eigen::Matrix<double, N, N>& terminal_weight, int substeps) {
  using Square = Eigen::Matrix<double, N, N>;
  using Input = Eigen::Matrix<double, N, M>;
  // dP/dt at time t (forward time); integrated with negative steps.
  auto riccati = [&](double t, const Square& P) {
    Square A;
    Input B;
    along(t, &A, &B);
    const Square dP = -(A.transpose() * P + P * A - P * B * R_inv * B.transpose() * P + Q);
    return Square(0.5 * (dP + dP.transpose()));
  };
  const std::size_t n = times.size();
  std::vector<Square> out(n);
  Square P = terminal_weight;
  out[n - 1] = P;
  // The reference is only piecewise smooth at knots (linear input); evaluate the right-hand
  // side strictly inside each segment so every RK4 stage sees that segment's data.
  for (std::size_t k = n - 1; k > 0; --k) {
    const double t1 = times[k], t0 = times[k - 1];
    // The Riccati flow is stiff where P is large (a heavy terminal weight): its fastest rate
    // is about |A| + |B R^-1 B^T P|. Take enough RK4 substeps to keep h times that below 1
    // (RK4's real stability limit is 2.8), and at least `substeps`.
    Square A;
    Input B;
    at_knot(k, &A, &B);
    const double rate = A.norm() + (B * R_inv * B.transpose() * P).norm();
    const int n_sub = std::clamp(static_cast<int>(std::ceil((t1 - t0) * rate)), substeps, 100000);
    const double h = (t0 - t1) / n_sub;  // negative
    // The end stages are nudged 1e-9 h into the segment (guard) so they see its data.
    const double guard = 1e-9 * std::abs(h);
    double t = t1;
    for (int i = 0; i < n_sub; ++i) {
      P = rk4_combine(
          P, h, riccati(t - guard, P),
          [&](const Square& y) { return riccati(t + 0.5 * h, y); },
          [&](const Square& y) { return riccati(t + h + guard, y); });
      t = (i + 1 == n_sub) ? t0 : t + h;
    }
    out[k - 1] = P;
  }
  return out;
}

}  // namespace unthrottled
