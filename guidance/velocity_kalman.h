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

}  // namespace unthrottled::detail
