// The interior point's step (interior_point_solver_detail.h): the primal-dual system
// factorized with the smallest regularization that gives its inertia, the Newton direction
// and the bound multipliers' steps, the filter line search with second-order corrections,
// and the safeguards of an accepted step.
#include <algorithm>
#include <cmath>
#include <limits>

#include "unthrottled/planner/interior_point_solver_detail.h"

namespace unthrottled::planner_detail {
namespace {

constexpr double kKappaSigma = 1e10;  // bound multipliers within [mu/(k s), k mu/s]
// Filter line search (Ipopt's defaults).
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kSTheta = 1.1, kSPhi = 2.3, kEtaPhi = 1e-8;
constexpr double kGammaAlpha = 0.05;
constexpr int kMaxSoc = 4;
constexpr double kKappaSoc = 0.99;
// Inertia correction: delta_w starts at the first_hessian_perturbation Ipopt gets with ldl.
// Where Ipopt, after a decreased delta_w (last / 3) gave the wrong inertia, grows that one by
// 8, this tries the last delta_w again first (it gave the right inertia on the previous
// matrix) and grows from there: fewer iterations and more draws converged
// (planner_robustness; docs/results.md).
constexpr double kFirstDeltaW = kFirstHessianPerturbation, kMinDeltaW = 1e-20, kMaxDeltaW = 1e20;
constexpr double kDeltaWFirstIncrease = 100.0, kDeltaWIncrease = 8.0, kDeltaWDecrease = 1.0 / 3.0;
// The smallest distance of v to a bound, relative to max(1, |v|): 16 times the resolution of
// a double.
constexpr double kSlackFloor = 16.0 * std::numeric_limits<double>::epsilon();

}  // namespace

using Eigen::VectorXd;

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
  // moves out to kSlackFloor max(1, |v|) from v (as Ipopt's slack_move keeps slacks
  // positive). Then Ipopt's kappa_sigma safeguard on the bound multipliers.
  bool moved = false;
  for (int k = 0; k < layout_.vars; ++k) {
    const double floor = kSlackFloor * std::max(1.0, std::abs(v_[k]));
    if (layout_.has_lower[k]) {
      if (v_[k] - layout_.lower[k] < floor) {
        layout_.lower[k] = v_[k] - floor;
        moved = true;
      }
      const double s = v_[k] - layout_.lower[k];
      zl_[k] = std::clamp(zl_[k], mu_ / (kKappaSigma * s), kKappaSigma * mu_ / s);
    }
    if (layout_.has_upper[k]) {
      if (layout_.upper[k] - v_[k] < floor) {
        layout_.upper[k] = v_[k] + floor;
        moved = true;
      }
      const double s = layout_.upper[k] - v_[k];
      zu_[k] = std::clamp(zu_[k], mu_ / (kKappaSigma * s), kKappaSigma * mu_ / s);
    }
  }
  if (moved) log_sum_ = bound_log_sum(v_);
}

}  // namespace unthrottled::planner_detail
