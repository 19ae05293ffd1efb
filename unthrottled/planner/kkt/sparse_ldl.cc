#include "unthrottled/planner/kkt/sparse_ldl.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>

extern "C" {
#include <suitesparse/amd.h>
}

namespace unthrottled::kkt {

SymmetricCsc::SymmetricCsc(int n, int nz, const int* irn, const int* jcn)
    : n_(n), ap_(n + 1, 0), slot_(nz, -1), mirror_(nz, -1) {
  // Bucket every entry (and its transpose) by column, then merge duplicates per column.
  std::vector<int> count(n + 1, 0);
  for (int t = 0; t < nz; ++t) {
    const int i = irn[t] - 1, j = jcn[t] - 1;
    if (i < 0 || i >= n || j < 0 || j >= n) {
      ++ignored_;
      continue;
    }
    ++count[j + 1];
    if (i != j) ++count[i + 1];
  }
  for (int c = 0; c < n; ++c) count[c + 1] += count[c];
  std::vector<int> bucket_row(count[n]), bucket_entry(count[n]);  // entry: 2 t (+1: mirror)
  std::vector<int> next(count.begin(), count.end() - 1);
  for (int t = 0; t < nz; ++t) {
    const int i = irn[t] - 1, j = jcn[t] - 1;
    if (i < 0 || i >= n || j < 0 || j >= n) continue;
    bucket_row[next[j]] = i;
    bucket_entry[next[j]++] = 2 * t;
    if (i != j) {
      bucket_row[next[i]] = j;
      bucket_entry[next[i]++] = 2 * t + 1;
    }
  }
  ai_.reserve(count[n]);
  std::vector<int> mark(n, -1), where(n, 0);
  for (int c = 0; c < n; ++c) {
    for (int p = count[c]; p < count[c + 1]; ++p) {
      const int r = bucket_row[p];
      if (mark[r] != c) {
        mark[r] = c;
        where[r] = static_cast<int>(ai_.size());
        ai_.push_back(r);
      }
      const int e = bucket_entry[p];
      (e % 2 == 0 ? slot_ : mirror_)[e / 2] = where[r];
    }
    ap_[c + 1] = static_cast<int>(ai_.size());
  }
}

void SymmetricCsc::values(const double* triplet_values, std::vector<double>* ax) const {
  ax->assign(ai_.size(), 0.0);
  const int nz = static_cast<int>(slot_.size());
  for (int t = 0; t < nz; ++t) {
    if (slot_[t] >= 0) (*ax)[slot_[t]] += triplet_values[t];
    if (mirror_[t] >= 0) (*ax)[mirror_[t]] += triplet_values[t];
  }
}

std::vector<char> zero_diagonals(const SymmetricCsc& a, const std::vector<double>& ax) {
  std::vector<char> zero(a.n(), 1);
  for (int c = 0; c < a.n(); ++c)
    for (int p = a.ap()[c]; p < a.ap()[c + 1]; ++p)
      if (a.ai()[p] == c && ax[p] != 0.0) zero[c] = 0;
  return zero;
}

int PivotOrder::pairs() const {
  return static_cast<int>(std::count_if(second.begin(), second.end(), [](int s) { return s >= 0; }));
}

// Up-looking: row k of L holds every node reached from an entry (i, k), i < k, by climbing
// the elimination tree until k; the columns are the transpose of the rows.
EliminationPatterns elimination_patterns(int n, const std::vector<int>& ap,
                                         const std::vector<int>& ai) {
  EliminationPatterns e;
  std::vector<int> parent(n, -1), flag(n, -1), count(n, 0);
  e.row_ptr.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    flag[k] = k;
    const std::size_t start = e.row_col.size();
    for (int p = ap[k]; p < ap[k + 1]; ++p) {
      for (int i = ai[p]; i < k && flag[i] != k; i = parent[i]) {
        if (parent[i] < 0) parent[i] = k;
        flag[i] = k;
        e.row_col.push_back(i);
        ++count[i];
      }
    }
    std::sort(e.row_col.begin() + static_cast<long>(start), e.row_col.end());
    e.row_ptr[k + 1] = static_cast<int>(e.row_col.size());
  }
  e.col_ptr.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) e.col_ptr[i + 1] = e.col_ptr[i] + count[i];
  e.col_row.assign(e.col_ptr[n], 0);
  e.row_entry.assign(e.row_col.size(), 0);
  std::vector<int> next(e.col_ptr.begin(), e.col_ptr.end() - 1);
  for (int k = 0; k < n; ++k)
    for (int q = e.row_ptr[k]; q < e.row_ptr[k + 1]; ++q) {
      const int entry = next[e.row_col[q]]++;
      e.col_row[entry] = k;
      e.row_entry[q] = entry;
    }
  return e;
}

namespace {

// Each row marked in `zero` paired with a neighbour through a nonzero entry: marked
// partners first (Karp-Sipser: a row with a single candidate takes it; otherwise the row
// with the fewest candidates takes its largest entry), then any free neighbour.
std::vector<int> match_zero_diagonals(const SymmetricCsc& a, const std::vector<double>& ax,
                                      const std::vector<char>& zero) {
  const int n = a.n();
  const int* ap = a.ap();
  const int* ai = a.ai();
  std::vector<int> partner(n, -1), degree(n, 0);
  auto candidate = [&](int r, int p) {
    return ai[p] != r && zero[ai[p]] && partner[ai[p]] < 0 && ax[p] != 0.0;
  };
  using Item = std::pair<int, int>;  // (candidates, row), smallest first
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int r = 0; r < n; ++r) {
    if (!zero[r]) continue;
    for (int p = ap[r]; p < ap[r + 1]; ++p) degree[r] += candidate(r, p);
    if (degree[r] > 0) queue.push({degree[r], r});
  }
  auto best_neighbour = [&](int r, bool zero_only) {
    int best = -1;
    double size = 0.0;
    for (int p = ap[r]; p < ap[r + 1]; ++p) {
      const int i = ai[p];
      if (i == r || partner[i] >= 0 || ax[p] == 0.0 || (zero_only && !zero[i])) continue;
      if (std::abs(ax[p]) > size) size = std::abs(ax[p]), best = i;
    }
    return best;
  };
  while (!queue.empty()) {
    const auto [d, r] = queue.top();
    queue.pop();
    if (partner[r] >= 0 || d != degree[r]) continue;  // stale entry
    const int j = best_neighbour(r, true);
    if (j < 0) continue;
    partner[r] = j;
    partner[j] = r;
    for (int s : {r, j})
      for (int p = ap[s]; p < ap[s + 1]; ++p) {
        const int i = ai[p];
        if (i == s || !zero[i] || partner[i] >= 0 || ax[p] == 0.0) continue;
        if (--degree[i] > 0) queue.push({degree[i], i});
      }
  }
  for (int r = 0; r < n; ++r) {
    if (!zero[r] || partner[r] >= 0) continue;
    const int j = best_neighbour(r, false);
    if (j >= 0) partner[r] = j, partner[j] = r;
  }
  return partner;
}

}  // namespace

PivotOrder choose_pivots(const SymmetricCsc& a, const std::vector<double>& ax,
                         const std::vector<char>& zero) {
  const int n = a.n();
  const std::vector<int> partner = match_zero_diagonals(a, ax, zero);
  std::vector<int> block_of(n, -1), first, second;
  for (int r = 0; r < n; ++r) {
    if (block_of[r] >= 0) continue;
    block_of[r] = static_cast<int>(first.size());
    if (partner[r] >= 0) block_of[partner[r]] = block_of[r];
    first.push_back(r);
    second.push_back(partner[r]);
  }
  const int nb = static_cast<int>(first.size());
  std::vector<int> bap(nb + 1, 0), bai, mark(nb, -1);  // the block graph, no self loops
  for (int b = 0; b < nb; ++b) {
    for (int r : {first[b], second[b]}) {
      if (r < 0) continue;
      for (int p = a.ap()[r]; p < a.ap()[r + 1]; ++p) {
        const int c = block_of[a.ai()[p]];
        if (c != b && mark[c] != b) mark[c] = b, bai.push_back(c);
      }
    }
    bap[b + 1] = static_cast<int>(bai.size());
  }
  std::vector<int> order(nb);
  std::iota(order.begin(), order.end(), 0);
  if (!bai.empty()) {  // (AMD rejects a graph without edges)
    double control[AMD_CONTROL], info[AMD_INFO];
    amd_defaults(control);
    const int status = amd_order(nb, bap.data(), bai.data(), order.data(), control, info);
    if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED)
      throw std::runtime_error("kkt: AMD ordering of the pivot blocks failed");
  }
  PivotOrder pivots;
  for (int b : order) {
    pivots.first.push_back(first[b]);
    pivots.second.push_back(second[b]);
  }
  return pivots;
}

SparseLdl::SparseLdl(int n, int nz, const int* irn, const int* jcn)
    : n_(n), nz_(nz), irn_(irn, irn + nz), jcn_(jcn, jcn + nz), pattern_(n, nz, irn, jcn) {}

FactorStatus SparseLdl::factorize(const double* triplet_values) {
  if (symbolic_.empty()) {
    std::vector<double> ax;
    pattern_.values(triplet_values, &ax);
    symbolic_.emplace_back(n_, nz_, irn_.data(), jcn_.data(),
                           choose_pivots(pattern_, ax, zero_diagonals(pattern_, ax)));
    const BlockSymbolic& s = symbolic_.front();
    dinv_.assign(4 * s.blocks(), 0.0);
    lx_.assign(s.values(), 0.0);
    work_.assign(2 * n_, 0.0);
    solve_work_.assign(n_, 0.0);
  }
  return symbolic_.front().factorize(triplet_values, dinv_.data(), lx_.data(), work_.data());
}

void SparseLdl::solve(double* rhs) {
  kkt::solve(symbolic_.front().view(dinv_.data(), lx_.data()), rhs, solve_work_.data());
}

int SparseLdl::factor_entries() const { return symbolic_.empty() ? 0 : symbolic_.front().entries(); }
int SparseLdl::pairs() const { return symbolic_.empty() ? 0 : symbolic_.front().pairs(); }

}  // namespace unthrottled::kkt
