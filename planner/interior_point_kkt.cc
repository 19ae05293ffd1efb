// The interior point's variables and KKT system (interior_point_kkt_detail.h).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/interior_point_kkt_detail.h"
#include "unthrottled/planner/nlp_settings_detail.h"

namespace unthrottled::planner_detail {

namespace {
constexpr double kInfinity = 1e19;  // Ipopt's nlp_lower/upper_bound_inf
}  // namespace

InteriorPointLayout::InteriorPointLayout(const CollocationNlp& nlp) : n(nlp.variables()), m(nlp.constraints()) {
  nlp.variable_bounds(&z_lower, &z_upper);
  nlp.constraint_bounds(&g_lower, &g_upper);
  v_of_z.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    if (z_lower[i] == z_upper[i]) continue;  // fixed: a parameter, as Ipopt's make_parameter
    v_of_z[i] = static_cast<int>(z_of_v.size());
    z_of_v.push_back(i);
  }
  free = static_cast<int>(z_of_v.size());
  slack_of_row.assign(m, -1);
  for (int r = 0; r < m; ++r) {
    if (g_lower[r] == g_upper[r]) continue;
    slack_of_row[r] = static_cast<int>(row_of_slack.size());
    row_of_slack.push_back(r);
  }
  vars = free + static_cast<int>(row_of_slack.size());
  lower.resize(vars);
  upper.resize(vars);
  has_lower.resize(vars);
  has_upper.resize(vars);
  for (int k = 0; k < vars; ++k) {
    const bool slack = k >= free;
    lower[k] = slack ? g_lower[row_of_slack[k - free]] : z_lower[z_of_v[k]];
    upper[k] = slack ? g_upper[row_of_slack[k - free]] : z_upper[z_of_v[k]];
    has_lower[k] = lower[k] > -kInfinity;
    has_upper[k] = upper[k] < kInfinity;
    if (has_lower[k]) lower[k] -= kBoundRelaxFactor * std::max(1.0, std::abs(lower[k]));
    if (has_upper[k]) upper[k] += kBoundRelaxFactor * std::max(1.0, std::abs(upper[k]));
    bounds += has_lower[k] + has_upper[k];
  }
}

InteriorPointKkt::InteriorPointKkt(const CollocationNlp& nlp, const InteriorPointLayout& layout,
                                   kkt::LdlAnalyses& analyses)
    : nv_(layout.vars), m_(layout.m), size_(layout.vars + layout.m) {
  jacobian_rows_.resize(nlp.jacobian_nonzeros());
  std::vector<int> jacobian_cols(nlp.jacobian_nonzeros());
  nlp.jacobian_structure(jacobian_rows_.data(), jacobian_cols.data());
  std::vector<int> hessian_rows(nlp.hessian_nonzeros()), hessian_cols(nlp.hessian_nonzeros());
  nlp.hessian_structure(hessian_rows.data(), hessian_cols.data());
  std::vector<int> irn, jcn;  // 1-based triplets, lower triangle
  const auto add = [&](int row, int col) {
    irn.push_back(row + 1);
    jcn.push_back(col + 1);
    return static_cast<int>(irn.size()) - 1;
  };
  hessian_slot_.assign(hessian_rows.size(), -1);
  for (std::size_t t = 0; t < hessian_rows.size(); ++t) {
    const int a = layout.v_of_z[hessian_rows[t]], b = layout.v_of_z[hessian_cols[t]];
    if (a >= 0 && b >= 0) hessian_slot_[t] = add(std::max(a, b), std::min(a, b));
  }
  jacobian_slot_.assign(jacobian_rows_.size(), -1);
  jacobian_v_.assign(jacobian_rows_.size(), -1);
  for (std::size_t t = 0; t < jacobian_rows_.size(); ++t) {
    jacobian_v_[t] = layout.v_of_z[jacobian_cols[t]];
    if (jacobian_v_[t] >= 0) jacobian_slot_[t] = add(nv_ + jacobian_rows_[t], jacobian_v_[t]);
  }
  slack_first_ = static_cast<int>(irn.size());
  for (int k = layout.free; k < nv_; ++k) add(nv_ + layout.row_of_slack[k - layout.free], k);
  diagonal_first_ = static_cast<int>(irn.size());
  for (int k = 0; k < size_; ++k) add(k, k);
  values_.assign(irn.size(), 0.0);
  std::fill(values_.begin() + slack_first_, values_.begin() + diagonal_first_, -1.0);  // the slacks' -1
  try {
    analysis_ = analyses.analysis(size_, static_cast<int>(irn.size()), irn.data(), jcn.data());
  } catch (const std::runtime_error&) {
    throw KktAnalysisError("interior point: AMD ordering failed");
  }
  lx_.resize(analysis_->symbolic.factor_nonzeros());
  d_.resize(size_);
  work_.resize(size_);
}

kkt::FactorStatus InteriorPointKkt::factorize(const std::vector<double>& hessian, const std::vector<double>& jacobian,
                                              const Eigen::VectorXd& sigma, double delta_w, double delta_c) {
  for (std::size_t t = 0; t < hessian_slot_.size(); ++t)
    if (hessian_slot_[t] >= 0) values_[hessian_slot_[t]] = hessian[t];
  for (std::size_t t = 0; t < jacobian_slot_.size(); ++t)
    if (jacobian_slot_[t] >= 0) values_[jacobian_slot_[t]] = jacobian[t];
  for (int k = 0; k < nv_; ++k) values_[diagonal_first_ + k] = sigma[k] + delta_w;
  for (int r = 0; r < m_; ++r) values_[diagonal_first_ + nv_ + r] = -delta_c;
  return analysis_->schedule.factorize(values_.data(), lx_.data(), d_.data(), &y_, &upper_);
}

void InteriorPointKkt::solve(Eigen::VectorXd* rhs) {
  kkt::solve(size_, analysis_->perm.data(), analysis_->symbolic.lp.data(), analysis_->schedule.row_indices().data(),
             lx_.data(), d_.data(), rhs->data(), work_.data());
}

}  // namespace unthrottled::planner_detail
