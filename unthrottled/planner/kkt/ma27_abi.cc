#include "unthrottled/planner/kkt/ma27_abi.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <vector>

#include "unthrottled/planner/kkt/sparse_ldl.h"

namespace {

using unthrottled::kkt::SymbolicLdl;
using unthrottled::kkt::SymmetricCsc;

// IKEEP after MA27AD: the order (n), then a stamp (2 ints) naming this analysis. IW after
// MA27BD: a header, the order (n), Lp (n + 1), Li (factor nonzeros). A after MA27BD: the NZ input values, D (n), Lx (factor nonzeros).
constexpr int kMagic = 0x4c444c54;  // "LDLT"
constexpr int kHeader = 4;          // magic, n, factor nonzeros, offset of D in A

long iw_needed(int n, int lnz) { return kHeader + n + (n + 1) + static_cast<long>(lnz); }
long a_needed(int n, int nz, int lnz) { return static_cast<long>(nz) + n + lnz; }

struct Timer {
  explicit Timer(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Timer() {
    *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

// The pattern and symbolic factorization of an analysis, kept per thread between MA27BD
// calls (building them is half the cost of a factorization): a cache found by the stamp
// MA27AD leaves in IKEEP, never the only copy of anything.
struct Analysis {
  long long stamp;
  SymmetricCsc pattern;
  SymbolicLdl symbolic;
};

long long read_stamp(const int* ikeep, int n) {
  return static_cast<long long>(static_cast<unsigned>(ikeep[n])) << 32 |
         static_cast<unsigned>(ikeep[n + 1]);
}

const Analysis& analysis(int n, int nz, const int* irn, const int* icn, const int* ikeep) {
  constexpr std::size_t kKept = 4;  // e.g. the main and the restoration phase's systems
  thread_local std::vector<std::unique_ptr<Analysis>> kept;
  const long long stamp = read_stamp(ikeep, n);
  for (const auto& a : kept) {
    if (a->stamp == stamp) return *a;
  }
  SymmetricCsc pattern(n, nz, irn, icn);
  SymbolicLdl symbolic(pattern, ikeep);
  if (kept.size() == kKept) kept.erase(kept.begin());
  kept.push_back(
      std::make_unique<Analysis>(Analysis{stamp, std::move(pattern), std::move(symbolic)}));
  return *kept.back();
}

}  // namespace

namespace unthrottled::kkt {
Ma27Counters& ma27_counters() {
  thread_local Ma27Counters counters;
  return counters;
}
}  // namespace unthrottled::kkt

extern "C" {

void unthrottled_ma27id(int* icntl, double* cntl) {
  std::fill_n(icntl, 30, 0);
  icntl[0] = 6;  // error and diagnostic streams, as MA27ID; never written to here
  icntl[1] = 6;
  std::fill_n(cntl, 5, 0.0);
  cntl[0] = 0.1;
  cntl[1] = 1.0;
}

void unthrottled_ma27ad(int* n, int* nz, const int* irn, const int* icn, int*, int*, int* ikeep,
                        int*, int* nsteps, int*, int*, double*, int* info, double* ops) {
  ++unthrottled::kkt::ma27_counters().analyses;
  std::fill_n(info, 20, 0);
  const SymmetricCsc a(*n, *nz, irn, icn);
  if (a.ignored() > 0) {  // MA27's warning for out-of-range indices
    info[0] = 1;
    info[1] = a.ignored();
  }
  if (!unthrottled::kkt::amd_order(a, ikeep)) {
    info[0] = -1;
    return;
  }
  static std::atomic<long long> analyses{0};
  const long long stamp = ++analyses;
  ikeep[*n] = static_cast<int>(static_cast<unsigned long long>(stamp) >> 32);
  ikeep[*n + 1] = static_cast<int>(stamp & 0xffffffff);
  const SymbolicLdl symbolic(a, ikeep);
  const int lnz = symbolic.factor_nonzeros();
  info[4] = static_cast<int>(a_needed(*n, *nz, lnz));  // NRLNEC
  info[5] = static_cast<int>(iw_needed(*n, lnz));      // NIRNEC
  info[6] = info[4];
  info[7] = info[5];
  *nsteps = 1;
  *ops = 0.0;
  for (int k = 0; k < *n; ++k) *ops += static_cast<double>(symbolic.lnz[k]) * symbolic.lnz[k];
}

void unthrottled_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la,
                        int* iw, int* liw, int* ikeep, int*, int* maxfrt, int*, int*, double*,
                        int* info) {
  unthrottled::kkt::Ma27Counters& counters = unthrottled::kkt::ma27_counters();
  ++counters.factorizations;
  const Timer timer(&counters.factor_seconds);
  std::fill_n(info, 20, 0);
  const Analysis& kept = analysis(*n, *nz, irn, icn, ikeep);
  const SymmetricCsc& pattern = kept.pattern;
  const SymbolicLdl& symbolic = kept.symbolic;
  const int* perm = ikeep;
  const int lnz = symbolic.factor_nonzeros();
  counters.factor_nonzeros = lnz;
  iw[0] = 0;  // no usable factor unless this call succeeds
  if (*liw < iw_needed(*n, lnz)) {
    info[0] = -3;
    info[1] = static_cast<int>(iw_needed(*n, lnz));
    return;
  }
  if (*la < a_needed(*n, *nz, lnz)) {
    info[0] = -4;
    info[1] = static_cast<int>(a_needed(*n, *nz, lnz));
    return;
  }
  std::vector<double> ax;
  pattern.values(a, &ax);  // read A(1..NZ) before the factor overwrites what follows it
  int* lp = iw + kHeader + *n;
  int* li = lp + *n + 1;
  double* d = a + *nz;
  double* lx = d + *n;
  const unthrottled::kkt::FactorStatus status =
      unthrottled::kkt::factorize(pattern, ax, perm, symbolic, li, lx, d);
  if (!status.ok) {  // Ipopt then regularizes the matrix and factorizes again
    ++counters.zero_pivots;
    info[0] = -5;
    info[1] = status.zero_pivot + 1;
    return;
  }
  iw[0] = kMagic;
  iw[1] = *n;
  iw[2] = lnz;
  iw[3] = *nz;
  std::copy_n(perm, *n, iw + kHeader);
  std::copy(symbolic.lp.begin(), symbolic.lp.end(), lp);
  *maxfrt = *n;  // so W in MA27CD has room for a permuted right-hand side
  info[14] = status.negative_pivots;
}

void unthrottled_ma27cd(int* n, double* a, int*, int* iw, int*, double* w, int*, double* rhs,
                        int*, int*, int*, double*) {
  if (iw[0] != kMagic || iw[1] != *n) return;  // no factor: leave RHS as it is
  unthrottled::kkt::Ma27Counters& counters = unthrottled::kkt::ma27_counters();
  ++counters.solves;
  const Timer timer(&counters.solve_seconds);
  const int* perm = iw + kHeader;
  const int* lp = perm + *n;
  const int* li = lp + *n + 1;
  const double* d = a + iw[3];
  const double* lx = d + *n;
  unthrottled::kkt::solve(*n, perm, lp, li, lx, d, rhs, w);
}

}  // extern "C"
