// The block LDL^T of sparse_ldl.h: the symbolic factorization over a pivot order (block
// columns of L over scalar rows, once per pattern), the up-looking numeric factorization
// over precomputed lists, and the triangular solves.
#include <algorithm>
#include <cmath>

#include "unthrottled/planner/kkt/sparse_ldl.h"

namespace unthrottled::kkt {
namespace {

// Eliminates block column j (SJ rows) from block row K (SK columns): y holds the SJ x SK
// values of A's current (row j, column K) block, row-major; updates the work space rows
// of column j above K's, writes L(K, j) (SK rows of SJ values) and subtracts from D_K.
template <int SJ, int SK>
inline void eliminate(const double* yj, double* y, const int* rows, int count, double* lj,
                      double* lk, const double* dinv_j, double* d) {
  for (int e = 0; e < count; ++e) {
    const double* l = lj + SJ * e;
    double* yr = y + 2 * rows[e];
    for (int c = 0; c < SK; ++c) {
      double sum = l[0] * yj[c];
      if (SJ == 2) sum += l[1] * yj[SK + c];
      yr[c] -= sum;
    }
  }
  for (int m = 0; m < SK; ++m) {  // L(m, j) = y(:, m)^T D_j^-1
    double* l = lk + SJ * m;
    if (SJ == 1) {
      l[0] = yj[m] * dinv_j[0];
    } else {
      l[0] = yj[m] * dinv_j[0] + yj[SK + m] * dinv_j[2];
      l[1] = yj[m] * dinv_j[1] + yj[SK + m] * dinv_j[3];
    }
    for (int c = 0; c < SK; ++c) {
      double sum = l[0] * yj[c];
      if (SJ == 2) sum += l[1] * yj[SK + c];
      d[2 * m + c] -= sum;
    }
  }
}

}  // namespace

BlockSymbolic::BlockSymbolic(int n, int nz, const int* irn, const int* jcn,
                             const PivotOrder& pivots)
    : n_(n), pairs_(pivots.pairs()), position_(n, -1) {
  const int nb = pivots.blocks();
  block_start_.assign(nb + 1, 0);
  for (int k = 0; k < nb; ++k) {
    for (int r : {pivots.first[k], pivots.second[k]}) {
      if (r < 0) continue;
      position_[r] = static_cast<int>(order_.size());
      order_.push_back(r);
      block_of_.push_back(k);
    }
    block_start_[k + 1] = static_cast<int>(order_.size());
  }
  // The block graph in elimination order (both triangles, no self loops).
  const SymmetricCsc pattern(n, nz, irn, jcn);
  std::vector<int> bap(nb + 1, 0), bai, mark(nb, -1);
  for (int k = 0; k < nb; ++k) {
    for (int pos = block_start_[k]; pos < block_start_[k + 1]; ++pos) {
      const int r = order_[pos];
      for (int p = pattern.ap()[r]; p < pattern.ap()[r + 1]; ++p) {
        const int b = block_of_[position_[pattern.ai()[p]]];
        if (b != k && mark[b] != k) mark[b] = k, bai.push_back(b);
      }
    }
    bap[k + 1] = static_cast<int>(bai.size());
  }
  const EliminationPatterns e = elimination_patterns(nb, bap, bai);
  // Block columns over scalar rows: each block below a column contributes its members.
  auto size = [this](int b) { return block_start_[b + 1] - block_start_[b]; };
  col_ptr_.assign(nb + 1, 0);
  col_value_.assign(nb + 1, 0);
  std::vector<int> scalar_entry(e.col_row.size());
  for (int j = 0; j < nb; ++j) {
    for (int q = e.col_ptr[j]; q < e.col_ptr[j + 1]; ++q) {
      const int b = e.col_row[q];
      scalar_entry[q] = static_cast<int>(col_row_.size());
      for (int pos = block_start_[b]; pos < block_start_[b + 1]; ++pos) col_row_.push_back(pos);
    }
    col_ptr_[j + 1] = static_cast<int>(col_row_.size());
    col_value_[j + 1] = col_value_[j] + size(j) * (col_ptr_[j + 1] - col_ptr_[j]);
  }
  row_ptr_ = e.row_ptr;
  row_col_ = e.row_col;
  row_entry_.resize(e.row_entry.size());
  for (std::size_t q = 0; q < row_entry_.size(); ++q) row_entry_[q] = scalar_entry[e.row_entry[q]];
  // Each triplet is added where the factorization of its later block reads it: at the
  // earlier row's place in that block's work space (column: the member of the later row);
  // an entry inside a 2x2 diagonal block also at its mirror.
  std::vector<int> column(nz, -1), offset(nz, 0), mirror(nz, -1);
  std::vector<int> count(nb + 1, 0);
  auto local = [this](int pos) { return pos - block_start_[block_of_[pos]]; };
  for (int t = 0; t < nz; ++t) {
    const int r = irn[t] - 1, c = jcn[t] - 1;
    if (r < 0 || r >= n || c < 0 || c >= n) continue;
    int pr = position_[r], pc = position_[c];
    if (block_of_[pr] > block_of_[pc]) std::swap(pr, pc);
    column[t] = block_of_[pc];
    offset[t] = 2 * pr + local(pc);
    if (pr != pc && block_of_[pr] == block_of_[pc]) mirror[t] = 2 * pc + local(pr);
    ++count[column[t] + 1];
  }
  for (int k = 0; k < nb; ++k) count[k + 1] += count[k];
  scatter_ptr_ = count;
  scatter_triplet_.assign(count[nb], 0);
  scatter_offset_.assign(count[nb], 0);
  scatter_mirror_.assign(count[nb], -1);
  std::vector<int> next(count.begin(), count.end() - 1);
  for (int t = 0; t < nz; ++t) {
    if (column[t] < 0) continue;
    const int q = next[column[t]]++;
    scatter_triplet_[q] = t;
    scatter_offset_[q] = offset[t];
    scatter_mirror_[q] = mirror[t];
  }
}

FactorStatus BlockSymbolic::factorize(const double* a, double* dinv, double* lx,
                                      double* work) const {
  FactorStatus status;
  const int nb = blocks();
  double* y = work;  // 2 values (the columns of the block being factorized) per position
  for (int k = 0; k < nb; ++k) {
    for (int q = scatter_ptr_[k]; q < scatter_ptr_[k + 1]; ++q) {
      const double v = a[scatter_triplet_[q]];
      y[scatter_offset_[q]] += v;
      if (scatter_mirror_[q] >= 0) y[scatter_mirror_[q]] += v;
    }
    const int k0 = block_start_[k], sk = block_start_[k + 1] - k0;
    double d[4] = {y[2 * k0], y[2 * k0 + 1], 0.0, 0.0};
    y[2 * k0] = y[2 * k0 + 1] = 0.0;
    if (sk == 2) {
      d[2] = y[2 * k0 + 2], d[3] = y[2 * k0 + 3];
      y[2 * k0 + 2] = y[2 * k0 + 3] = 0.0;
    }
    for (int e = row_ptr_[k]; e < row_ptr_[k + 1]; ++e) {
      const int j = row_col_[e], first = row_entry_[e];
      const int j0 = block_start_[j], sj = block_start_[j + 1] - j0;
      double yj[4];  // sj x sk, row-major
      for (int a = 0; a < sj; ++a)
        for (int c = 0; c < sk; ++c) yj[sk * a + c] = y[2 * (j0 + a) + c], y[2 * (j0 + a) + c] = 0.0;
      const int start = col_ptr_[j], count = first - start;
      double* lj = lx + col_value_[j];
      const int* rows = col_row_.data() + start;
      double* lk = lj + sj * count;
      const double* dj = dinv + 4 * j;
      if (sj == 1 && sk == 1) eliminate<1, 1>(yj, y, rows, count, lj, lk, dj, d);
      else if (sj == 1) eliminate<1, 2>(yj, y, rows, count, lj, lk, dj, d);
      else if (sk == 1) eliminate<2, 1>(yj, y, rows, count, lj, lk, dj, d);
      else eliminate<2, 2>(yj, y, rows, count, lj, lk, dj, d);
    }
    double* di = dinv + 4 * k;
    if (sk == 1) {
      if (d[0] == 0.0 || !std::isfinite(d[0])) {
        status.zero_pivot = k;
        return status;
      }
      di[0] = 1.0 / d[0];
      di[1] = di[2] = di[3] = 0.0;
      if (d[0] < 0.0) ++status.negative_pivots;
    } else {
      const double off = 0.5 * (d[1] + d[2]);
      const double det = d[0] * d[3] - off * off;
      if (det == 0.0 || !std::isfinite(det)) {
        status.zero_pivot = k;
        return status;
      }
      di[0] = d[3] / det;
      di[1] = di[2] = -off / det;
      di[3] = d[0] / det;
      // Eigenvalues of [d0 off; off d3]: opposite signs if det < 0, else the sign of d0.
      status.negative_pivots += det < 0.0 ? 1 : (d[0] < 0.0 ? 2 : 0);
    }
  }
  status.ok = true;
  return status;
}

FactorView BlockSymbolic::view(const double* dinv, const double* lx) const {
  FactorView f;
  f.n = n_;
  f.blocks = blocks();
  f.order = order_.data();
  f.block_start = block_start_.data();
  f.col_ptr = col_ptr_.data();
  f.col_row = col_row_.data();
  f.col_value = col_value_.data();
  f.dinv = dinv;
  f.lx = lx;
  return f;
}

void solve(const FactorView& f, double* rhs, double* work) {
  double* x = work;
  for (int pos = 0; pos < f.n; ++pos) x[pos] = rhs[f.order[pos]];
  for (int j = 0; j < f.blocks; ++j) {  // L z = P b
    const int j0 = f.block_start[j], sj = f.block_start[j + 1] - j0;
    const double* l = f.lx + f.col_value[j];
    const int* rows = f.col_row + f.col_ptr[j];
    const int count = f.col_ptr[j + 1] - f.col_ptr[j];
    if (sj == 1) {
      const double x0 = x[j0];
      for (int e = 0; e < count; ++e) x[rows[e]] -= l[e] * x0;
    } else {
      const double x0 = x[j0], x1 = x[j0 + 1];
      for (int e = 0; e < count; ++e) x[rows[e]] -= l[2 * e] * x0 + l[2 * e + 1] * x1;
    }
  }
  for (int j = 0; j < f.blocks; ++j) {  // D w = z
    const int j0 = f.block_start[j];
    const double* d = f.dinv + 4 * j;
    if (f.block_start[j + 1] - j0 == 1) {
      x[j0] *= d[0];
    } else {
      const double x0 = x[j0], x1 = x[j0 + 1];
      x[j0] = d[0] * x0 + d[1] * x1;
      x[j0 + 1] = d[2] * x0 + d[3] * x1;
    }
  }
  for (int j = f.blocks - 1; j >= 0; --j) {  // L^T (P x) = w
    const int j0 = f.block_start[j], sj = f.block_start[j + 1] - j0;
    const double* l = f.lx + f.col_value[j];
    const int* rows = f.col_row + f.col_ptr[j];
    const int count = f.col_ptr[j + 1] - f.col_ptr[j];
    if (sj == 1) {
      double x0 = x[j0];
      for (int e = 0; e < count; ++e) x0 -= l[e] * x[rows[e]];
      x[j0] = x0;
    } else {
      double x0 = x[j0], x1 = x[j0 + 1];
      for (int e = 0; e < count; ++e) {
        x0 -= l[2 * e] * x[rows[e]];
        x1 -= l[2 * e + 1] * x[rows[e]];
      }
      x[j0] = x0;
      x[j0 + 1] = x1;
    }
  }
  for (int pos = 0; pos < f.n; ++pos) rhs[f.order[pos]] = x[pos];
}

}  // namespace unthrottled::kkt
