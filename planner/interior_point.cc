// The planner's own interior point (interior_point_detail.h). Variables v = [free z; one
// slack per inequality row], constraints c(v) = [g_E(z) - g_E; g_I(z) - s], bounds l <= v <= u.
// Each iteration solves the primal-dual system
//   [W + Sigma + delta_w I   J^T      ] [dv]     [grad f + J^T y - mu/(v - l) + mu/(u - v)]
//   [J                      -delta_c I] [dy] = - [c                                      ]
// with Sigma = z_l/(v - l) + z_u/(u - v), and recovers the bound multipliers' steps from dv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "unthrottled/planner/interior_point_solver_detail.h"

namespace unthrottled::planner_detail {

const char* to_string(InteriorPointStatus status) {
  switch (status) {
    case InteriorPointStatus::kConverged: return "converged";
    case InteriorPointStatus::kIterationLimit: return "iteration limit";
    case InteriorPointStatus::kLineSearchFailed: return "line search failed";
    case InteriorPointStatus::kSingular: return "KKT matrix singular";
    case InteriorPointStatus::kEvaluationFailed: return "evaluation failed";
  }
  return "unknown";
}

namespace {

// The start's distance to the bounds (bound_push = bound_frac; Ipopt's default is 1e-2). A
// tenth of the range or 0.1 max(1, |bound|): the LQR guesses put the rate rows' slacks near
// their bounds, where the first steps stop at the boundary; 0.1 takes fewer iterations
// (bench_planner, planner_robustness; docs/results.md).
constexpr double kBoundPush = 0.1;
// A warm start's push into the bounds and its multipliers' floor (Ipopt's
// warm_start_bound_push and warm_start_mult_bound_push as ipopt_solver.cc sets them).
constexpr double kWarmStartPush = 1e-9;
constexpr double kBarrierTolFactor = 10.0;  // kappa_epsilon
// The barrier parameter falls to kMuMin (nlp_settings_detail.h), and a solve ends only with
// mu within kBarrierTolFactor of it: Ipopt's monotone floor min(tol, 1e-4) / 11 stops a
// loosely toleranced problem visibly above its optimum (bench_planner's PSOPT problem;
// docs/results.md).
constexpr double kMuSuperlinear = 1.5;      // theta_mu
constexpr double kDualTolerance = 1.0, kComplementarityTolerance = 1e-4;  // Ipopt's defaults
constexpr double kScalingMax = 100.0;       // s_max of the scaled optimality error

}  // namespace

using Eigen::VectorXd;

bool InteriorPoint::evaluate(const VectorXd& v, double* f, VectorXd* c) {
  const Clock::time_point t = Clock::now();
  for (int k = 0; k < layout_.free; ++k) zt_[layout_.z_of_v[k]] = v[k];
  nlp_.evaluate_points(zt_.data(), false, &points_);
  *f = nlp_.objective(zt_.data());
  nlp_.constraint_values(zt_.data(), g_.data(), &points_);
  for (int r = 0; r < layout_.m; ++r) {
    const int s = layout_.slack_of_row[r];
    (*c)[r] = s < 0 ? g_[r] - layout_.g_lower[r] : g_[r] - v[layout_.free + s];
  }
  callback_seconds_ += seconds_since(t);
  return std::isfinite(*f) && c->allFinite();
}

// Gradient and Jacobian at the accepted iterate, J^T y and the distances to the bounds.
void InteriorPoint::evaluate_derivatives() {
  const Clock::time_point t = Clock::now();
  for (int k = 0; k < layout_.free; ++k) z_[layout_.z_of_v[k]] = v_[k];
  nlp_.evaluate_points(z_.data(), true, &points_);
  VectorXd gradient(layout_.n);
  nlp_.objective_gradient(z_.data(), gradient.data(), &points_);
  grad_.setZero(layout_.vars);
  for (int k = 0; k < layout_.free; ++k) grad_[k] = gradient[layout_.z_of_v[k]];
  nlp_.jacobian_values(z_.data(), jacobian_.data(), &points_);
  callback_seconds_ += seconds_since(t);
  update_jacobian_times_y();
  for (int k = 0; k < layout_.vars; ++k) {
    sl_[k] = layout_.has_lower[k] ? v_[k] - layout_.lower[k] : 1.0;
    su_[k] = layout_.has_upper[k] ? layout_.upper[k] - v_[k] : 1.0;
  }
}

// J^T y over v (a slack's column of J is -1 in its row).
void InteriorPoint::update_jacobian_times_y() {
  jty_.setZero(layout_.vars);
  const std::vector<int>& rows = kkt_.jacobian_rows();
  const std::vector<int>& cols = kkt_.jacobian_v();
  for (std::size_t e = 0; e < rows.size(); ++e)
    if (cols[e] >= 0) jty_[cols[e]] += jacobian_[e] * y_[rows[e]];
  for (int k = layout_.free; k < layout_.vars; ++k) jty_[k] -= y_[layout_.row_of_slack[k - layout_.free]];
}

// The start: free variables and slacks (at g(z0)) pushed into their bounds as Ipopt does.
bool InteriorPoint::start_at(const VectorXd& start) {
  const int nv = layout_.vars;
  z_ = start;
  zt_ = start;
  g_.resize(layout_.m);
  jacobian_.resize(kkt_.jacobian_rows().size());
  v_.resize(nv);
  for (int k = 0; k < layout_.free; ++k) v_[k] = start[layout_.z_of_v[k]];
  nlp_.evaluate_points(zt_.data(), false, &points_);
  nlp_.constraint_values(zt_.data(), g_.data(), &points_);
  for (int k = layout_.free; k < nv; ++k) v_[k] = g_[layout_.row_of_slack[k - layout_.free]];
  const double push = o_.warm_start ? kWarmStartPush : kBoundPush;
  for (int k = 0; k < nv; ++k) {
    const double l = layout_.lower[k], u = layout_.upper[k];
    const double pl = push * std::max(1.0, std::abs(l)), pu = push * std::max(1.0, std::abs(u));
    if (layout_.has_lower[k] && layout_.has_upper[k]) {
      v_[k] = std::clamp(v_[k], l + std::min(pl, push * (u - l)), u - std::min(pu, push * (u - l)));
    } else if (layout_.has_lower[k]) {
      v_[k] = std::max(v_[k], l + pl);
    } else if (layout_.has_upper[k]) {
      v_[k] = std::min(v_[k], u - pu);
    }
  }
  zl_ = VectorXd::Zero(nv);
  zu_ = VectorXd::Zero(nv);
  for (int k = 0; k < nv; ++k) {
    if (layout_.has_lower[k]) zl_[k] = 1.0;
    if (layout_.has_upper[k]) zu_[k] = 1.0;
  }
  y_ = VectorXd::Zero(layout_.m);
  if (o_.warm_start) start_multipliers_at(*o_.warm_start);
  sl_.resize(nv);
  su_.resize(nv);
  c_.resize(layout_.m);
  trial_c_.resize(layout_.m);
  if (!evaluate(v_, &f_, &c_)) return false;
  log_sum_ = bound_log_sum(v_);
  const double theta = c_.lpNorm<1>();
  theta_max_ = 1e4 * std::max(1.0, theta);
  theta_min_ = 1e-4 * std::max(1.0, theta);
  return true;
}

// A warm start's multipliers: y = lambda; a variable's bound multipliers as given, a slack's
// from stationarity in s (-y_r - z_l + z_u = 0 for the row's g - s), each at least
// kWarmStartPush on a bound.
void InteriorPoint::start_multipliers_at(const InteriorPointWarmStart& warm) {
  y_ = *warm.lambda;
  for (int k = 0; k < layout_.vars; ++k) {
    double lower = 0.0, upper = 0.0;
    if (k < layout_.free) {
      lower = (*warm.z_lower)[layout_.z_of_v[k]];
      upper = (*warm.z_upper)[layout_.z_of_v[k]];
    } else {
      const double y = y_[layout_.row_of_slack[k - layout_.free]];
      lower = std::max(0.0, -y);
      upper = std::max(0.0, y);
    }
    if (layout_.has_lower[k]) zl_[k] = std::max(lower, kWarmStartPush);
    if (layout_.has_upper[k]) zu_[k] = std::max(upper, kWarmStartPush);
  }
}

Errors InteriorPoint::errors(double mu) const {
  Errors e;
  e.dual = (grad_ + jty_ - zl_ + zu_).lpNorm<Eigen::Infinity>();
  e.primal = c_.lpNorm<Eigen::Infinity>();
  for (int k = 0; k < layout_.vars; ++k) {
    if (layout_.has_lower[k]) e.complementarity = std::max(e.complementarity, std::abs(sl_[k] * zl_[k] - mu));
    if (layout_.has_upper[k]) e.complementarity = std::max(e.complementarity, std::abs(su_[k] * zu_[k] - mu));
  }
  const double z_sum = zl_.lpNorm<1>() + zu_.lpNorm<1>();
  const double s_d = std::max(kScalingMax, (y_.lpNorm<1>() + z_sum) / std::max(1, layout_.m + layout_.bounds)) / kScalingMax;
  const double s_c = std::max(kScalingMax, z_sum / std::max(1, layout_.bounds)) / kScalingMax;
  e.scaled = std::max({e.dual / s_d, e.primal, e.complementarity / s_c});
  return e;
}

// The largest violation of the NLP's own rows g_l <= g(z) <= g_u at the iterate (Ipopt's
// constr_viol). An inequality row's residual g - s may stay at twice the bound relaxation (g
// just inside its bound, the slack at the relaxed one) while g itself holds its bound.
double InteriorPoint::constraint_violation() const {
  double violation = 0.0;
  for (int r = 0; r < layout_.m; ++r) {
    const int s = layout_.slack_of_row[r];
    if (s < 0) {
      violation = std::max(violation, std::abs(c_[r]));
    } else {
      const double g = c_[r] + v_[layout_.free + s];
      violation = std::max({violation, layout_.g_lower[r] - g, g - layout_.g_upper[r]});
    }
  }
  return violation;
}

// Ipopt's start for the constraint multipliers: y minimizing ||grad f + J^T y - z_l + z_u||
// (the system [I J^T; J 0] [w; y] = [-(grad f - z_l + z_u); 0]), kept only if
// ||y||_inf <= kMultiplierStartMax, else 0.
void InteriorPoint::least_squares_multipliers() {
  const Clock::time_point t = Clock::now();
  const int nv = layout_.vars;
  std::vector<double> no_hessian(nlp_.hessian_nonzeros(), 0.0);
  const VectorXd identity = VectorXd::Ones(nv);
  kkt::FactorStatus status = kkt_.factorize(no_hessian, jacobian_, identity, 0.0, 0.0);
  if (!status.ok) status = kkt_.factorize(no_hessian, jacobian_, identity, 0.0, kDeltaC);
  if (status.ok && status.negative_pivots == layout_.m) {
    VectorXd rhs(nv + layout_.m);
    rhs.head(nv) = -(grad_ - zl_ + zu_);
    rhs.tail(layout_.m).setZero();
    kkt_.solve(&rhs);
    if (rhs.tail(layout_.m).lpNorm<Eigen::Infinity>() <= kMultiplierStartMax) {
      y_ = rhs.tail(layout_.m);
      update_jacobian_times_y();
    }
  }
  kkt_seconds_ += seconds_since(t);
}

// Fiacco-McCormick: a barrier problem solved to kappa_epsilon mu lowers mu (more than once if
// the iterate already solves the next one).
void InteriorPoint::update_barrier() {
  while (mu_ > kMuMin && errors(mu_).scaled <= kBarrierTolFactor * mu_) {
    mu_ = std::max(kMuMin, std::min(o_.mu_linear_decrease * mu_, std::pow(mu_, kMuSuperlinear)));
    tau_ = std::max(kTauMin, 1.0 - mu_);
    filter_.clear();
  }
}

// One line of the verbose log, Ipopt's columns: the iterate's objective and errors, the
// barrier parameter, and what led to it (the step's size, delta_w and step lengths).
void InteriorPoint::log_iteration(int iteration, const Errors& e) const {
  if (iteration == 0) std::printf("iter    objective    inf_pr   inf_du lg(mu)  ||d||  lg(rg) alpha_du alpha_pr\n");
  char rg[8] = "   -";
  if (delta_w_last_ > 0.0) std::snprintf(rg, sizeof rg, "%5.1f", std::log10(delta_w_last_));
  std::printf("%4d %14.7e %8.2e %8.2e %5.1f %8.2e %s %8.2e %8.2e\n", iteration, f_, e.primal, e.dual,
              std::log10(mu_), iteration == 0 ? 0.0 : dv_.lpNorm<Eigen::Infinity>(), rg,
              iteration == 0 ? 0.0 : alpha_z_, iteration == 0 ? 0.0 : alpha_);
}

void InteriorPoint::finish(InteriorPointResult* r) const {
  r->objective = f_;
  r->z = z_;
  for (int k = 0; k < layout_.free; ++k) r->z[layout_.z_of_v[k]] = v_[k];
  r->z_lower = VectorXd::Zero(layout_.n);
  r->z_upper = VectorXd::Zero(layout_.n);
  for (int k = 0; k < layout_.free; ++k) {
    r->z_lower[layout_.z_of_v[k]] = zl_[k];
    r->z_upper[layout_.z_of_v[k]] = zu_[k];
  }
  r->lambda = y_;
  r->callback_seconds = callback_seconds_;
  r->kkt_seconds = kkt_seconds_;
}

InteriorPointResult InteriorPoint::solve(const VectorXd& start) {
  InteriorPointResult r;
  mu_ = o_.warm_start ? o_.warm_start->mu : kColdStartMu;
  tau_ = std::max(kTauMin, 1.0 - mu_);
  if (!start_at(start)) {
    finish(&r);
    return r;
  }
  for (r.iterations = 0;; ++r.iterations) {
    evaluate_derivatives();
    if (r.iterations == 0 && !o_.warm_start) least_squares_multipliers();
    const Errors e = errors(0.0);
    if (o_.verbose) log_iteration(r.iterations, e);
    if (e.scaled <= o_.tolerance && e.dual <= kDualTolerance && e.complementarity <= kComplementarityTolerance &&
        mu_ <= kBarrierTolFactor * kMuMin && constraint_violation() <= o_.constraint_tolerance) {
      r.status = InteriorPointStatus::kConverged;
      break;
    }
    if (r.iterations == o_.max_iterations) {
      r.status = InteriorPointStatus::kIterationLimit;
      break;
    }
    update_barrier();
    if (!factorize()) {
      r.status = InteriorPointStatus::kSingular;
      break;
    }
    direction(c_);
    if (!line_search()) {
      r.status = InteriorPointStatus::kLineSearchFailed;
      break;
    }
    accept_step();
  }
  finish(&r);
  if (o_.verbose) std::printf("interior point: %s after %d iterations, objective %.12e\n", to_string(r.status), r.iterations, f_);
  return r;
}

InteriorPointResult solve_interior_point(const CollocationNlp& nlp, const Eigen::VectorXd& start,
                                         const InteriorPointOptions& options,
                                         kkt::LdlAnalyses* analyses) {
  kkt::LdlAnalyses own;  // for this solve only
  std::unique_ptr<InteriorPoint> solver;
  try {
    solver = std::make_unique<InteriorPoint>(nlp, options, analyses != nullptr ? *analyses : own);
  } catch (const KktAnalysisError&) {  // no order for the KKT pattern: Ipopt's problem
    InteriorPointResult r;
    r.status = InteriorPointStatus::kSingular;
    return r;
  }
  return solver->solve(start);
}

}  // namespace unthrottled::planner_detail
