#include "unthrottled/planner/kkt/ma27_abi.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/planner/kkt/sparse_ldl.h"

namespace {

using unthrottled::kkt::BlockSymbolic;
using unthrottled::kkt::SymmetricCsc;

// IKEEP after MA27AD: a stamp (2 ints) naming the analysis. IW after MA27BD: a header, then
// the factor's index arrays (FactorView: order, block starts, column pointers, column rows,
// column value offsets). A after MA27BD: the NZ input values, D^-1 (4 per block), L.
constexpr int kMagic = 0x4c444c54;  // "LDLT"
constexpr int kHeader = 5;          // magic, n, blocks, entries, nz

long iw_needed(const BlockSymbolic& s) {
  return kHeader + s.n() + 3L * (s.blocks() + 1) + static_cast<long>(s.entries());
}
long a_needed(const BlockSymbolic& s, int nz) {
  return static_cast<long>(nz) + 4L * s.blocks() + static_cast<long>(s.values());
}

struct Timer {
  explicit Timer(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Timer() {
    *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

// An analysed pattern, kept per thread: the planner solves many problems of one layout
// (re-plans, campaigns), and each Ipopt run analyses the same pattern again. The pairing of
// the pivots and the symbolic factorization are made at the first factorization (they need
// the values) and kept; a zero pivot under a pairing made from another matrix (Ipopt's
// first system, for the multipliers, has no zero variable diagonals) pairs again from the
// matrix at hand. This is a cache, never the only copy of a factor (that lives in IW and A).
struct Analysis {
  long long stamp = 0;
  int n = 0, nz = 0;
  std::vector<int> irn, icn;
  SymmetricCsc pattern;
  std::optional<BlockSymbolic> symbolic;
  std::vector<char> paired_zeros;  ///< the zero diagonals the pairing was made for
  int pairings = 0;
  std::vector<double> work;  ///< 2 per row, zero between factorizations
};

constexpr std::size_t kKept = 8;  // patterns of a few problem layouts and their restorations
constexpr int kMaxPairings = 3;

std::vector<std::unique_ptr<Analysis>>& kept_analyses() {
  thread_local std::vector<std::unique_ptr<Analysis>> kept;
  return kept;
}

long long next_stamp() {
  static std::atomic<long long> stamps{0};
  return ++stamps;
}

void write_stamp(int* ikeep, long long stamp) {
  ikeep[0] = static_cast<int>(static_cast<unsigned long long>(stamp) >> 32);
  ikeep[1] = static_cast<int>(stamp & 0xffffffff);
}
long long read_stamp(const int* ikeep) {
  return static_cast<long long>(static_cast<unsigned>(ikeep[0])) << 32 |
         static_cast<unsigned>(ikeep[1]);
}

// The analysis of this pattern: found by stamp, else by the pattern itself, else new.
Analysis& analysis(int n, int nz, const int* irn, const int* icn, const int* ikeep) {
  auto& kept = kept_analyses();
  const long long stamp = ikeep ? read_stamp(ikeep) : -1;
  auto found = std::find_if(kept.begin(), kept.end(), [&](const auto& a) {
    return a->stamp == stamp ||
           (a->n == n && a->nz == nz && std::equal(irn, irn + nz, a->irn.begin()) &&
            std::equal(icn, icn + nz, a->icn.begin()));
  });
  if (found == kept.end()) {
    if (kept.size() == kKept) kept.erase(kept.begin());
    kept.push_back(std::make_unique<Analysis>(Analysis{next_stamp(), n, nz, {irn, irn + nz},
                                                       {icn, icn + nz}, SymmetricCsc(n, nz, irn, icn),
                                                       {}, {}, 0, {}}));
    ++unthrottled::kkt::ma27_counters().analyses;
    return *kept.back();
  }
  std::rotate(found, found + 1, kept.end());  // most recently used last
  return *kept.back();
}

// Pairs the pivots for these values (with the zero diagonals of earlier pairings too); false
// if that would pair for the same zeros again.
bool pair_pivots(Analysis& a, const double* values) {
  std::vector<double> ax;
  a.pattern.values(values, &ax);
  std::vector<char> zero = unthrottled::kkt::zero_diagonals(a.pattern, ax);
  if (!a.paired_zeros.empty())
    for (int r = 0; r < a.n; ++r) zero[r] = zero[r] || a.paired_zeros[r];
  if (zero == a.paired_zeros) return false;
  a.symbolic.emplace(a.n, a.nz, a.irn.data(), a.icn.data(),
                     unthrottled::kkt::choose_pivots(a.pattern, ax, zero));
  a.paired_zeros = std::move(zero);
  a.work.assign(2 * a.n, 0.0);
  ++a.pairings;
  ++unthrottled::kkt::ma27_counters().pairings;
  return true;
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
  std::fill_n(info, 20, 0);
  const Analysis& a = analysis(*n, *nz, irn, icn, nullptr);
  if (a.pattern.ignored() > 0) {  // MA27's warning for out-of-range indices
    info[0] = 1;
    info[1] = a.pattern.ignored();
  }
  write_stamp(ikeep, a.stamp);
  // Array lengths: exact once a factorization has fixed the pivots, else an estimate
  // (MA27BD asks for more if it falls short, and Ipopt provides it).
  const long need_a = a.symbolic ? a_needed(*a.symbolic, *nz) : *nz + 4L * *n + 4L * *nz;
  const long need_iw = a.symbolic ? iw_needed(*a.symbolic) : kHeader + 4L * *n + 3 + 2L * *nz;
  info[4] = static_cast<int>(need_a);   // NRLNEC
  info[5] = static_cast<int>(need_iw);  // NIRNEC
  info[6] = info[4];
  info[7] = info[5];
  *nsteps = 1;
  *ops = a.symbolic ? 2.0 * a.symbolic->values() : 0.0;
}

void unthrottled_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la,
                        int* iw, int* liw, int* ikeep, int*, int* maxfrt, int*, int*, double*,
                        int* info) {
  unthrottled::kkt::Ma27Counters& counters = unthrottled::kkt::ma27_counters();
  ++counters.factorizations;
  const Timer timer(&counters.factor_seconds);
  std::fill_n(info, 20, 0);
  iw[0] = 0;  // no usable factor unless this call succeeds
  Analysis& kept = analysis(*n, *nz, irn, icn, ikeep);
  write_stamp(ikeep, kept.stamp);
  if (!kept.symbolic) pair_pivots(kept, a);
  for (;;) {
    const BlockSymbolic& s = *kept.symbolic;
    counters.factor_entries = s.entries();
    counters.pivot_pairs = s.pairs();
    if (*liw < iw_needed(s)) {
      info[0] = -3;
      info[1] = static_cast<int>(iw_needed(s));
      return;
    }
    if (*la < a_needed(s, *nz)) {
      info[0] = -4;
      info[1] = static_cast<int>(a_needed(s, *nz));
      return;
    }
    double* dinv = a + *nz;
    double* lx = dinv + 4 * s.blocks();
    const unthrottled::kkt::FactorStatus status = s.factorize(a, dinv, lx, kept.work.data());
    if (status.ok) {
      iw[0] = kMagic;
      iw[1] = *n;
      iw[2] = s.blocks();
      iw[3] = s.entries();
      iw[4] = *nz;
      int* out = iw + kHeader;
      for (const std::vector<int>* v : {&s.order(), &s.block_start(), &s.col_ptr(), &s.col_row(), &s.col_value()})
        out = std::copy(v->begin(), v->end(), out);
      *maxfrt = *n;  // so W in MA27CD has room for the permuted right-hand side
      info[14] = status.negative_pivots;
      return;
    }
    ++counters.zero_pivots;
    if (kept.pairings >= kMaxPairings || !pair_pivots(kept, a)) {
      info[0] = -5;  // Ipopt then regularizes and factorizes again
      info[1] = status.zero_pivot + 1;
      return;
    }
  }
}

void unthrottled_ma27cd(int* n, double* a, int*, int* iw, int*, double* w, int*, double* rhs,
                        int*, int*, int*, double*) {
  if (iw[0] != kMagic || iw[1] != *n) return;  // no factor: leave RHS as it is
  unthrottled::kkt::Ma27Counters& counters = unthrottled::kkt::ma27_counters();
  ++counters.solves;
  const Timer timer(&counters.solve_seconds);
  const int blocks = iw[2], entries = iw[3], nz = iw[4];
  unthrottled::kkt::FactorView f;
  f.n = *n;
  f.blocks = blocks;
  f.order = iw + kHeader;
  f.block_start = f.order + *n;
  f.col_ptr = f.block_start + blocks + 1;
  f.col_row = f.col_ptr + blocks + 1;
  f.col_value = f.col_row + entries;
  f.dinv = a + nz;
  f.lx = f.dinv + 4 * blocks;
  unthrottled::kkt::solve(f, rhs, w);
}

}  // extern "C"
