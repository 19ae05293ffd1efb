// The planner's own interior point (interior_point_detail.h). Variables v = [free z; one
// slack per inequality row], constraints c(v) = [g_E(z) - g_E; g_I(z) - s], bounds l <= v <= u.
// Each iteration solves the primal-dual system
//   [W + Sigma + delta_w I   J^T      ] [dv]     [grad f + J^T y - mu/(v - l) + mu/(u - v)]
//   [J                      -delta_c I] [dy] = - [c                                      ]
// with Sigma = z_l/(v - l) + z_u/(u - v), and recovers the bound multipliers' steps from dv.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "unthrottled/planner/interior_point_detail.h"
#include "unthrottled/planner/interior_point_kkt_detail.h"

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

using Eigen::VectorXd;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The start's distance to the bounds (bound_push = bound_frac; Ipopt's default is 1e-2). A
// tenth of the range or 0.1 max(1, |bound|): the LQR guesses of the paper landing put the
// rate rows' slacks within 7e-4 of their bounds, and the first iterations' steps stop at
// the boundary (alpha 0.01 - 0.2). Measured (interior point, bench_planner iterations, 1e-2
// -> 0.1): paper HS60 34 -> 26, HS200 41 -> 33, PSOPT min-effort 52 -> 52; 1000 random
// min-time draws (seed 1): converged 834 -> 838, iterations p95 133 -> 119, objectives lower
// in 226 draws and higher in 165; 92 reachable min-effort draws: converged 26 -> 25.
constexpr double kBoundPush = 0.1;
constexpr double kBarrierTolFactor = 10.0;  // kappa_epsilon
// The barrier parameter falls to kMuMin (nlp_settings_detail.h), and a solve ends only with
// mu within kBarrierTolFactor of it: Ipopt's monotone floor min(tol, 1e-4) / 11 left the PSOPT problem
// (tol 1e-6) 7.9e-6 above its optimum in the objective; down to 1e-11 it ends 8.3e-10 above,
// in 50 iterations instead of 49 (paper HS60 and HS200: 31 and 44 either way).
constexpr double kMuSuperlinear = 1.5;      // theta_mu
constexpr double kTauMin = 0.99;
constexpr double kKappaSigma = 1e10;        // bound multipliers within [mu/(k s), k mu/s]
constexpr double kDualTolerance = 1.0, kComplementarityTolerance = 1e-4;  // Ipopt's defaults
constexpr double kScalingMax = 100.0;       // s_max of the scaled optimality error
// Filter line search (Ipopt's defaults).
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kSTheta = 1.1, kSPhi = 2.3, kEtaPhi = 1e-8;
constexpr double kGammaAlpha = 0.05;
constexpr int kMaxSoc = 4;
constexpr double kKappaSoc = 0.99;
// Inertia correction: delta_w starts at the first_hessian_perturbation Ipopt gets with ldl.
// Where Ipopt, after a decreased delta_w (last / 3) gave the wrong inertia, grows that one by
// 8, this tries the last delta_w again first (it gave the right inertia on the previous
// matrix) and grows from there. Measured over the robustness campaign's first 300 min-time
// draws (277 reachable, seed 1): iterations p50 51 -> 42, p95 129 -> 101, solve p50 17.9 ->
// 14.9 ms, converged 257 -> 261; min-effort, 92 reachable of the first 105: converged 24 ->
// 26, iterations p50 132 -> 95.
constexpr double kFirstDeltaW = kFirstHessianPerturbation, kMinDeltaW = 1e-20, kMaxDeltaW = 1e20;
constexpr double kDeltaWFirstIncrease = 100.0, kDeltaWIncrease = 8.0, kDeltaWDecrease = 1.0 / 3.0;
constexpr double kDeltaC = 1e-8, kDeltaCExponent = 0.25;
// The smallest distance of v to a bound, relative to max(1, |v|): 16 times the resolution of
// a double.
constexpr double kSlackFloor = 16.0 * std::numeric_limits<double>::epsilon();

// The optimality errors of an iterate at a barrier parameter (Ipopt's E_mu, scaled, and its
// unscaled parts).
struct Errors {
  double scaled = 0.0, dual = 0.0, primal = 0.0, complementarity = 0.0;
};

class InteriorPoint {
 public:
  InteriorPoint(const CollocationNlp& nlp, const InteriorPointOptions& options)
      : nlp_(nlp), o_(options), layout_(nlp), kkt_(nlp, layout_) {}

  InteriorPointResult solve(const VectorXd& start);

 private:
  bool start_at(const VectorXd& start);
  void least_squares_multipliers();
  bool evaluate(const VectorXd& v, double* f, VectorXd* c);
  void evaluate_derivatives();
  void update_jacobian_times_y();
  Errors errors(double mu) const;
  double constraint_violation() const;
  void update_barrier();
  bool factorize();
  void direction(const VectorXd& c);
  double max_step(double* alpha_z) const;
  bool acceptable(double alpha, double theta, double phi, double slope);
  bool line_search();
  void accept_step();
  double bound_log_sum(const VectorXd& v) const;
  void finish(InteriorPointResult* r) const;
  void log_iteration(int iteration, const Errors& e) const;

  const CollocationNlp& nlp_;
  InteriorPointOptions o_;
  InteriorPointLayout layout_;
  InteriorPointKkt kkt_;
  PointValues points_;
  VectorXd z_, zt_;                     // full iterate (the accepted one, a trial one)
  VectorXd v_, y_, zl_, zu_, c_;        // iterate, multipliers, constraint residuals
  VectorXd grad_, jty_, sl_, su_;       // objective gradient, J^T y, distances to the bounds
  VectorXd dv_, dy_, dzl_, dzu_, trial_v_, trial_c_;
  std::vector<double> jacobian_, hessian_, g_;
  double f_ = 0.0, trial_f_ = 0.0, mu_ = kColdStartMu, tau_ = kTauMin;
  double log_sum_ = 0.0, trial_log_sum_ = 0.0;  // bound_log_sum() of v and of the trial point
  double delta_w_last_ = 0.0, alpha_ = 0.0, alpha_z_ = 0.0, theta_max_ = 0.0, theta_min_ = 0.0;
  bool jacobian_degenerate_ = false;
  std::vector<std::pair<double, double>> filter_;
  double callback_seconds_ = 0.0, kkt_seconds_ = 0.0;
};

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
  for (int k = 0; k < nv; ++k) {
    const double l = layout_.lower[k], u = layout_.upper[k];
    const double pl = kBoundPush * std::max(1.0, std::abs(l)), pu = kBoundPush * std::max(1.0, std::abs(u));
    if (layout_.has_lower[k] && layout_.has_upper[k]) {
      v_[k] = std::clamp(v_[k], l + std::min(pl, kBoundPush * (u - l)), u - std::min(pu, kBoundPush * (u - l)));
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

// Factorizes with the smallest delta_w (and delta_c) that give the inertia (vars, m).
bool InteriorPoint::factorize() {
  const Clock::time_point h = Clock::now();
  hessian_.resize(nlp_.hessian_nonzeros());
  nlp_.hessian_values(z_.data(), 1.0, y_.data(), hessian_.data(), &points_);
  callback_seconds_ += seconds_since(h);
  const Clock::time_point t = Clock::now();
  VectorXd sigma(layout_.vars);
  for (int k = 0; k < layout_.vars; ++k)
    sigma[k] = (layout_.has_lower[k] ? zl_[k] / sl_[k] : 0.0) + (layout_.has_upper[k] ? zu_[k] / su_[k] : 0.0);
  double delta_w = delta_w_last_ > 0.0 ? std::max(kMinDeltaW, kDeltaWDecrease * delta_w_last_) : 0.0;
  double delta_c = jacobian_degenerate_ ? kDeltaC * std::pow(mu_, kDeltaCExponent) : 0.0;
  bool ok = false;
  for (bool first = true; delta_w <= kMaxDeltaW; first = false) {
    const kkt::FactorStatus status = kkt_.factorize(hessian_, jacobian_, sigma, delta_w, delta_c);
    if (status.ok && status.negative_pivots == layout_.m) {
      delta_w_last_ = delta_w;
      ok = true;
      break;
    }
    if (!status.ok && delta_c == 0.0) {  // singular: regularize the constraints, from now on
      jacobian_degenerate_ = true;
      delta_c = kDeltaC * std::pow(mu_, kDeltaCExponent);
      continue;
    }
    if (delta_w == 0.0) delta_w = delta_w_last_ == 0.0 ? kFirstDeltaW : std::max(kMinDeltaW, kDeltaWDecrease * delta_w_last_);
    else if (first && status.ok) delta_w = delta_w_last_;  // the decrease went too far: the last one
    else delta_w *= delta_w_last_ == 0.0 ? kDeltaWFirstIncrease : kDeltaWIncrease;
  }
  kkt_seconds_ += seconds_since(t);
  return ok;
}

// The Newton step of the barrier problem at mu for the constraint residuals `c` (c(v) for
// the step, the accumulated residuals for a second-order correction), with the bound
// multipliers' steps.
void InteriorPoint::direction(const VectorXd& c) {
  const Clock::time_point t = Clock::now();
  const int nv = layout_.vars;
  VectorXd rhs(nv + layout_.m);
  for (int k = 0; k < nv; ++k) {
    double r = grad_[k] + jty_[k];
    if (layout_.has_lower[k]) r -= mu_ / sl_[k];
    if (layout_.has_upper[k]) r += mu_ / su_[k];
    rhs[k] = -r;
  }
  rhs.tail(layout_.m) = -c;
  kkt_.solve(&rhs);
  dv_ = rhs.head(nv);
  dy_ = rhs.tail(layout_.m);
  dzl_ = VectorXd::Zero(nv);
  dzu_ = VectorXd::Zero(nv);
  for (int k = 0; k < nv; ++k) {
    if (layout_.has_lower[k]) dzl_[k] = mu_ / sl_[k] - zl_[k] - zl_[k] / sl_[k] * dv_[k];
    if (layout_.has_upper[k]) dzu_[k] = mu_ / su_[k] - zu_[k] + zu_[k] / su_[k] * dv_[k];
  }
  kkt_seconds_ += seconds_since(t);
}

// sum log(v - l) + sum log(u - v) over the finite bounds: the barrier objective is
// f - mu times this, kept per point so that a new mu needs no logarithms.
double InteriorPoint::bound_log_sum(const VectorXd& v) const {
  double sum = 0.0;
  for (int k = 0; k < layout_.vars; ++k) {
    if (layout_.has_lower[k]) sum += std::log(v[k] - layout_.lower[k]);
    if (layout_.has_upper[k]) sum += std::log(layout_.upper[k] - v[k]);
  }
  return sum;
}

// The fraction-to-the-boundary step sizes of the current direction (primal; bound multipliers).
double InteriorPoint::max_step(double* alpha_z) const {
  double alpha = 1.0;
  *alpha_z = 1.0;
  for (int k = 0; k < layout_.vars; ++k) {
    if (layout_.has_lower[k] && dv_[k] < 0) alpha = std::min(alpha, -tau_ * sl_[k] / dv_[k]);
    if (layout_.has_upper[k] && dv_[k] > 0) alpha = std::min(alpha, tau_ * su_[k] / dv_[k]);
    if (layout_.has_lower[k] && dzl_[k] < 0) *alpha_z = std::min(*alpha_z, -tau_ * zl_[k] / dzl_[k]);
    if (layout_.has_upper[k] && dzu_[k] < 0) *alpha_z = std::min(*alpha_z, -tau_ * zu_[k] / dzu_[k]);
  }
  return alpha;
}

// Evaluates the trial point v + alpha dv and applies the filter's tests (Ipopt's: the
// switching condition, then Armijo on the barrier objective or sufficient progress in theta
// or phi against the current point, theta = ||c||_1); augments the filter on acceptance
// unless the step was an f-type (Armijo) one.
bool InteriorPoint::acceptable(double alpha, double theta, double phi, double slope) {
  trial_v_ = v_ + alpha * dv_;
  if (!evaluate(trial_v_, &trial_f_, &trial_c_)) return false;
  const double theta_t = trial_c_.lpNorm<1>();
  if (theta_t > theta_max_) return false;
  trial_log_sum_ = bound_log_sum(trial_v_);
  const double phi_t = trial_f_ - mu_ * trial_log_sum_;
  const bool in_filter = std::any_of(filter_.begin(), filter_.end(), [&](const auto& entry) {
    return theta_t >= entry.first && phi_t >= entry.second;
  });
  if (in_filter) return false;
  const bool f_type = slope < 0 && theta <= theta_min_ && alpha * std::pow(-slope, kSPhi) > std::pow(theta, kSTheta);
  const bool accepted = f_type ? phi_t <= phi + kEtaPhi * alpha * slope
                               : theta_t <= (1 - kGammaTheta) * theta || phi_t <= phi - kGammaPhi * theta;
  if (accepted && !f_type) filter_.emplace_back((1 - kGammaTheta) * theta, phi - kGammaPhi * theta);
  return accepted;
}

// Ipopt's filter line search from the fraction-to-the-boundary step, halving, with up to
// kMaxSoc second-order corrections of a rejected full step that raised theta (the step for
// the residuals alpha c(v) + c(v + alpha dv), accumulated while theta falls by kKappaSoc).
// Leaves the accepted step in dv_ (and the multipliers' steps), its sizes in alpha_,
// alpha_z_; false if no step is acceptable.
bool InteriorPoint::line_search() {
  const int nv = layout_.vars;
  const double theta = c_.lpNorm<1>(), phi = f_ - mu_ * log_sum_;
  double slope = grad_.dot(dv_);  // of the barrier objective along dv
  for (int k = 0; k < nv; ++k) {
    if (layout_.has_lower[k]) slope -= mu_ / sl_[k] * dv_[k];
    if (layout_.has_upper[k]) slope += mu_ / su_[k] * dv_[k];
  }
  double alpha_min = kGammaTheta;
  if (slope < 0) {
    alpha_min = std::min(alpha_min, kGammaPhi * theta / -slope);
    if (theta <= theta_min_) alpha_min = std::min(alpha_min, std::pow(theta, kSTheta) / std::pow(-slope, kSPhi));
  }
  alpha_min *= kGammaAlpha;
  const double alpha_max = max_step(&alpha_z_);
  if (acceptable(alpha_max, theta, phi, slope)) {
    alpha_ = alpha_max;
    return true;
  }
  if (trial_c_.allFinite() && trial_c_.lpNorm<1>() >= theta) {
    const VectorXd dv = dv_, dy = dy_, dzl = dzl_, dzu = dzu_;
    const double alpha_z = alpha_z_;
    VectorXd c_soc = alpha_max * c_ + trial_c_;
    double theta_previous = theta;
    for (int p = 0; p < kMaxSoc; ++p) {
      direction(c_soc);
      const double alpha_soc = max_step(&alpha_z_);
      if (acceptable(alpha_soc, theta, phi, slope)) {
        alpha_ = alpha_soc;
        return true;
      }
      const double theta_soc = trial_c_.lpNorm<1>();
      if (!trial_c_.allFinite() || theta_soc > kKappaSoc * theta_previous) break;
      theta_previous = theta_soc;
      c_soc = alpha_soc * c_soc + trial_c_;
    }
    dv_ = dv;
    dy_ = dy;
    dzl_ = dzl;
    dzu_ = dzu;
    alpha_z_ = alpha_z;
  }
  for (alpha_ = 0.5 * alpha_max; alpha_ >= alpha_min; alpha_ *= 0.5) {
    if (acceptable(alpha_, theta, phi, slope)) return true;
  }
  return false;
}

void InteriorPoint::accept_step() {
  v_.swap(trial_v_);
  c_.swap(trial_c_);
  f_ = trial_f_;
  log_sum_ = trial_log_sum_;
  y_ += alpha_ * dy_;
  zl_ += alpha_z_ * dzl_;
  zu_ += alpha_z_ * dzu_;
  // The fraction to the boundary lets a step end within (1 - tau) s of a bound, below the
  // resolution of v once mu < eps, so that v - l or u - v may round to zero: such a bound
  // moves out to kSlackFloor max(1, |v|) from v (as Ipopt's slack_move keeps slacks positive).
  bool moved = false;
  for (int k = 0; k < layout_.vars; ++k) {
    const double floor = kSlackFloor * std::max(1.0, std::abs(v_[k]));
    if (layout_.has_lower[k] && v_[k] - layout_.lower[k] < floor) {
      layout_.lower[k] = v_[k] - floor;
      moved = true;
    }
    if (layout_.has_upper[k] && layout_.upper[k] - v_[k] < floor) {
      layout_.upper[k] = v_[k] + floor;
      moved = true;
    }
  }
  if (moved) log_sum_ = bound_log_sum(v_);
  for (int k = 0; k < layout_.vars; ++k) {  // Ipopt's kappa_sigma safeguard
    if (layout_.has_lower[k]) {
      const double s = v_[k] - layout_.lower[k];
      zl_[k] = std::clamp(zl_[k], mu_ / (kKappaSigma * s), kKappaSigma * mu_ / s);
    }
    if (layout_.has_upper[k]) {
      const double s = layout_.upper[k] - v_[k];
      zu_[k] = std::clamp(zu_[k], mu_ / (kKappaSigma * s), kKappaSigma * mu_ / s);
    }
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
  mu_ = kColdStartMu;
  tau_ = std::max(kTauMin, 1.0 - mu_);
  if (!start_at(start)) {
    finish(&r);
    return r;
  }
  for (r.iterations = 0;; ++r.iterations) {
    evaluate_derivatives();
    if (r.iterations == 0) least_squares_multipliers();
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

}  // namespace

InteriorPointResult solve_interior_point(const CollocationNlp& nlp, const Eigen::VectorXd& start,
                                         const InteriorPointOptions& options) {
  std::unique_ptr<InteriorPoint> solver;
  try {
    solver = std::make_unique<InteriorPoint>(nlp, options);
  } catch (const KktAnalysisError&) {  // no order for the KKT pattern: Ipopt's problem
    InteriorPointResult r;
    r.status = InteriorPointStatus::kSingular;
    return r;
  }
  return solver->solve(start);
}

}  // namespace unthrottled::planner_detail
