// The one Kalman window update of the thrust estimators (planar thrust_estimator.h, spatial
// spatial_thrust_estimator.h): a filter whose first M states are the sensed velocities,
// the last of them vertical (gravity acts there), the rest parameters (k, the force per
// mass, a motor's stretch), propagated over one oscillation period and corrected with the
// velocities sensed at its end.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace unthrottled::detail {

/// One window: the mean propagated with f (and gravity's dv on the vertical velocity
/// s[M - 1]), the covariance with the Jacobian and the process noise q (already times the
/// window's duration), then the correction with the velocity measurement v (H = [I_M 0],
/// variance r2 per component).
template <int N, int M>
void kalman_window_update(const Eigen::Matrix<double, N, N>& f,
                          const Eigen::Matrix<double, N, N>& jacobian,
                          const Eigen::Matrix<double, N, 1>& q, double gravity_dv,
                          const Eigen::Matrix<double, M, 1>& v, double r2,
                          Eigen::Matrix<double, N, 1>* s, Eigen::Matrix<double, N, N>* p) {
  using Matrix = Eigen::Matrix<double, N, N>;
  using Measured = Eigen::Matrix<double, M, M>;
  *s = f * *s;
  (*s)[M - 1] -= gravity_dv;
  *p = jacobian * *p * jacobian.transpose();
  p->diagonal() += q;
  // The gain is P H^T (H P H^T + R)^-1.
  const Measured innovation_cov = p->template topLeftCorner<M, M>() + r2 * Measured::Identity();
  const Eigen::Matrix<double, N, M> gain = p->template leftCols<M>() * innovation_cov.inverse();
  *s += gain * (v - s->template head<M>());
  const Matrix ikh = Matrix::Identity() - gain * Eigen::Matrix<double, M, N>::Identity();
  *p = ikh * *p * ikh.transpose() + r2 * gain * gain.transpose();  // Joseph form
}

/// The same window for a filter whose last state (a motor's burn-time stretch) is observed
/// only with `observe_last`: otherwise the first N - 1 states are updated alone and the last
/// one, and its covariance, keep their values (the arithmetic of a filter without it).
template <int N, int M>
void kalman_window_update_last_optional(const Eigen::Matrix<double, N, N>& f,
                                        const Eigen::Matrix<double, N, N>& jacobian,
                                        const Eigen::Matrix<double, N, 1>& q, double gravity_dv,
                                        const Eigen::Matrix<double, M, 1>& v, double r2, bool observe_last,
                                        Eigen::Matrix<double, N, 1>* s, Eigen::Matrix<double, N, N>* p) {
  if (observe_last) {
    kalman_window_update<N, M>(f, jacobian, q, gravity_dv, v, r2, s, p);
    return;
  }
  constexpr int n = N - 1;
  Eigen::Matrix<double, n, 1> head = s->template head<n>();
  Eigen::Matrix<double, n, n> corner = p->template topLeftCorner<n, n>();
  const Eigen::Matrix<double, n, n> f_head = f.template topLeftCorner<n, n>();
  kalman_window_update<n, M>(f_head, f_head, q.template head<n>(), gravity_dv, v, r2, &head, &corner);
  s->template head<n>() = head;
  p->template topLeftCorner<n, n>() = corner;
}

}  // namespace unthrottled::detail
