// Internal to the planner: the variables and the KKT system of its interior point
// (interior_point.cc): which variables move, with their bounds, and the matrix
//   [W + Sigma + delta_w I   J^T      ]
//   [J                      -delta_c I]
// assembled from the NLP's Hessian and Jacobian triplets and factored by planner/kkt's LDL^T
// in AMD's order, analysed once per pattern by the caller's kkt::LdlAnalyses.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <stdexcept>
#include <vector>

#include "unthrottled/planner/collocation_nlp.h"
#include "unthrottled/planner/kkt/sparse_ldl.h"

namespace unthrottled::planner_detail {

/// The interior point's variables v = [free z (lower != upper); one slack per inequality row]
/// and their bounds, relaxed by kBoundRelaxFactor (nlp_settings_detail.h) as Ipopt's are.
struct InteriorPointLayout {
  explicit InteriorPointLayout(const CollocationNlp& nlp);

  int n = 0, m = 0, free = 0, vars = 0;  ///< z's size, rows, free variables, all of v
  std::vector<int> v_of_z, z_of_v, slack_of_row, row_of_slack;  ///< -1: fixed / an equality
  Eigen::VectorXd z_lower, z_upper, g_lower, g_upper, lower, upper;
  std::vector<char> has_lower, has_upper;  ///< per variable of v: its bound is finite
  int bounds = 0;  ///< finite bounds of v
};

/// AMD found no order for a KKT pattern.
struct KktAnalysisError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The KKT matrix of a layout: its triplets (Hessian and Jacobian entries of free variables,
/// the slacks' -1, one diagonal entry per row), AMD's order, the scheduled LDL^T and the factors.
/// The constructor throws KktAnalysisError if AMD fails.
class InteriorPointKkt {
 public:
  InteriorPointKkt(const CollocationNlp& nlp, const InteriorPointLayout& layout,
                   kkt::LdlAnalyses& analyses);

  const std::vector<int>& jacobian_rows() const { return jacobian_rows_; }
  /// Per Jacobian entry: its column in v (-1: a fixed variable's).
  const std::vector<int>& jacobian_v() const { return jacobian_v_; }
  /// Factorizes the matrix with these Hessian and Jacobian values, Sigma + delta_w on the
  /// variables' diagonal and -delta_c on the constraints'; the status with its inertia.
  kkt::FactorStatus factorize(const std::vector<double>& hessian, const std::vector<double>& jacobian,
                              const Eigen::VectorXd& sigma, double delta_w, double delta_c);
  /// Solves with the last successful factorization, in place.
  void solve(Eigen::VectorXd* rhs);

 private:
  int nv_, m_, size_;
  int slack_first_ = 0, diagonal_first_ = 0;
  std::vector<int> jacobian_rows_, jacobian_v_, hessian_slot_, jacobian_slot_;
  std::vector<double> values_, lx_, d_, work_, y_, upper_;
  std::shared_ptr<const kkt::LdlAnalysis> analysis_;
};

}  // namespace unthrottled::planner_detail
