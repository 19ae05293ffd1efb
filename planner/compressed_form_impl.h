// The compressed Hermite-Simpson form's members (compressed_transcription.h), for the
// explicit instantiations next to each model's CompressionModel (compressed_transcription.cc,
// spatial_compressed.cc): layout, values, bounds, the conversions from and to the plan
// layout, and the exact Jacobian and Hessian by the chain rule through the separated iterate
// z(y), the sparse products J_s D and D^T H_s D kept as schedules of multiply-adds built
// once from the separated form's patterns.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "unthrottled/planner/compressed_transcription.h"

namespace unthrottled {

template <class Separated>
void CompressedForm<Separated>::construct(CompressedScheduleCache* schedules) {
  separated_of_.resize(variables());
  for (int k = 0; k <= segments_; ++k) {
    for (int i = 0; i < kPointStride; ++i) separated_of_[node_index(k) + i] = kPointStride * 2 * k + i;
    if (k < segments_)
      for (int i = 0; i < kInputs; ++i)
        separated_of_[midpoint_input_index(k) + i] = kPointStride * (2 * k + 1) + kState + i;
  }
  separated_of_[tf_index()] = separated_.tf_index();
  for (int c = 0; c < kState; ++c) dynamics_pattern_.push_back(Model::dynamics_columns(separated_, c));

  compressed_row_of_.assign(separated_.constraints(), -1);
  for (int r = 0; r < separated_.constraints(); ++r) {
    const bool hermite = r < separated_.defect_rows() && r % (2 * kState) >= kState;
    if (hermite) continue;
    compressed_row_of_[r] = static_cast<int>(kept_rows_.size());
    kept_rows_.push_back(r);
  }
  // The separated form's finite bounds on midpoint states become rows.
  Eigen::VectorXd lower, upper;
  separated_.variable_bounds(&lower, &upper);
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kState; ++c) {
      const int s = midpoint_state_index(k, c);
      if (lower[s] > -Separated::kInfinity || upper[s] < Separated::kInfinity)
        midpoint_bounds_.push_back({k, c, lower[s], upper[s]});
    }
  auto build = [this] {
    auto built = std::make_shared<Schedules>();
    build_chain_structure(*built);
    build_jacobian_schedule(*built);
    build_hessian_schedule(*built);
    return std::shared_ptr<const Schedules>(std::move(built));
  };
  schedules_ = schedules ? schedules->find_or_build(schedule_key(), build) : build();
}

template <class Separated>
void CompressedForm<Separated>::expand(const double* y, std::vector<double>* z, std::vector<double>* chain,
                                       PointValues* points) const {
  const Schedules& sch = *schedules_;
  const double tf = y[tf_index()];
  const double h = tf / segments_;
  PointValues own;
  const bool wanted = points != nullptr;
  if (!points) points = &own;
  std::vector<double> f;  // f at the nodes, kState per node
  Model::begin_points(separated_, y, kSegmentStride, chain != nullptr, points, &f);
  z->resize(separated_.variables());
  for (int i = 0; i < variables(); ++i) (*z)[separated_of_[i]] = y[i];
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kState; ++c)
      (*z)[midpoint_state_index(k, c)] = 0.5 * (y[node_index(k) + c] + y[node_index(k + 1) + c]) +
                                         h / 8.0 * (f[kState * k + c] - f[kState * (k + 1) + c]);
  if (wanted) Model::finish_points(separated_, *z, chain != nullptr, points);
  if (!chain) return;
  *chain = sch.chain_constant;
  // d x_m / d[x_a, u_a] = I/2 + h/8 df_a, d/d[x_b, u_b] = I/2 - h/8 df_b, d/dtf = (f_a - f_b)/(8N).
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kState; ++c) {
      int e = sch.chain_begin[midpoint_state_index(k, c)];
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const int point = 2 * (k + side);
        for (int j : sch.dynamics_columns[c])
          (*chain)[e++] = (j == c ? 0.5 : 0.0) + sign * (h / 8.0) * Model::node_jacobian(separated_, *points, point, c, j);
      }
      (*chain)[e] = (f[kState * k + c] - f[kState * (k + 1) + c]) / (8.0 * segments_);
    }
}

template <class Separated>
std::vector<double> CompressedForm<Separated>::separated_point(const double* y) const {
  std::vector<double> z;
  expand(y, &z, nullptr);
  return z;
}

template <class Separated>
Eigen::VectorXd CompressedForm<Separated>::compressed_point(const Eigen::VectorXd& z) const {
  Eigen::VectorXd y(variables());
  for (int i = 0; i < variables(); ++i) y[i] = z[separated_of_[i]];
  return y;
}

template <class Separated>
void CompressedForm<Separated>::variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  Eigen::VectorXd zl, zu;
  separated_.variable_bounds(&zl, &zu);
  *lower = compressed_point(zl);
  *upper = compressed_point(zu);
}

template <class Separated>
void CompressedForm<Separated>::constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  Eigen::VectorXd gl, gu;
  separated_.constraint_bounds(&gl, &gu);
  lower->resize(constraints());
  upper->resize(constraints());
  const int kept = static_cast<int>(kept_rows_.size());
  for (int r = 0; r < kept; ++r) (*lower)[r] = gl[kept_rows_[r]], (*upper)[r] = gu[kept_rows_[r]];
  for (int b = 0; b < midpoint_rows(); ++b)
    (*lower)[kept + b] = midpoint_bounds_[b].lower, (*upper)[kept + b] = midpoint_bounds_[b].upper;
}

template <class Separated>
double CompressedForm<Separated>::objective(const double* y) const {
  return separated_.objective(separated_point(y).data());
}

template <class Separated>
void CompressedForm<Separated>::objective_gradient(const double* y, double* gradient,
                                                   const PointValues* points) const {
  const Schedules& sch = *schedules_;
  PointValues own;
  points = &with_jacobian(y, points, &own);
  const std::vector<double>& z = points->separated_z;
  std::vector<double> gs(z.size());
  separated_.objective_gradient(z.data(), gs.data());
  std::fill(gradient, gradient + variables(), 0.0);
  for (std::size_t s = 0; s < gs.size(); ++s)
    for (int e = sch.chain_begin[s]; e < sch.chain_begin[s + 1]; ++e)
      gradient[sch.chain_columns[e]] += gs[s] * points->chain[e];
}

template <class Separated>
const PointValues& CompressedForm<Separated>::with_jacobian(const double* y, const PointValues* points,
                                                            PointValues* own) const {
  if (points && !points->separated_jacobian.empty()) return *points;
  evaluate_points(y, true, own);
  return *own;
}

template <class Separated>
void CompressedForm<Separated>::evaluate_points(const double* y, bool jacobian, PointValues* points) const {
  const Schedules& sch = *schedules_;
  expand(y, &points->separated_z, jacobian ? &points->chain : nullptr, points);
  if (!jacobian) {
    points->chain.clear();
    points->separated_jacobian.clear();
    return;
  }
  // One extra entry, 1: the factor of the midpoint rows' terms in the Jacobian schedule.
  points->separated_jacobian.resize(sch.separated_jacobian_nonzeros + 1);
  separated_.jacobian_values(points->separated_z.data(), points->separated_jacobian.data(), points);
  points->separated_jacobian.back() = 1.0;
}

template <class Separated>
void CompressedForm<Separated>::constraint_values(const double* y, double* g, const PointValues* points) const {
  PointValues own;
  if (!points) {
    evaluate_points(y, false, &own);
    points = &own;
  }
  const std::vector<double>& z = points->separated_z;
  std::vector<double> gs(separated_.constraints());
  separated_.constraint_values(z.data(), gs.data(), points);
  const int kept = static_cast<int>(kept_rows_.size());
  for (int r = 0; r < kept; ++r) g[r] = gs[kept_rows_[r]];
  for (int b = 0; b < midpoint_rows(); ++b)
    g[kept + b] = z[midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component)];
}

template <class Separated>
Eigen::VectorXd CompressedForm<Separated>::initial_point(const GuessTrajectory& guess) const {
  return compressed_point(separated_.initial_point(guess));
}

template <class Separated>
PlannedTrajectory CompressedForm<Separated>::trajectory(const double* y) const {
  return separated_.trajectory(separated_point(y).data());
}

template <class Separated>
double CompressedForm<Separated>::max_defect(const double* y) const {
  std::vector<double> g(constraints());
  constraint_values(y, g.data());
  double worst = 0.0;
  for (int r = 0; r < kState * segments_; ++r) worst = std::max(worst, std::abs(g[r]));
  return worst;
}

template <class Separated>
std::string CompressedForm<Separated>::variable_name(int index, const double* y) const {
  return separated_.variable_name(separated_of_[index], y ? separated_point(y).data() : nullptr);
}

template <class Separated>
std::string CompressedForm<Separated>::constraint_name(int row, const double* y) const {
  const int kept = static_cast<int>(kept_rows_.size());
  if (row < kept) return separated_.constraint_name(kept_rows_[row], y ? separated_point(y).data() : nullptr);
  const MidpointBound& b = midpoint_bounds_[row - kept];
  const double t = y ? y[tf_index()] * (b.segment + 0.5) / segments_ : 0.0;
  char at[48];
  std::snprintf(at, sizeof at, " at t = %.3f s", t);
  return std::string("bound on the midpoint state ") + Model::state_name(b.component) + at;
}

template <class Separated>
const GuessTrajectory& CompressedForm<Separated>::nlp_guess(const GuessTrajectory& guess,
                                                            GuessTrajectory* storage) const {
  *storage = guess;
  storage->z.resize(0);
  storage->z_lower.resize(0);
  storage->z_upper.resize(0);
  storage->lambda.resize(0);
  const int n = separated_.variables();
  if (guess.z.size() != n) return *storage;
  storage->z = compressed_point(guess.z);
  if (guess.z_lower.size() != n || guess.z_upper.size() != n || guess.lambda.size() != separated_.constraints())
    return *storage;
  storage->z_lower = compressed_point(guess.z_lower);
  storage->z_upper = compressed_point(guess.z_upper);
  storage->lambda.resize(constraints());
  const int kept = static_cast<int>(kept_rows_.size());
  for (int r = 0; r < kept; ++r) storage->lambda[r] = guess.lambda[kept_rows_[r]];
  // A bound's multipliers as a row's: lambda = z_U - z_L (Ipopt's sign convention).
  for (int b = 0; b < midpoint_rows(); ++b) {
    const int s = midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component);
    storage->lambda[kept + b] = guess.z_upper[s] - guess.z_lower[s];
  }
  return *storage;
}

template <class Separated>
void CompressedForm<Separated>::to_plan_layout(PlanResult* result) const {
  if (result->z.size() != variables()) return;
  PointValues points;
  evaluate_points(result->z.data(), true, &points);
  const bool duals = result->z_lower.size() == variables() && result->z_upper.size() == variables() &&
                     result->lambda.size() == constraints();
  if (duals) {
    // The separated form's multipliers at the same point: the same on the kept rows; on a
    // Hermite row -mu (its stationarity in x_m); on a midpoint bound z_L, z_U from the
    // row's multiplier.
    const std::vector<double> lambda = separated_multipliers(result->lambda.data(), 1.0, points);
    Eigen::VectorXd zl = Eigen::VectorXd::Zero(separated_.variables());
    Eigen::VectorXd zu = Eigen::VectorXd::Zero(separated_.variables());
    for (int i = 0; i < variables(); ++i) {
      zl[separated_of_[i]] = result->z_lower[i];
      zu[separated_of_[i]] = result->z_upper[i];
    }
    const int kept = static_cast<int>(kept_rows_.size());
    for (int b = 0; b < midpoint_rows(); ++b) {
      const int s = midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component);
      const double l = result->lambda[kept + b];
      zl[s] = std::max(-l, 0.0);
      zu[s] = std::max(l, 0.0);
    }
    result->lambda = Eigen::Map<const Eigen::VectorXd>(lambda.data(), lambda.size());
    result->z_lower = zl;
    result->z_upper = zu;
  } else {
    result->z_lower.resize(0);
    result->z_upper.resize(0);
    result->lambda.resize(0);
  }
  result->z = Eigen::Map<const Eigen::VectorXd>(points.separated_z.data(), points.separated_z.size());
}

// The derivative schedules.

template <class Separated>
std::vector<int> CompressedForm<Separated>::schedule_key() const {
  std::vector<int> key = {segments_, separated_.variables(), separated_.constraints(), separated_.defect_rows(),
                          midpoint_rows()};
  for (const MidpointBound& b : midpoint_bounds_) key.push_back(kState * b.segment + b.component);
  for (const std::vector<int>& columns : dynamics_pattern_)
    for (int j = 0; j < kPointStride; ++j)
      key.push_back(std::find(columns.begin(), columns.end(), j) != columns.end());
  key.push_back(separated_.jacobian_nonzeros());
  key.push_back(separated_.hessian_nonzeros());
  std::vector<int> rows(separated_.jacobian_nonzeros()), cols(separated_.jacobian_nonzeros());
  separated_.jacobian_structure(rows.data(), cols.data());
  key.insert(key.end(), rows.begin(), rows.end());
  key.insert(key.end(), cols.begin(), cols.end());
  rows.resize(separated_.hessian_nonzeros());
  cols.resize(separated_.hessian_nonzeros());
  separated_.hessian_structure(rows.data(), cols.data());
  key.insert(key.end(), rows.begin(), rows.end());
  key.insert(key.end(), cols.begin(), cols.end());
  return key;
}

template <class Separated>
void CompressedForm<Separated>::build_chain_structure(Schedules& sch) const {
  // The dynamics' Jacobian pattern at a generic point (no special zeros), and the diagonal.
  sch.dynamics_columns.assign(kState, {});
  for (int c = 0; c < kState; ++c) {
    const std::vector<int>& columns = dynamics_pattern_[c];
    for (int j = 0; j < kPointStride; ++j)
      if (j == c || std::find(columns.begin(), columns.end(), j) != columns.end())
        sch.dynamics_columns[c].push_back(j);
  }
  std::vector<int> compressed_of(separated_.variables(), -1);
  for (int i = 0; i < variables(); ++i) compressed_of[separated_of_[i]] = i;
  sch.chain_begin.assign(1, 0);
  sch.chain_columns.clear();
  sch.chain_constant.clear();
  for (int s = 0; s < separated_.variables(); ++s) {
    const int point = s / kPointStride, c = s % kPointStride;
    if (point % 2 == 1 && c < kState && s < separated_.tf_index()) {  // a midpoint state
      const int k = point / 2;
      for (int side = 0; side < 2; ++side)
        for (int j : sch.dynamics_columns[c]) {
          sch.chain_columns.push_back(node_index(k + side) + j);
          sch.chain_constant.push_back(0.0);
        }
      sch.chain_columns.push_back(tf_index());
      sch.chain_constant.push_back(0.0);
    } else {
      sch.chain_columns.push_back(compressed_of[s]);
      sch.chain_constant.push_back(1.0);
    }
    sch.chain_begin.push_back(static_cast<int>(sch.chain_columns.size()));
  }
}

template <class Separated>
void CompressedForm<Separated>::build_jacobian_schedule(Schedules& sch) const {
  using Key = std::pair<int, int>;
  sch.separated_jacobian_nonzeros = separated_.jacobian_nonzeros();
  std::vector<int> rs(sch.separated_jacobian_nonzeros), cs(sch.separated_jacobian_nonzeros);
  separated_.jacobian_structure(rs.data(), cs.data());
  std::vector<Key> keys;
  std::vector<Schedules::JacobianTerm> terms;  // target = index into keys until numbered
  auto add = [&](int row, int separated, int s_col) {
    for (int e = sch.chain_begin[s_col]; e < sch.chain_begin[s_col + 1]; ++e) {
      terms.push_back({static_cast<int>(keys.size()), separated, e});
      keys.push_back({row, sch.chain_columns[e]});
    }
  };
  sch.midpoint_terms.clear();
  for (int t = 0; t < sch.separated_jacobian_nonzeros; ++t) {
    const int row = compressed_row_of_[rs[t]];
    if (row < 0) continue;  // a Hermite row
    add(row, t, cs[t]);
    const int point = cs[t] / kPointStride, c = cs[t] % kPointStride;
    if (point % 2 == 1 && c < kState && cs[t] < separated_.tf_index())
      sch.midpoint_terms.push_back({t, row, kState * (point / 2) + c});
  }
  const int kept = static_cast<int>(kept_rows_.size());
  for (int b = 0; b < midpoint_rows(); ++b)  // the row is z_s itself: factor 1 (the extra slot)
    add(kept + b, sch.separated_jacobian_nonzeros,
        midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component));
  const std::vector<int> number = planner_detail::number_keys(keys, &sch.jacobian_rows, &sch.jacobian_cols);
  for (Schedules::JacobianTerm& term : terms) term.target = number[term.target];
  std::stable_sort(terms.begin(), terms.end(),
                   [](const Schedules::JacobianTerm& a, const Schedules::JacobianTerm& b) { return a.target < b.target; });
  sch.jacobian_terms = std::move(terms);
}

template <class Separated>
void CompressedForm<Separated>::build_hessian_schedule(Schedules& sch) const {
  using Key = std::pair<int, int>;
  const int nnz = separated_.hessian_nonzeros();
  std::vector<int> hr(nnz), hc(nnz);
  separated_.hessian_structure(hr.data(), hc.data());
  std::vector<Key> keys;
  std::vector<Schedules::HessianTerm> terms;
  // A lower entry (r, c) of H_s is H(r, c) = H(c, r): in D^T H_s D it adds
  // D(r, a) D(c, b) H to (a, b) and to (b, a), i.e. once to the lower entry of {a, b}, twice
  // if a == b; a diagonal entry (r, r) adds D(r, a) D(r, b) H to (a, b) for each a >= b.
  for (int t = 0; t < nnz; ++t) {
    const int r = hr[t], c = hc[t];
    for (int ea = sch.chain_begin[r]; ea < sch.chain_begin[r + 1]; ++ea)
      for (int eb = sch.chain_begin[c]; eb < sch.chain_begin[c + 1]; ++eb) {
        const int a = sch.chain_columns[ea], b = sch.chain_columns[eb];
        if (r == c && a < b) continue;
        const double factor = (r != c && a == b) ? 2.0 : 1.0;
        terms.push_back({static_cast<int>(keys.size()), t, ea, eb, factor});
        keys.push_back({std::max(a, b), std::min(a, b)});
      }
  }
  const std::vector<int> number = planner_detail::number_keys(keys, &sch.hessian_rows, &sch.hessian_cols);
  for (Schedules::HessianTerm& term : terms) term.target = number[term.target];
  std::stable_sort(terms.begin(), terms.end(),
                   [](const Schedules::HessianTerm& a, const Schedules::HessianTerm& b) { return a.target < b.target; });
  sch.hessian_terms = std::move(terms);
}

template <class Separated>
void CompressedForm<Separated>::jacobian_structure(int* rows, int* cols) const {
  std::copy(schedules_->jacobian_rows.begin(), schedules_->jacobian_rows.end(), rows);
  std::copy(schedules_->jacobian_cols.begin(), schedules_->jacobian_cols.end(), cols);
}

template <class Separated>
void CompressedForm<Separated>::jacobian_values(const double* y, double* values, const PointValues* points) const {
  PointValues own;
  points = &with_jacobian(y, points, &own);
  const double* js = points->separated_jacobian.data();
  const double* d = points->chain.data();
  std::fill(values, values + jacobian_nonzeros(), 0.0);
  for (const Schedules::JacobianTerm& t : schedules_->jacobian_terms) values[t.target] += js[t.separated] * d[t.chain];
}

template <class Separated>
std::vector<double> CompressedForm<Separated>::separated_multipliers(const double* lambda, double sigma,
                                                                    const PointValues& points) const {
  const Schedules& sch = *schedules_;
  std::vector<double> l(separated_.constraints(), 0.0);
  for (std::size_t r = 0; r < kept_rows_.size(); ++r) l[kept_rows_[r]] = lambda[r];
  // mu = dL/dx_m: sigma dJ/dx_m + J_s^T lambda on x_m + the midpoint rows' multipliers.
  const std::vector<double>& z = points.separated_z;
  std::vector<double> gradient(z.size());
  separated_.objective_gradient(z.data(), gradient.data());
  std::vector<double> mu(kState * segments_);
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kState; ++c) mu[kState * k + c] = sigma * gradient[midpoint_state_index(k, c)];
  for (const Schedules::MidpointTerm& t : sch.midpoint_terms)
    mu[t.slot] += points.separated_jacobian[t.separated] * lambda[t.row];
  const int kept = static_cast<int>(kept_rows_.size());
  for (int b = 0; b < midpoint_rows(); ++b)
    mu[kState * midpoint_bounds_[b].segment + midpoint_bounds_[b].component] += lambda[kept + b];
  for (int k = 0; k < segments_; ++k)  // the Hermite rows of segment k follow its Simpson rows
    for (int c = 0; c < kState; ++c) l[2 * kState * k + kState + c] = -mu[kState * k + c];
  return l;
}

template <class Separated>
void CompressedForm<Separated>::hessian_structure(int* rows, int* cols) const {
  std::copy(schedules_->hessian_rows.begin(), schedules_->hessian_rows.end(), rows);
  std::copy(schedules_->hessian_cols.begin(), schedules_->hessian_cols.end(), cols);
}

// The curvature of z(y), sum_k mu_k . d2 x_m / dy2, is that of the separated form's Hermite
// rows x_m - (x_a + x_b)/2 - h/8 (f_a - f_b) with the multipliers -mu_k: the separated
// Hessian with those multipliers holds it on the node blocks and the tf row, where D is the
// identity, so H_c = D^T H_s D.
template <class Separated>
void CompressedForm<Separated>::hessian_values(const double* y, double sigma, const double* lambda, double* values,
                                               const PointValues* points) const {
  PointValues own;
  points = &with_jacobian(y, points, &own);
  const std::vector<double> separated_lambda = separated_multipliers(lambda, sigma, *points);
  std::vector<double> hs(separated_.hessian_nonzeros());
  separated_.hessian_values(points->separated_z.data(), sigma, separated_lambda.data(), hs.data(), points);
  const double* d = points->chain.data();
  std::fill(values, values + hessian_nonzeros(), 0.0);
  for (const Schedules::HessianTerm& t : schedules_->hessian_terms)
    values[t.target] += t.factor * hs[t.separated] * d[t.chain_a] * d[t.chain_b];
}

}  // namespace unthrottled
