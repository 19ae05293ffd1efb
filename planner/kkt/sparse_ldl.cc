#include "unthrottled/planner/kkt/sparse_ldl.h"

#include <algorithm>
#include <stdexcept>

extern "C" {
#include <suitesparse/amd.h>
#include <suitesparse/camd.h>
#include <suitesparse/ldl.h>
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
  // Triplets without an entry (or a transposed one) add to a sink one past the entries, so
  // values() runs without a branch per triplet.
  const int sink = static_cast<int>(ai_.size());
  for (int& s : slot_) s = s < 0 ? sink : s;
  for (int& s : mirror_) s = s < 0 ? sink : s;
}

void SymmetricCsc::values(const double* triplet_values, std::vector<double>* ax) const {
  ax->assign(ai_.size() + 1, 0.0);
  double* x = ax->data();
  const int nz = static_cast<int>(slot_.size());
  for (int t = 0; t < nz; ++t) {  // per entry, the triplets' sum in triplet order
    x[slot_[t]] += triplet_values[t];
    x[mirror_[t]] += triplet_values[t];
  }
  ax->pop_back();
}

bool amd_order(const SymmetricCsc& a, int* perm) {
  double control[AMD_CONTROL], info[AMD_INFO];
  amd_defaults(control);
  const int status = ::amd_order(a.n(), a.ap(), a.ai(), perm, control, info);
  return status == AMD_OK || status == AMD_OK_BUT_JUMBLED;
}

bool constrained_order(const SymmetricCsc& a, const int* set, int* perm) {
  double control[CAMD_CONTROL], info[CAMD_INFO];
  camd_defaults(control);
  const int status = ::camd_order(a.n(), a.ap(), a.ai(), perm, control, info, set);
  return status == CAMD_OK || status == CAMD_OK_BUT_JUMBLED;
}

SymbolicLdl::SymbolicLdl(const SymmetricCsc& a, const int* perm)
    : lp(a.n() + 1), parent(a.n()), lnz(a.n()), pinv(a.n()) {
  std::vector<int> flag(a.n());
  ldl_symbolic(a.n(), const_cast<int*>(a.ap()), const_cast<int*>(a.ai()), lp.data(),
               parent.data(), lnz.data(), flag.data(), const_cast<int*>(perm), pinv.data());
}

// SuiteSparse LDL's ldl_perm, ldl_lsolve, ldl_dsolve, ldl_ltsolve and ldl_permt, operation for
// operation (the same x bit for bit), with each column's x_j held in a register: ldl_lsolve
// reads X[j] again after every store through Li, which may alias it in C, not here (Li is
// strictly below the diagonal): faster back-solves, the same bits (bench_planner
// backsolve_ms; docs/results.md).
void solve(int n, const int* perm, const int* lp, const int* li, const double* lx,
           const double* d, double* rhs, double* work) {
  for (int k = 0; k < n; ++k) work[k] = rhs[perm[k]];
  for (int j = 0; j < n; ++j) {  // L y = P b
    const double yj = work[j];
    const int end = lp[j + 1];
    for (int p = lp[j]; p < end; ++p) work[li[p]] -= lx[p] * yj;
  }
  for (int j = 0; j < n; ++j) work[j] /= d[j];  // D z = y
  for (int j = n - 1; j >= 0; --j) {  // L^T w = z
    double wj = work[j];
    const int end = lp[j + 1];
    for (int p = lp[j]; p < end; ++p) wj -= lx[p] * work[li[p]];
    work[j] = wj;
  }
  for (int k = 0; k < n; ++k) rhs[perm[k]] = work[k];  // x = P^T w
}

namespace {
std::vector<int> amd_or_throw(const SymmetricCsc& a) {
  std::vector<int> perm(a.n());
  if (!amd_order(a, perm.data())) throw std::runtime_error("kkt: AMD ordering failed");
  return perm;
}
}  // namespace

LdlAnalysis::LdlAnalysis(int n, int nz, const int* irn, const int* jcn)
    : irn(irn, irn + nz),
      jcn(jcn, jcn + nz),
      pattern(n, nz, irn, jcn),
      perm(amd_or_throw(pattern)),
      symbolic(pattern, perm.data()),
      schedule(pattern, perm.data(), symbolic) {}

std::shared_ptr<const LdlAnalysis> LdlAnalyses::analysis(int n, int nz, const int* irn,
                                                         const int* jcn) {
  constexpr std::size_t kKept = 4;  // e.g. a few problems solved in turn (both Hermite-Simpson forms)
  for (const auto& a : kept_) {
    if (a->pattern.n() == n && static_cast<int>(a->irn.size()) == nz &&
        std::equal(irn, irn + nz, a->irn.data()) && std::equal(jcn, jcn + nz, a->jcn.data()))
      return a;
  }
  auto analysis = std::make_shared<const LdlAnalysis>(n, nz, irn, jcn);
  if (kept_.size() == kKept) kept_.erase(kept_.begin());
  kept_.push_back(analysis);
  return analysis;
}

SparseLdl::SparseLdl(int n, int nz, const int* irn, const int* jcn)
    : analysis_(n, nz, irn, jcn), lx_(analysis_.symbolic.factor_nonzeros()), d_(n), work_(n) {}

FactorStatus SparseLdl::factorize(const double* triplet_values, double pivot_floor) {
  return analysis_.schedule.factorize(triplet_values, lx_.data(), d_.data(), &y_, &upper_,
                                      pivot_floor);
}

void SparseLdl::solve(double* rhs) {
  kkt::solve(analysis_.pattern.n(), analysis_.perm.data(), analysis_.symbolic.lp.data(),
             analysis_.schedule.row_indices().data(), lx_.data(), d_.data(), rhs, work_.data());
}

}  // namespace unthrottled::kkt
