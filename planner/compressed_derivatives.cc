// The exact Jacobian and Hessian of the compressed Hermite-Simpson form
// (planner/compressed_transcription.h) by the chain rule through the separated iterate
// z(y): the sparse products J_s D and D^T H_s D are kept as schedules of multiply-adds,
// built once from the separated form's patterns.
#include <algorithm>
#include <utility>

#include "unthrottled/planner/compressed_transcription.h"
#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled {

using namespace planner_detail;  // NOLINT: the layout helpers of transcription_detail.h

namespace {

using Key = std::pair<int, int>;  // (row, col)

// Numbers the distinct keys in (row, col) order, writes that pattern and returns each key's
// number: keys bucketed by row (counting sort), each row's few sorted by column.
std::vector<int> number_keys(const std::vector<Key>& keys, std::vector<int>* rows,
                             std::vector<int>* cols) {
  int row_count = 0;
  for (const Key& k : keys) row_count = std::max(row_count, k.first + 1);
  std::vector<int> start(row_count + 1, 0);
  for (const Key& k : keys) ++start[k.first + 1];
  for (int r = 0; r < row_count; ++r) start[r + 1] += start[r];
  std::vector<int> order(keys.size()), next(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < keys.size(); ++i) order[next[keys[i].first]++] = static_cast<int>(i);
  std::vector<int> number(keys.size());
  rows->clear();
  cols->clear();
  for (int r = 0; r < row_count; ++r) {
    const auto first = order.begin() + start[r], last = order.begin() + start[r + 1];
    std::stable_sort(first, last, [&](int a, int b) { return keys[a].second < keys[b].second; });
    for (auto it = first; it != last; ++it) {
      if (it == first || keys[*it].second != keys[*(it - 1)].second) {
        rows->push_back(r);
        cols->push_back(keys[*it].second);
      }
      number[*it] = static_cast<int>(rows->size()) - 1;
    }
  }
  return number;
}

}  // namespace

std::vector<int> CompressedTranscription::schedule_key() const {
  std::vector<int> key = {segments_, separated_.variables(), separated_.constraints(),
                          separated_.defect_rows(), midpoint_rows()};
  for (const MidpointBound& b : midpoint_bounds_) key.push_back(kStateDim * b.segment + b.component);
  const Vehicle& v = separated_.problem().vehicle;
  const JacobianBlock jac = point_jacobian(generic_state(), generic_input(), v, constant_propulsion(v));
  for (int c = 0; c < kStateDim; ++c)
    for (int j = 0; j < Transcription::kStride; ++j) key.push_back(jac(c, j) != 0.0);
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

std::shared_ptr<const CompressedTranscription::Schedules> CompressedTranscription::shared_schedules(
    CompressedScheduleCache* cache, const std::vector<int>& key,
    const std::function<std::shared_ptr<const Schedules>()>& build) {
  if (cache == nullptr) return build();
  using Entry = CompressedScheduleCache::Entry;
  constexpr std::size_t kKept = 4;
  std::vector<Entry>& kept = cache->kept_;
  const auto hit = std::find_if(kept.begin(), kept.end(), [&](const Entry& e) { return e.key == key; });
  if (hit != kept.end()) {
    std::rotate(hit, hit + 1, kept.end());
    return kept.back().schedules;
  }
  if (kept.size() == kKept) kept.erase(kept.begin());
  kept.push_back({key, build()});
  return kept.back().schedules;
}

void CompressedTranscription::build_chain_structure(Schedules& sch) const {
  // The dynamics' Jacobian pattern at a generic point (no special zeros).
  const Vehicle& v = separated_.problem().vehicle;
  const JacobianBlock jac = point_jacobian(generic_state(), generic_input(), v, constant_propulsion(v));
  for (int c = 0; c < kStateDim; ++c) {
    sch.dynamics_columns[c].clear();
    for (int j = 0; j < Transcription::kStride; ++j) {
      if (jac(c, j) != 0.0 || j == c) sch.dynamics_columns[c].push_back(j);
    }
  }

  std::vector<int> compressed_of(separated_.variables(), -1);
  for (int i = 0; i < variables(); ++i) compressed_of[separated_of_[i]] = i;
  sch.chain_begin.assign(1, 0);
  sch.chain_columns.clear();
  sch.chain_constant.clear();
  for (int s = 0; s < separated_.variables(); ++s) {
    const int point = s / Transcription::kStride, c = s % Transcription::kStride;
    if (point % 2 == 1 && c < kStateDim && s < separated_.tf_index()) {  // a midpoint state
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

void CompressedTranscription::build_jacobian_schedule(Schedules& sch) const {
  sch.separated_jacobian_nonzeros = separated_.jacobian_nonzeros();
  std::vector<int> rs(sch.separated_jacobian_nonzeros), cs(sch.separated_jacobian_nonzeros);
  separated_.jacobian_structure(rs.data(), cs.data());
  std::vector<Key> keys;
  std::vector<JacobianTerm> terms;  // target = index into keys until numbered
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
    const int point = cs[t] / Transcription::kStride, c = cs[t] % Transcription::kStride;
    if (point % 2 == 1 && c < kStateDim && cs[t] < separated_.tf_index())
      sch.midpoint_terms.push_back({t, row, kStateDim * (point / 2) + c});
  }
  const int kept = static_cast<int>(kept_rows_.size());
  for (int b = 0; b < midpoint_rows(); ++b)  // the row is z_s itself: factor 1 (the extra slot)
    add(kept + b, sch.separated_jacobian_nonzeros,
        midpoint_state_index(midpoint_bounds_[b].segment, midpoint_bounds_[b].component));
  const std::vector<int> number = number_keys(keys, &sch.jacobian_rows, &sch.jacobian_cols);
  for (JacobianTerm& term : terms) term.target = number[term.target];
  std::stable_sort(terms.begin(), terms.end(),
                   [](const JacobianTerm& a, const JacobianTerm& b) { return a.target < b.target; });
  sch.jacobian_terms = std::move(terms);
}

void CompressedTranscription::build_hessian_schedule(Schedules& sch) const {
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
    for (int ea = sch.chain_begin[r]; ea < sch.chain_begin[r + 1]; ++ea)
      for (int eb = sch.chain_begin[c]; eb < sch.chain_begin[c + 1]; ++eb) {
        const int a = sch.chain_columns[ea], b = sch.chain_columns[eb];
        if (r == c && a < b) continue;
        const double factor = (r != c && a == b) ? 2.0 : 1.0;
        terms.push_back({static_cast<int>(keys.size()), t, ea, eb, factor});
        keys.push_back({std::max(a, b), std::min(a, b)});
      }
  }
  const std::vector<int> number = number_keys(keys, &sch.hessian_rows, &sch.hessian_cols);
  for (HessianTerm& term : terms) term.target = number[term.target];
  std::stable_sort(terms.begin(), terms.end(),
                   [](const HessianTerm& a, const HessianTerm& b) { return a.target < b.target; });
  sch.hessian_terms = std::move(terms);
}

void CompressedTranscription::jacobian_structure(int* rows, int* cols) const {
  const Schedules& sch = *schedules_;
  std::copy(sch.jacobian_rows.begin(), sch.jacobian_rows.end(), rows);
  std::copy(sch.jacobian_cols.begin(), sch.jacobian_cols.end(), cols);
}

void CompressedTranscription::jacobian_values(const double* y, double* values,
                                              const PointValues* points) const {
  const Schedules& sch = *schedules_;
  PointValues own;
  points = &with_jacobian(y, points, &own);
  const double* js = points->separated_jacobian.data();
  const double* d = points->chain.data();
  std::fill(values, values + jacobian_nonzeros(), 0.0);
  for (const JacobianTerm& t : sch.jacobian_terms) values[t.target] += js[t.separated] * d[t.chain];
}

std::vector<double> CompressedTranscription::separated_multipliers(const double* lambda, double sigma,
                                                                  const PointValues& points) const {
  const Schedules& sch = *schedules_;
  std::vector<double> l(separated_.constraints(), 0.0);
  for (std::size_t r = 0; r < kept_rows_.size(); ++r) l[kept_rows_[r]] = lambda[r];
  // mu = dL/dx_m: sigma dJ/dx_m + J_s^T lambda on x_m + the midpoint rows' multipliers.
  const std::vector<double>& z = points.separated_z;
  std::vector<double> gradient(z.size());
  separated_.objective_gradient(z.data(), gradient.data());
  std::vector<double> mu(kStateDim * segments_);
  for (int k = 0; k < segments_; ++k)
    for (int c = 0; c < kStateDim; ++c) mu[kStateDim * k + c] = sigma * gradient[midpoint_state_index(k, c)];
  for (const Schedules::MidpointTerm& t : sch.midpoint_terms)
    mu[t.slot] += points.separated_jacobian[t.separated] * lambda[t.row];
  const int kept = static_cast<int>(kept_rows_.size());
  for (int b = 0; b < midpoint_rows(); ++b)
    mu[kStateDim * midpoint_bounds_[b].segment + midpoint_bounds_[b].component] += lambda[kept + b];
  for (int k = 0; k < segments_; ++k)  // Hermite rows of segment k: 12 k + 6 .. 12 k + 11
    for (int c = 0; c < kStateDim; ++c) l[2 * kStateDim * k + kStateDim + c] = -mu[kStateDim * k + c];
  return l;
}

void CompressedTranscription::hessian_structure(int* rows, int* cols) const {
  const Schedules& sch = *schedules_;
  std::copy(sch.hessian_rows.begin(), sch.hessian_rows.end(), rows);
  std::copy(sch.hessian_cols.begin(), sch.hessian_cols.end(), cols);
}

// The curvature of z(y), sum_k mu_k . d2 x_m / dy2, is that of the separated form's Hermite
// rows x_m - (x_a + x_b)/2 - h/8 (f_a - f_b) with the multipliers -mu_k: the separated
// Hessian with those multipliers holds it on the node blocks and the tf row, where D is the
// identity, so H_c = D^T H_s D.
void CompressedTranscription::hessian_values(const double* y, double sigma, const double* lambda,
                                             double* values, const PointValues* points) const {
  const Schedules& sch = *schedules_;
  PointValues own;
  points = &with_jacobian(y, points, &own);
  const std::vector<double> separated_lambda = separated_multipliers(lambda, sigma, *points);
  std::vector<double> hs(separated_.hessian_nonzeros());
  separated_.hessian_values(points->separated_z.data(), sigma, separated_lambda.data(), hs.data(),
                            points);
  const double* d = points->chain.data();
  std::fill(values, values + hessian_nonzeros(), 0.0);
  for (const HessianTerm& t : sch.hessian_terms)
    values[t.target] += t.factor * hs[t.separated] * d[t.chain_a] * d[t.chain_b];
}

}  // namespace unthrottled
