// LdlSchedule (sparse_ldl.h): SuiteSparse LDL's up-looking numeric factorization with its
// pattern work done once. Row k of L solves L(0:k-1, 0:k-1) D l = A(0:k-1, k) over the reach
// of column k's entries in the elimination tree; ldl_numeric finds that reach, in the order
// its stack walk gives, on every call. Here the constructor runs the same walk once and
// keeps, per row, the columns in that order and the entry each one's L(k, i) takes; the
// numeric loop then scatters, updates and divides in exactly ldl_numeric's sequence.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/planner/kkt/sparse_ldl.h"

namespace unthrottled::kkt {

namespace {
constexpr int kLower = -1;  // a CSC entry below the diagonal of P A P^T
}  // namespace

LdlSchedule::LdlSchedule(const SymmetricCsc& a, const int* perm, const SymbolicLdl& symbolic)
    : lp_(symbolic.lp), li_(symbolic.factor_nonzeros()), column_(a.n() + 1, 0), reach_(1, 0) {
  const int n = a.n();
  const int* ap = a.ap();
  const int* ai = a.ai();
  const int* pinv = symbolic.pinv.data();
  const int* parent = symbolic.parent.data();
  std::vector<int> upper_of_entry(a.nonzeros(), kLower);
  reach_column_.reserve(li_.size());  // one reach entry per entry of L
  reach_entry_.reserve(li_.size());
  paired_.reserve(li_.size());
  upper_row_.reserve(a.nonzeros() / 2);
  std::vector<int> flag(n, -1), count(n, 0), stack(n), pattern(n);
  for (int k = 0; k < n; ++k) {
    const int kk = perm[k];
    flag[k] = k;
    int top = n;
    for (int p = ap[kk]; p < ap[kk + 1]; ++p) {
      int i = pinv[ai[p]];
      if (i > k) continue;
      if (i == k) {
        upper_of_entry[p] = k;
        continue;
      }
      upper_of_entry[p] = n + static_cast<int>(upper_row_.size());
      upper_row_.push_back(i);
      int len = 0;  // ldl_numeric's walk: up the tree to the first node already in the reach
      for (; flag[i] != k; i = parent[i]) {
        stack[len++] = i;
        flag[i] = k;
      }
      while (len > 0) pattern[--top] = stack[--len];
    }
    column_[k + 1] = static_cast<int>(upper_row_.size());
    for (; top < n; ++top) {
      const int i = pattern[top];
      const int entry = lp_[i] + count[i]++;
      reach_column_.push_back(i);
      reach_entry_.push_back(entry);
      paired_.push_back(0);
      li_[entry] = k;
    }
    reach_.push_back(static_cast<int>(reach_column_.size()));
    pair_columns(reach_[k], reach_[k + 1]);
  }
  for (int i = 0; i < n; ++i) {
    if (count[i] != symbolic.lnz[i]) throw std::logic_error("kkt: reach differs from ldl_symbolic");
  }
  // Each triplet adds to its pair's upper entry (a diagonal triplet to its diagonal); per
  // entry, its triplets in triplet order.
  const int entries = n + static_cast<int>(upper_row_.size());
  const std::vector<int>& entry = a.triplet_entry();
  const std::vector<int>& mirror = a.triplet_mirror();
  std::vector<int> upper_slot(entry.size(), entries);  // entries: a triplet factorize() ignores
  entry_triplets_begin_.assign(entries + 1, 0);
  for (std::size_t t = 0; t < entry.size(); ++t) {
    if (entry[t] == a.nonzeros()) continue;
    const int u = upper_of_entry[entry[t]];
    upper_slot[t] = u != kLower ? u : upper_of_entry[mirror[t]];
    ++entry_triplets_begin_[upper_slot[t] + 1];
  }
  for (int e = 0; e < entries; ++e) entry_triplets_begin_[e + 1] += entry_triplets_begin_[e];
  entry_triplets_.resize(entry_triplets_begin_[entries]);
  {
    std::vector<int> next(entry_triplets_begin_.begin(), entry_triplets_begin_.end() - 1);
    for (std::size_t t = 0; t < entry.size(); ++t) {
      if (upper_slot[t] < entries) entry_triplets_[next[upper_slot[t]]++] = static_cast<int>(t);
    }
  }
  // The leading rows with an empty row of L and their diagonals' triplets, in triplet order.
  int leading = 0;
  while (leading < n && reach_[leading + 1] == reach_[leading]) ++leading;
  leading_diagonal_.assign(leading + 1, 0);
  for (int u : upper_slot) {
    if (u < leading) ++leading_diagonal_[u + 1];
  }
  for (int k = 0; k < leading; ++k) leading_diagonal_[k + 1] += leading_diagonal_[k];
  leading_triplet_.resize(leading_diagonal_[leading]);
  std::vector<int> next(leading_diagonal_.begin(), leading_diagonal_.end() - 1);
  for (std::size_t t = 0; t < upper_slot.size(); ++t) {
    const int u = upper_slot[t];
    if (u < leading) leading_triplet_[next[u]++] = static_cast<int>(t);
  }
}

FactorStatus LdlSchedule::factorize(const double* triplet_values, double* lx, double* d,
                                    std::vector<double>* y, std::vector<double>* upper,
                                    double pivot_floor) const {
  const int n = this->n();
  const int entries = n + static_cast<int>(upper_row_.size());
  upper->resize(entries + (pivot_floor > 0.0 ? n : 0));
  double* u = upper->data();
  for (int e = 0; e < entries; ++e) {  // each entry's triplets summed in triplet order from 0.0
    double sum = 0.0;
    for (int t = entry_triplets_begin_[e]; t < entry_triplets_begin_[e + 1]; ++t)
      sum += triplet_values[entry_triplets_[t]];
    u[e] = sum;
  }
  // With a floor, the pivot bounds floor * max_i |A(i,k)| follow the entries in `upper`.
  double* pivot_bound = pivot_floor > 0.0 ? u + entries : nullptr;
  if (pivot_bound != nullptr) {
    std::fill(pivot_bound, pivot_bound + n, 0.0);
    for (int k = 0; k < n; ++k) {
      pivot_bound[k] = std::max(pivot_bound[k], std::abs(u[k]));
      for (int q = column_[k]; q < column_[k + 1]; ++q) {
        const double a = std::abs(u[n + q]);
        pivot_bound[k] = std::max(pivot_bound[k], a);
        pivot_bound[upper_row_[q]] = std::max(pivot_bound[upper_row_[q]], a);
      }
    }
    for (int k = 0; k < n; ++k) pivot_bound[k] *= pivot_floor;
  }
  if (static_cast<int>(y->size()) != n) y->assign(n, 0.0);
  double* yk = y->data();  // zero on entry and on exit: each row clears what it uses
  const int* li = li_.data();
  const double* off_diagonal = u + n;
  const int* lp = lp_.data();
  FactorStatus status;
  for (int k = 0; k < n; ++k) {
    for (int q = column_[k]; q < column_[k + 1]; ++q) yk[upper_row_[q]] += off_diagonal[q];
    double dk = 0.0;
    dk += u[k];
    for (int e = reach_[k]; e < reach_[k + 1]; ++e) {
      const int i = reach_column_[e], end = reach_entry_[e];
      const double yi = yk[i];
      yk[i] = 0.0;
      if (paired_[e]) {  // columns i and i2 = parent(i), see pair_columns()
        const int i2 = reach_column_[e + 1], end2 = reach_entry_[++e];
        const int p1 = lp[i], p2 = lp[i2];
        yk[i2] -= lx[p1] * yi;
        const double l_ki = yi / d[i];
        dk -= l_ki * yi;
        lx[end] = l_ki;
        const double y2 = yk[i2];
        yk[i2] = 0.0;
        const double* l1 = lx + p1 + 1;
        for (int m = 0; m < end2 - p2; ++m) {
          const int r = li[p2 + m];
          yk[r] = (yk[r] - l1[m] * yi) - lx[p2 + m] * y2;
        }
        const double l_ki2 = y2 / d[i2];
        dk -= l_ki2 * y2;
        lx[end2] = l_ki2;
        continue;
      }
      for (int p = lp[i]; p < end; ++p) yk[li[p]] -= lx[p] * yi;
      const double l_ki = yi / d[i];
      dk -= l_ki * yi;
      lx[end] = l_ki;
    }
    if (pivot_bound != nullptr && std::abs(dk) <= pivot_bound[k] && pivot_bound[k] > 0.0) {
      dk = dk < 0.0 ? -pivot_bound[k] : pivot_bound[k];
      ++status.perturbed_pivots;
    }
    d[k] = dk;
    if (dk == 0.0) {  // ldl_numeric stops at an exactly zero pivot
      status.zero_pivot = k;
      return status;
    }
  }
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(d[k])) {
      status.zero_pivot = k;
      return status;
    }
    if (d[k] < 0.0) ++status.negative_pivots;
  }
  status.ok = true;
  return status;
}

// Columns i1, i2 next to each other in a row's reach form a pair when i2 = parent(i1) and
// column i1 below i2 has the rows of column i2 (so far), in the same order: a pair updates
// each of those rows by i1 and then by i2 in one pass, the order ldl_numeric's two passes
// give every row (no row is updated by anything between them).
void LdlSchedule::pair_columns(int first, int end) {
  for (int e = first; e + 1 < end; ++e) {
    const int i1 = reach_column_[e], i2 = reach_column_[e + 1];
    const int start1 = lp_[i1], length1 = reach_entry_[e] - start1;
    const int start2 = lp_[i2], length2 = reach_entry_[e + 1] - start2;
    if (length1 != length2 + 1 || li_[start1] != i2 ||
        !std::equal(li_.begin() + start1 + 1, li_.begin() + start1 + length1, li_.begin() + start2))
      continue;
    paired_[e] = 1;
    ++pairs_;
    ++e;  // i2 is taken
  }
}

std::optional<FactorStatus> LdlSchedule::leading_zero_pivot(const double* triplet_values) const {
  const int leading = static_cast<int>(leading_diagonal_.size()) - 1;
  for (int k = 0; k < leading; ++k) {
    double entry = 0.0;  // the diagonal entry as factorize() assembles it
    for (int e = leading_diagonal_[k]; e < leading_diagonal_[k + 1]; ++e)
      entry += triplet_values[leading_triplet_[e]];
    double pivot = 0.0;
    pivot += entry;
    if (pivot == 0.0) {
      FactorStatus status;
      status.zero_pivot = k;
      return status;
    }
  }
  return std::nullopt;
}

}  // namespace unthrottled::kkt
