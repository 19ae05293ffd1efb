// The exact Jacobian and Hessian of the compressed Hermite-Simpson form
// (planner/compressed_transcription.h) by the chain rule through the separated iterate
// z(y): the sparse products J_s D and D^T H_s D are kept as schedules of multiply-adds,
// built once from the separated form's patterns.
#include <algorithm>
#include <map>
#include <utility>

#include "unthrottled/planner/compressed_transcription.h"
#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled {

using namespace planner_detail;  // NOLINT: the layout helpers of transcription_detail.h

namespace {

using Key = std::pair<int, int>;  // (row, col)

// Numbers the distinct keys in (row, col) order and writes the pattern.
std::map<Key, int> number_keys(const std::vector<Key>& keys, std::vector<int>* rows,
                               std::vector<int>* cols) {
  std::map<Key, int> index;
  for (const Key& k : keys) index.emplace(k, 0);
  rows->clear();
  cols->clear();
  int next = 0;
  for (auto& [key, i] : index) {
    i = next++;
    rows->push_back(key.first);
    cols->push_back(key.second);
  }
  return index;
}

}  // namespace

void CompressedTranscription::build_chain_structure() {
  // The dynamics' Jacobian pattern at a generic point (no special zeros).
  const Vehicle& v = separated_.problem().vehicle;
  const JacobianBlock jac = point_jacobian(generic_state(), generic_input(), v, constant_propulsion(v));
  std::vector<bool> tf_column(Transcription::kStride, false);
  for (int c = 0; c < kStateDim; ++c) {
    dynamics_columns_[c].clear();
    for (int j = 0; j < Transcription::kStride; ++j) {
      if (jac(c, j) != 0.0) tf_column[j] = true;
      if (jac(c, j) != 0.0 || j == c) dynamics_columns_[c].push_back(j);
    }
  }
  node_tf_columns_.clear();
  for (int j = 0; j < Transcription::kStride; ++j)
    if (tf_column[j]) node_tf_columns_.push_back(j);

  std::vector<int> compressed_of(separated_.variables(), -1);
  for (int i = 0; i < variables(); ++i) compressed_of[separated_of_[i]] = i;
  chain_begin_.assign(1, 0);
  chain_columns_.clear();
  chain_constant_.clear();
  for (int s = 0; s < separated_.variables(); ++s) {
    const int point = s / Transcription::kStride, c = s % Transcription::kStride;
    if (point % 2 == 1 && c < kStateDim && s < separated_.tf_index()) {  // a midpoint state
      const int k = point / 2;
      for (int side = 0; side < 2; ++side)
        for (int j : dynamics_columns_[c]) {
          chain_columns_.push_back(node_index(k + side) + j);
          chain_constant_.push_back(0.0);
        }
      chain_columns_.push_back(tf_index());
      chain_constant_.push_back(0.0);
    } else {
      chain_columns_.push_back(compressed_of[s]);
      chain_constant_.push_back(1.0);
    }
    chain_begin_.push_back(static_cast<int>(chain_columns_.size()));
  }
}

void CompressedTranscription::build_jacobian_schedule() {
  separated_jacobian_nonzeros_ = separated_.jacobian_nonzeros();
  std::vector<int> rs(separated_jacobian_nonzeros_), cs(separated_jacobian_nonzeros_);
  separated_.jacobian_structure(rs.data(), cs.data());
  std::vector<Key> keys;
  std::vector<JacobianTerm> terms;  // target = index into keys until numbered
  auto add = [&](int row, int separated, int s_col) {
    for (int e = chain_begin_[s_col]; e < chain_begin_[s_col + 1]; ++e) {
      terms.push_back({static_cast<int>(keys.size()), separated, e});
      keys.push_back({row, chain_columns_[e]});
    }
  };
  midpoint_terms_.clear();
  for (int t = 0; t < separated_jacobian_nonzeros_; ++t) {
    const int row = compressed_row_of_[rs[t]];
    if (row < 0) continue;  // a Hermite row
    add(row, t, cs[t]);
    const int point = cs[t] / Transcription::kStride, c = cs[t] % Transcription::kStride;
    if (point % 2 == 1 && c < kStateDim && cs[t] < separated_.tf_index())
      midpoint_terms_.push_back({t, row, kStateDim * (point / 2) + c});
  }
  const int kept = static_cast<int>(kept_rows_.size());
  for (int b = 0; b < midpoint_rows(); ++b)  // the row is z_s itself: factor 1 (the extra slot)
    add(kept + b, separated_jacobian_nonzeros_,
        midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component));
  const std::map<Key, int> index = number_keys(keys, &jacobian_rows_, &jacobian_cols_);
  for (JacobianTerm& term : terms) term.target = index.at(keys[term.target]);
  std::stable_sort(terms.begin(), terms.end(),
                   [](const JacobianTerm& a, const JacobianTerm& b) { return a.target < b.target; });
  jacobian_terms_ = std::move(terms);
}

void CompressedTranscription::build_hessian_schedule() {
  const int nnz = separated_.hessian_nonzeros();
  std::vector<int> hr(nnz), hc(nnz);
  separated_.hessian_structure(hr.data(), hc.data());
  std::vector<Key> keys;
  std::vector<HessianTerm> terms;
  // A lower entry (r, c) of H_s is H(r, c) = H(c, r): in D^T H_s D it adds
  // D(r, a) D(c, b) H to (a, b) and to (b, a), i.e. once to the lower entry of {a, b}, twice
  // if a == b; a diagonal entry (r, r) adds D(r, a) D(r, b) H to (a, b) for each a >= b.
  for (int t = 0; t < nnz; ++t) {
    const int r = hr[t], c = hc[t];
    for (int ea = chain_begin_[r]; ea < chain_begin_[r + 1]; ++ea)
      for (int eb = chain_begin_[c]; eb < chain_begin_[c + 1]; ++eb) {
        const int a = chain_columns_[ea], b = chain_columns_[eb];
        if (r == c && a < b) continue;
        const double factor = (r != c && a == b) ? 2.0 : 1.0;
        terms.push_back({static_cast<int>(keys.size()), t, ea, eb, factor});
        keys.push_back({std::max(a, b), std::min(a, b)});
      }
  }
  const std::size_t schedule_keys = keys.size();
  // The curvature of x_m(y) at the nodes: curved block and tf row of every node.
  for (int j = 0; j <= segments_; ++j) {
    for (int a = 0; a < kCurvedCount; ++a)
      for (int b = 0; b <= a; ++b) keys.push_back({node_index(j) + kCurved[a], node_index(j) + kCurved[b]});
    for (int col : node_tf_columns_) keys.push_back({tf_index(), node_index(j) + col});
  }
  const std::map<Key, int> index = number_keys(keys, &hessian_rows_, &hessian_cols_);
  for (HessianTerm& term : terms) term.target = index.at(keys[term.target]);
  std::stable_sort(terms.begin(), terms.end(),
                   [](const HessianTerm& a, const HessianTerm& b) { return a.target < b.target; });
  hessian_terms_ = std::move(terms);
  node_block_targets_.clear();
  node_tf_targets_.clear();
  std::size_t k = schedule_keys;
  for (int j = 0; j <= segments_; ++j) {
    for (int a = 0; a < kCurvedCount; ++a)
      for (int b = 0; b <= a; ++b) node_block_targets_.push_back(index.at(keys[k++]));
    for (std::size_t c = 0; c < node_tf_columns_.size(); ++c) node_tf_targets_.push_back(index.at(keys[k++]));
  }
}

void CompressedTranscription::jacobian_structure(int* rows, int* cols) const {
  std::copy(jacobian_rows_.begin(), jacobian_rows_.end(), rows);
  std::copy(jacobian_cols_.begin(), jacobian_cols_.end(), cols);
}

void CompressedTranscription::jacobian_values(const double* y, double* values,
                                              const PointValues* points) const {
  PointValues own;
  if (!points || points->separated_jacobian.empty()) {
    evaluate_points(y, true, &own);
    points = &own;
  }
  const double* js = points->separated_jacobian.data();
  const double* d = points->chain.data();
  std::fill(values, values + jacobian_nonzeros(), 0.0);
  for (const JacobianTerm& t : jacobian_terms_) values[t.target] += js[t.separated] * d[t.chain];
}

std::vector<State> CompressedTranscription::midpoint_weights(double sigma, const double* lambda,
                                                             const PointValues& points) const {
  const std::vector<double>& z = points.separated_z;
  std::vector<double> gradient(z.size());
  separated_.objective_gradient(z.data(), gradient.data());
  std::vector<State> mu(segments_);
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kStateDim; ++c) mu[k][c] = sigma * gradient[midpoint_state_index(k, c)];
  for (const MidpointTerm& t : midpoint_terms_)
    mu[t.slot / kStateDim][t.slot % kStateDim] += points.separated_jacobian[t.separated] * lambda[t.row];
  const int kept = static_cast<int>(kept_rows_.size());
  for (int b = 0; b < midpoint_rows(); ++b)
    mu[midpoint_bounds_[b].segment][midpoint_bounds_[b].component] += lambda[kept + b];
  return mu;
}

void CompressedTranscription::hessian_structure(int* rows, int* cols) const {
  std::copy(hessian_rows_.begin(), hessian_rows_.end(), rows);
  std::copy(hessian_cols_.begin(), hessian_cols_.end(), cols);
}

void CompressedTranscription::hessian_values(const double* y, double sigma, const double* lambda,
                                             double* values, const PointValues* points) const {
  PointValues own;
  if (!points || points->separated_jacobian.empty()) {
    evaluate_points(y, true, &own);
    points = &own;
  }
  const std::vector<double> separated_lambda = separated_multipliers(lambda);
  std::vector<double> hs(separated_.hessian_nonzeros());
  separated_.hessian_values(points->separated_z.data(), sigma, separated_lambda.data(), hs.data(),
                            points);
  const double* d = points->chain.data();
  std::fill(values, values + hessian_nonzeros(), 0.0);
  for (const HessianTerm& t : hessian_terms_)
    values[t.target] += t.factor * hs[t.separated] * d[t.chain_a] * d[t.chain_b];

  // sum_k mu_k . x_m(y) holds tf W_j . f(x_j, u_j) per node, W_j = (mu_j - mu_{j-1}) / (8N):
  // Hessian tf d2(W_j . f) on the node, d(W_j . f)/d[x_j, u_j] on the tf row.
  const std::vector<State> mu = midpoint_weights(sigma, lambda, *points);
  const Vehicle& v = separated_.problem().vehicle;
  const PropulsionDerivatives p = constant_propulsion(v);
  const double tf = y[tf_index()];
  const int pairs = kCurvedCount * (kCurvedCount + 1) / 2;
  const int tf_columns = static_cast<int>(node_tf_columns_.size());
  for (int j = 0; j <= segments_; ++j) {
    State w = State::Zero();
    if (j < segments_) w += mu[j];
    if (j > 0) w -= mu[j - 1];
    w /= 8.0 * segments_;
    const State x = Eigen::Map<const State>(y + node_index(j));
    const Input u = Eigen::Map<const Input>(y + node_index(j) + kStateDim);
    const CurvedJet wf = weighted_curved_dynamics(x, u, w, v, p, false);
    int pair = 0;
    for (int a = 0; a < kCurvedCount; ++a)
      for (int b = 0; b <= a; ++b) values[node_block_targets_[pairs * j + pair++]] += tf * wf.h(a, b);
    const Eigen::Matrix<double, Transcription::kStride, 1> row =
        points->jacobian[2 * j].transpose() * w;
    for (int c = 0; c < tf_columns; ++c)
      values[node_tf_targets_[tf_columns * j + c]] += row[node_tf_columns_[c]];
  }
}

}  // namespace unthrottled
