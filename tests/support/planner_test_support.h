// Shared by the planner's derivative tests: a transcription's exact sparse derivatives at a
// point as dense matrices, beside central differences of the values they differentiate.
#pragma once

#include <Eigen/Core>

#include <set>
#include <utility>
#include <vector>

#include "unthrottled/planner/transcription.h"
#include "test_support.h"

namespace unthrottled::testing {

/// Dense matrix of sparse triplets (duplicates summed); `symmetric` mirrors the lower part.
inline Eigen::MatrixXd dense(int rows, int cols, const std::vector<int>& r,
                             const std::vector<int>& c, const std::vector<double>& v,
                             bool symmetric) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, cols);
  for (std::size_t k = 0; k < v.size(); ++k) {
    m(r[k], c[k]) += v[k];
    if (symmetric && r[k] != c[k]) m(c[k], r[k]) += v[k];
  }
  return m;
}

/// The gradient of the Lagrangian, grad J + J^T lambda - z_L + z_U, of `tr` at a result's
/// iterate with its multipliers (Ipopt's convention; `tr` in the result's layout).
inline Eigen::VectorXd lagrangian_gradient(const CollocationNlp& tr, const PlanResult& r) {
  Eigen::VectorXd gradient(tr.variables());
  tr.objective_gradient(r.z.data(), gradient.data());
  std::vector<int> rows(tr.jacobian_nonzeros()), cols(tr.jacobian_nonzeros());
  std::vector<double> values(tr.jacobian_nonzeros());
  tr.jacobian_structure(rows.data(), cols.data());
  tr.jacobian_values(r.z.data(), values.data());
  for (std::size_t k = 0; k < values.size(); ++k) gradient[cols[k]] += values[k] * r.lambda[rows[k]];
  return gradient + r.z_upper - r.z_lower;
}

/// The largest |lagrangian_gradient| over the variables that are not fixed (lower != upper).
inline double free_stationarity(const CollocationNlp& tr, const PlanResult& r) {
  const Eigen::VectorXd stationarity = lagrangian_gradient(tr, r);
  Eigen::VectorXd lower, upper;
  tr.variable_bounds(&lower, &upper);
  double worst = 0.0;
  for (int i = 0; i < tr.variables(); ++i)
    if (lower[i] != upper[i]) worst = std::max(worst, std::abs(stationarity[i]));
  return worst;
}

struct TranscriptionDerivatives {
  Eigen::MatrixXd jacobian, jacobian_numeric;  ///< dg/dz (m x n): sparse, and differences of g
  /// Hessian of sigma J + lambda^T g (n x n): sparse, and differences of its exact gradient.
  Eigen::MatrixXd hessian, hessian_numeric;
  Eigen::MatrixXd gradient, gradient_numeric;  ///< dJ/dz (1 x n): exact, and differences of J
  bool hessian_lower = true;   ///< every Hessian entry is in the lower triangle
  bool unique_entries = true;  ///< no (row, col) twice in either pattern
};

/// The derivatives of `tr` at z for the Lagrangian weights (sigma, lambda).
inline TranscriptionDerivatives transcription_derivatives(const CollocationNlp& tr,
                                                          const Eigen::VectorXd& z, double sigma,
                                                          const Eigen::VectorXd& lambda) {
  const int n = tr.variables(), m = tr.constraints();
  TranscriptionDerivatives d;
  std::vector<int> jr(tr.jacobian_nonzeros()), jc(tr.jacobian_nonzeros());
  std::vector<double> jv(tr.jacobian_nonzeros());
  tr.jacobian_structure(jr.data(), jc.data());
  tr.jacobian_values(z.data(), jv.data());
  d.jacobian = dense(m, n, jr, jc, jv, false);
  d.jacobian_numeric = numerical_jacobian(
      [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd out(m);
        tr.constraint_values(x.data(), out.data());
        return out;
      },
      z);

  // Gradient of the Lagrangian sigma J + lambda^T g, from the exact first derivatives.
  const auto lagrangian_gradient = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd grad(n);
    tr.objective_gradient(x.data(), grad.data());
    std::vector<double> values(jv.size());
    tr.jacobian_values(x.data(), values.data());
    Eigen::VectorXd out = sigma * grad;
    for (std::size_t k = 0; k < values.size(); ++k) out[jc[k]] += lambda[jr[k]] * values[k];
    return out;
  };
  std::vector<int> hr(tr.hessian_nonzeros()), hc(tr.hessian_nonzeros());
  std::vector<double> hv(tr.hessian_nonzeros());
  tr.hessian_structure(hr.data(), hc.data());
  tr.hessian_values(z.data(), sigma, lambda.data(), hv.data());
  for (std::size_t k = 0; k < hr.size(); ++k) d.hessian_lower = d.hessian_lower && hr[k] >= hc[k];
  d.hessian = dense(n, n, hr, hc, hv, true);
  d.hessian_numeric = numerical_jacobian(lagrangian_gradient, z);

  Eigen::VectorXd grad(n);
  tr.objective_gradient(z.data(), grad.data());
  d.gradient = grad.transpose();
  d.gradient_numeric = numerical_jacobian(
      [&](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, tr.objective(x.data())); },
      z);

  std::set<std::pair<int, int>> seen;
  for (std::size_t k = 0; k < jr.size(); ++k) d.unique_entries &= seen.insert({jr[k], jc[k]}).second;
  seen.clear();
  for (std::size_t k = 0; k < hr.size(); ++k) d.unique_entries &= seen.insert({hr[k], hc[k]}).second;
  return d;
}

}  // namespace unthrottled::testing
