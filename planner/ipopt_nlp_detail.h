// Internal to the planner: the landing problem as an Ipopt::TNLP over one solve's
// NlpInstance (nlp_instance_detail.h). Only ipopt_solver.cc includes it.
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
#include "unthrottled/planner/nlp_instance_detail.h"

namespace unthrottled::ipopt_detail {

using planner_detail::NlpInstance;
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
    SolveAttempt& attempt = result_->attempts.back();  // this solve's (IpoptSolver::solve)
    attempt.message = solver_return_name(status);
    attempt.converged = status == Ipopt::SUCCESS;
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
