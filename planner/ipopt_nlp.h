// Internal to the planner: the landing problem as Ipopt sees it (the transcription as an
// Ipopt::TNLP, its bounds and start) and what Ipopt keeps of it between solves of one
// structure. Only ipopt_solver.cc includes it.
#pragma once

#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/planner/collocation_nlp.h"

namespace unthrottled::ipopt_detail {

using Ipopt::Index;
using Ipopt::Number;
using Clock = std::chrono::steady_clock;

inline const char* solver_return_name(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS: return "SUCCESS";
    case Ipopt::MAXITER_EXCEEDED: return "MAXITER_EXCEEDED";
    case Ipopt::CPUTIME_EXCEEDED: return "CPUTIME_EXCEEDED";
    case Ipopt::STOP_AT_TINY_STEP: return "STOP_AT_TINY_STEP";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "STOP_AT_ACCEPTABLE_POINT";
    case Ipopt::LOCAL_INFEASIBILITY: return "LOCAL_INFEASIBILITY";
    case Ipopt::USER_REQUESTED_STOP: return "USER_REQUESTED_STOP";
    case Ipopt::FEASIBLE_POINT_FOUND: return "FEASIBLE_POINT_FOUND";
    case Ipopt::DIVERGING_ITERATES: return "DIVERGING_ITERATES";
    case Ipopt::RESTORATION_FAILURE: return "RESTORATION_FAILURE";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "ERROR_IN_STEP_COMPUTATION";
    case Ipopt::INVALID_NUMBER_DETECTED: return "INVALID_NUMBER_DETECTED";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "TOO_FEW_DEGREES_OF_FREEDOM";
    case Ipopt::INVALID_OPTION: return "INVALID_OPTION";
    case Ipopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case Ipopt::INTERNAL_ERROR: return "INTERNAL_ERROR";
    default: return "UNASSIGNED";
  }
}

inline PlanStatus plan_status(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS: return PlanStatus::kSolved;
    case Ipopt::LOCAL_INFEASIBILITY: return PlanStatus::kInfeasible;
    case Ipopt::MAXITER_EXCEEDED:
    case Ipopt::CPUTIME_EXCEEDED: return PlanStatus::kIterationLimit;
    default: return PlanStatus::kFailed;
  }
}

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
  std::string linear_solver;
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
  NlpInstance(const PlanProblem& problem, const GuessTrajectory& plan_guess)
      : collocation(make_collocation(problem)),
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

  NlpStructure structure(const std::string& linear_solver, bool limited_memory) const {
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

class LandingNlp : public Ipopt::TNLP {
 public:
  // The problem of the next solve (kept by the caller until it returns).
  void set_instance(const NlpInstance* instance, PlanResult* result) {
    in_ = instance;
    result_ = result;
    points_valid_ = false;
    callback_seconds_ = 0.0;
  }
  double callback_seconds() const { return callback_seconds_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = tr().variables();
    m = tr().constraints();
    nnz_jac_g = tr().jacobian_nonzeros();
    nnz_h_lag = tr().hessian_nonzeros();
    index_style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::copy_n(in_->z_lower.data(), n, x_l);
    std::copy_n(in_->z_upper.data(), n, x_u);
    std::copy_n(in_->g_lower.data(), m, g_l);
    std::copy_n(in_->g_upper.data(), m, g_u);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy_n(in_->start.data(), n, x);
    if (init_z) {
      if (!in_->has_duals()) return false;
      std::copy_n(in_->guess->z_lower.data(), n, z_L);
      std::copy_n(in_->guess->z_upper.data(), n, z_U);
    }
    if (init_lambda) {
      if (!in_->has_duals()) return false;
      std::copy_n(in_->guess->lambda.data(), m, lambda);
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    const Timer timer(&callback_seconds_);
    obj_value = tr().objective(x);
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override {
    const Timer timer(&callback_seconds_);
    tr().objective_gradient(x, grad_f, &points_at(n, x, new_x, true));
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index, Number* g) override {
    const Timer timer(&callback_seconds_);
    tr().constraint_values(x, g, &points_at(n, x, new_x, false));
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    const Timer timer(&callback_seconds_);
    if (values == nullptr) tr().jacobian_structure(iRow, jCol);
    else tr().jacobian_values(x, values, &points_at(n, x, new_x, true));
    return true;
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index, const Number* lambda,
              bool, Index, Index* iRow, Index* jCol, Number* values) override {
    const Timer timer(&callback_seconds_);
    if (values == nullptr) tr().hessian_structure(iRow, jCol);
    else tr().hessian_values(x, obj_factor, lambda, values, &points_at(n, x, new_x, true));
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result_->status = plan_status(status);
    result_->ipopt_status = solver_return_name(status);
    result_->objective = obj_value;
    result_->z = Eigen::Map<const Eigen::VectorXd>(x, n);
    result_->z_lower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    result_->z_upper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    result_->lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

 private:
  struct Timer {
    explicit Timer(double* total) : total_(total), start_(Clock::now()) {}
    ~Timer() { *total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
    double* total_;
    Clock::time_point start_;
  };

  const CollocationNlp& tr() const { return in_->nlp(); }

  // The dynamics at the points of iterate x, evaluated once per iterate for the
  // objective gradient, the constraints, their Jacobian and the Hessian (with the Jacobian
  // blocks if asked).
  const PointValues& points_at(Index n, const Number* x, bool new_x, bool jacobian) {
    const bool same_x = !new_x && points_valid_ && std::equal(x, x + n, points_x_.data());
    if (!same_x) {
      points_x_.assign(x, x + n);
      points_valid_ = true;
      tr().evaluate_points(x, jacobian, &points_);
    } else if (jacobian && points_.jacobian.empty()) {
      tr().evaluate_points(x, true, &points_);
    }
    return points_;
  }

  const NlpInstance* in_ = nullptr;
  PlanResult* result_ = nullptr;
  PointValues points_;
  std::vector<double> points_x_;
  bool points_valid_ = false;
  double callback_seconds_ = 0.0;
};

}  // namespace unthrottled::ipopt_detail
