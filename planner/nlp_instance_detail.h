// Internal to the planner: one solve's problem as its NLP solvers see it (the collocation,
// its bounds, its start and the guess in the collocation's layout), built once per
// Planner::solve for every attempt, and what Ipopt keeps of a problem between solves.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/collocation_nlp.h"
#include "unthrottled/planner/nlp_settings_detail.h"
#include "unthrottled/planner/plan_problem.h"

namespace unthrottled::planner_detail {

// A warm start's barrier parameter starts at this multiple of the mean complementarity of
// its bound multipliers (NlpInstance::start_complementarity): the guided campaigns land as
// with a cold start's adaptive mu (`montecarlo` of the *_guided scenarios; docs/results.md).
constexpr double kWarmStartMuFactor = 10.0;

// Ipopt's bounds at or beyond +/-1e19 are infinite (nlp_lower_bound_inf, nlp_upper_bound_inf).
constexpr double kIpoptInfinity = 1e19;
// Ipopt's gradient-based scaling scales a function whose gradient at the start exceeds this
// (nlp_scaling_max_gradient).
constexpr double kScalingMaxGradient = 100.0;

// How Ipopt classifies a bound pair: which ends are finite, or fixed (lower == upper).
inline signed char bound_kind(double lower, double upper) {
  if (lower == upper) return 4;
  return static_cast<signed char>((lower > -kIpoptInfinity ? 1 : 0) + (upper < kIpoptInfinity ? 2 : 0));
}

// What Ipopt keeps of a problem between solves with warm_start_same_structure: dimensions,
// sparsity and the classification of every bound.
struct NlpStructure {
  LinearSolver linear_solver = LinearSolver::kLdl;
  bool limited_memory = false;
  std::vector<int> jacobian_rows, jacobian_cols, hessian_rows, hessian_cols;
  std::vector<signed char> variable_kinds, constraint_kinds;
  bool operator==(const NlpStructure& o) const {
    return linear_solver == o.linear_solver && limited_memory == o.limited_memory &&
           jacobian_rows == o.jacobian_rows && jacobian_cols == o.jacobian_cols &&
           hessian_rows == o.hessian_rows && hessian_cols == o.hessian_cols &&
           variable_kinds == o.variable_kinds && constraint_kinds == o.constraint_kinds;
  }
};

// One solve's problem as Ipopt sees it: the collocation, its bounds and starting point, and
// the guess with its iterate and multipliers in the collocation's layout.
struct NlpInstance {
  NlpInstance(const PlanProblem& problem, const GuessTrajectory& plan_guess,
              CompressedScheduleCache* schedules = nullptr)
      : NlpInstance(make_collocation(problem, schedules), plan_guess) {}
  // Any collocation (the spatial one): `plan_guess` in the plan layout, or only a raw iterate.
  NlpInstance(std::unique_ptr<const CollocationNlp> nlp_of_problem, const GuessTrajectory& plan_guess)
      : collocation(std::move(nlp_of_problem)),
        guess(&collocation->nlp_guess(plan_guess, &converted_guess)) {
    start = nlp().initial_point(plan_guess);
    nlp().variable_bounds(&z_lower, &z_upper);
    nlp().constraint_bounds(&g_lower, &g_upper);
    // A start outside the bounds would only be pushed in by Ipopt; clip it here so the
    // derivative checker and the first iterate see a point the model is meant for.
    start = start.cwiseMax(z_lower).cwiseMin(z_upper);
  }

  bool has_duals() const {
    const int n = nlp().variables();
    return guess->z.size() == n && guess->z_lower.size() == n && guess->z_upper.size() == n &&
           guess->lambda.size() == nlp().constraints();
  }

  NlpStructure structure(LinearSolver linear_solver, bool limited_memory) const {
    NlpStructure s;
    s.linear_solver = linear_solver;
    s.limited_memory = limited_memory;
    s.jacobian_rows.resize(nlp().jacobian_nonzeros());
    s.jacobian_cols.resize(nlp().jacobian_nonzeros());
    nlp().jacobian_structure(s.jacobian_rows.data(), s.jacobian_cols.data());
    s.hessian_rows.resize(nlp().hessian_nonzeros());
    s.hessian_cols.resize(nlp().hessian_nonzeros());
    nlp().hessian_structure(s.hessian_rows.data(), s.hessian_cols.data());
    for (int i = 0; i < z_lower.size(); ++i) s.variable_kinds.push_back(bound_kind(z_lower[i], z_upper[i]));
    for (int i = 0; i < g_lower.size(); ++i) s.constraint_kinds.push_back(bound_kind(g_lower[i], g_upper[i]));
    return s;
  }

  // The mean complementarity of a warm start's bound multipliers at the start, z_L,i (z_i -
  // l_i) and z_U,i (u_i - z_i) over the finite bounds of the variables that are not fixed:
  // Ipopt's average complementarity without the inequality rows' slacks (0 without bounds).
  double start_complementarity() const {
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < start.size(); ++i) {
      const signed char kind = bound_kind(z_lower[i], z_upper[i]);
      if (kind == 4) continue;  // fixed: Ipopt removes the variable
      if (kind & 1) {
        sum += guess->z_lower[i] * (start[i] - z_lower[i]);
        ++count;
      }
      if (kind & 2) {
        sum += guess->z_upper[i] * (z_upper[i] - start[i]);
        ++count;
      }
    }
    return count > 0 ? sum / count : 0.0;
  }
  // A warm start's barrier parameter (Ipopt's and the interior point's):
  // kWarmStartMuFactor x the start's complementarity within [kMuMin, kColdStartMu]; a guess
  // whose multipliers give no finite complementarity starts as a cold start would.
  double warm_start_mu() const {
    const double mu = kWarmStartMuFactor * start_complementarity();
    return std::isfinite(mu) ? std::clamp(mu, kMuMin, kColdStartMu) : kColdStartMu;
  }
  // Whether Ipopt's gradient-based scaling at the start is the identity: no objective
  // gradient entry and no Jacobian entry (in the columns of variables that are not fixed,
  // which Ipopt removes) above kScalingMaxGradient. `s`: this instance's structure().
  bool unscaled_at_start(const NlpStructure& s) const {
    const int n = nlp().variables();
    PointValues points;  // once for both
    nlp().evaluate_points(start.data(), true, &points);
    std::vector<double> gradient(n);
    nlp().objective_gradient(start.data(), gradient.data(), &points);
    for (int i = 0; i < n; ++i)
      if (z_lower[i] != z_upper[i] && !(std::abs(gradient[i]) <= kScalingMaxGradient)) return false;
    const std::vector<int>& cols = s.jacobian_cols;
    std::vector<double> values(cols.size());
    nlp().jacobian_values(start.data(), values.data(), &points);
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (z_lower[cols[k]] != z_upper[cols[k]] && !(std::abs(values[k]) <= kScalingMaxGradient))
        return false;
    return true;
  }

  const CollocationNlp& nlp() const { return *collocation; }

  NlpInstance(const NlpInstance&) = delete;
  NlpInstance& operator=(const NlpInstance&) = delete;

  std::unique_ptr<const CollocationNlp> collocation;
  GuessTrajectory converted_guess;  ///< the guess in the collocation's layout, if it differs
  const GuessTrajectory* guess;
  Eigen::VectorXd start, z_lower, z_upper, g_lower, g_upper;
};

}  // namespace unthrottled::planner_detail
