// Internal to interior_point.cc and interior_point_step.cc: the interior point's iterate
// and its operations (interior_point_detail.h describes the algorithm). interior_point.cc
// has the start, the optimality errors, the barrier update and the iteration;
// interior_point_step.cc the step: the KKT factorization with inertia correction, the Newton
// direction, the filter line search and the accepted step's safeguards.
#pragma once

#include <chrono>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/interior_point_detail.h"
#include "unthrottled/planner/interior_point_kkt_detail.h"

namespace unthrottled::planner_detail {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr double kTauMin = 0.99;  // the fraction to the boundary: tau = max(kTauMin, 1 - mu)
// delta_c = kDeltaC mu^kDeltaCExponent once a pivot was zero (the least-squares multipliers'
// system is regularized by kDeltaC where it is singular).
constexpr double kDeltaC = 1e-8, kDeltaCExponent = 0.25;

// The optimality errors of an iterate at a barrier parameter (Ipopt's E_mu, scaled, and its
// unscaled parts).
struct Errors {
  double scaled = 0.0, dual = 0.0, primal = 0.0, complementarity = 0.0;
};

class InteriorPoint {
 public:
  InteriorPoint(const CollocationNlp& nlp, const InteriorPointOptions& options,
                kkt::LdlAnalyses& analyses)
      : nlp_(nlp), o_(options), layout_(nlp), kkt_(nlp, layout_, analyses) {}

  InteriorPointResult solve(const Eigen::VectorXd& start);

 private:
  bool start_at(const Eigen::VectorXd& start);
  void start_multipliers_at(const InteriorPointWarmStart& warm);
  void least_squares_multipliers();
  bool evaluate(const Eigen::VectorXd& v, double* f, Eigen::VectorXd* c);
  void evaluate_derivatives();
  void update_jacobian_times_y();
  Errors errors(double mu) const;
  double constraint_violation() const;
  void update_barrier();
  bool factorize();
  void direction(const Eigen::VectorXd& c);
  double max_step(double* alpha_z) const;
  bool acceptable(double alpha, double theta, double phi, double slope);
  bool line_search();
  void accept_step();
  double bound_log_sum(const Eigen::VectorXd& v) const;
  void finish(InteriorPointResult* r) const;
  void log_iteration(int iteration, const Errors& e) const;

  const CollocationNlp& nlp_;
  InteriorPointOptions o_;
  InteriorPointLayout layout_;
  InteriorPointKkt kkt_;
  PointValues points_;
  Eigen::VectorXd z_, zt_;                     // full iterate (the accepted one, a trial one)
  Eigen::VectorXd v_, y_, zl_, zu_, c_;        // iterate, multipliers, constraint residuals
  Eigen::VectorXd grad_, jty_, sl_, su_;       // objective gradient, J^T y, distances to the bounds
  Eigen::VectorXd dv_, dy_, dzl_, dzu_, trial_v_, trial_c_;
  std::vector<double> jacobian_, hessian_, g_;
  double f_ = 0.0, trial_f_ = 0.0, mu_ = kColdStartMu, tau_ = kTauMin;
  double log_sum_ = 0.0, trial_log_sum_ = 0.0;  // bound_log_sum() of v and of the trial point
  double delta_w_last_ = 0.0, alpha_ = 0.0, alpha_z_ = 0.0, theta_max_ = 0.0, theta_min_ = 0.0;
  bool jacobian_degenerate_ = false;
  std::vector<std::pair<double, double>> filter_;
  double callback_seconds_ = 0.0, kkt_seconds_ = 0.0;
};

}  // namespace unthrottled::planner_detail
