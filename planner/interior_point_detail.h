// Internal to the planner: a primal-dual interior point of our own for the collocation NLP
// (attempt_policy() in planner.h says when it runs), solving its KKT systems with
// planner/kkt's LDL^T directly. The algorithm is Ipopt's (Waechter and Biegler, "On the
// implementation of an interior-point filter line-search algorithm", Math. Program. 106,
// 2006) in its monotone form, without what a landing plan rarely needs: slacks for the
// inequality rows; bounds relaxed by 1e-10 as Ipopt's bound_relax_factor; the start pushed 0.1
// into its bounds, bound multipliers 1, constraint multipliers the least-squares estimate
// where its max-norm is at most 100 (else 0, as Ipopt with constr_mult_init_max 100); the
// Fiacco-McCormick barrier
// update (mu held until the barrier problem is solved to 10 mu, then mu <- max(1e-11,
// min(0.1 mu, mu^1.5)); converged once the tolerances hold with mu <= 1e-10, the constraint
// tolerance on g_l <= g(z) <= g_u itself as Ipopt's constr_viol_tol); Ipopt's
// inertia correction (delta_w from 1e-8, x100 then x8, a third
// of the last one first once needed; delta_c = 1e-8 mu^0.25 once a pivot was zero); the
// fraction-to-the-boundary rule tau = max(0.99, 1 - mu), a bound that a step leaves closer
// to v than 16 eps max(1, |v|) (v - l may round to 0 once mu < eps) moved out to that
// distance, as Ipopt's slack_move does; the filter line search on
// (||c||_1, barrier objective) with Ipopt's constants, halving the step, with up to 4
// second-order corrections. No restoration phase: where the line search finds no acceptable step the
// solve stops (status kLineSearchFailed) and the planner solves the problem with Ipopt instead.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "unthrottled/planner/collocation_nlp.h"
#include "unthrottled/planner/kkt/sparse_ldl.h"
#include "unthrottled/planner/nlp_settings_detail.h"

namespace unthrottled::planner_detail {

/// A warm start's multipliers (Ipopt's convention, the NLP's layout: InteriorPointResult)
/// and first barrier parameter.
struct InteriorPointWarmStart {
  const Eigen::VectorXd* z_lower = nullptr;
  const Eigen::VectorXd* z_upper = nullptr;
  const Eigen::VectorXd* lambda = nullptr;
  double mu = kColdStartMu;
};

struct InteriorPointOptions {
  double tolerance = 1e-9;         ///< scaled optimality error (Ipopt's tol)
  double constraint_tolerance = kConstraintViolationTolerance;  ///< on g_l <= g(z) <= g_u, max norm
  int max_iterations = 500;
  double mu_linear_decrease = 0.1;  ///< the barrier update's linear factor
  bool verbose = false;             ///< an iteration log on stdout, in Ipopt's columns
  /// With a warm start the start is pushed only 1e-9 into its bounds, the multipliers start
  /// at the given ones (at least 1e-9 on each bound; a slack's from its row's lambda) and mu
  /// at the given one, as Ipopt's warm start (ipopt_solver.cc); none: a cold start.
  std::optional<InteriorPointWarmStart> warm_start;
};

enum class InteriorPointStatus { kConverged, kIterationLimit, kLineSearchFailed, kSingular, kEvaluationFailed };
const char* to_string(InteriorPointStatus status);

/// A solve's outcome: the iterate and multipliers in Ipopt's convention (lambda: of g, the
/// Lagrangian f + lambda^T g - z_lower^T (z - l) - z_upper^T (u - z); a fixed variable's
/// multipliers are 0), and where the time went.
struct InteriorPointResult {
  InteriorPointStatus status = InteriorPointStatus::kEvaluationFailed;
  int iterations = 0;
  double objective = 0.0;
  Eigen::VectorXd z, z_lower, z_upper, lambda;
  double callback_seconds = 0.0;  ///< in the NLP's functions
  double kkt_seconds = 0.0;       ///< assembling, factorizing and solving the KKT systems
};

/// Solves the NLP from `start` (inside its bounds), its KKT pattern analysed by `analyses`
/// (the caller's, kept over its solves; null: for this solve only).
InteriorPointResult solve_interior_point(const CollocationNlp& nlp, const Eigen::VectorXd& start,
                                         const InteriorPointOptions& options,
                                         kkt::LdlAnalyses* analyses = nullptr);

}  // namespace unthrottled::planner_detail
