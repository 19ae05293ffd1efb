#include "unthrottled/planner/kkt/ma27_abi.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "unthrottled/planner/kkt/sparse_ldl.h"

namespace {

using unthrottled::kkt::LdlSchedule;
using unthrottled::kkt::SymbolicLdl;
using unthrottled::kkt::SymmetricCsc;

// IKEEP after MA27AD: the order (n). IW after MA27BD: a header, the order (n), Lp (n + 1),
// Li (factor nonzeros). A after MA27BD: the NZ input values, D (n), Lx (factor nonzeros).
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

// An elimination order with its symbolic factorization and numeric schedule.
struct Ordering {
  std::vector<int> perm;
  SymbolicLdl symbolic;
  LdlSchedule schedule;
};

// The pattern and symbolic factorization of an analysis (Ma27Analyses), with the scratch
// arrays of the numeric step, found by the triplets' pattern (`irn`, `icn`, which MA27AD and
// MA27BD both receive). MA27AD given a pattern it analysed before reuses its AMD order `perm`.
// `zero_last` is the constrained order (zero_diagonal_last_order) of the last matrix whose
// AMD order met a zero pivot, for its set of zero-diagonal and dense rows; `ax` holds that
// matrix's values (assembled only for that test).
struct Analysis {
  std::vector<int> irn, icn, perm;
  SymmetricCsc pattern;
  SymbolicLdl symbolic;
  LdlSchedule schedule;
  std::vector<double> y, upper;  ///< the schedules' scratch arrays
  std::vector<double> ax;
  std::vector<int> zero_set;
  bool zero_set_tried = false;
  std::unique_ptr<Ordering> zero_last;  ///< null: CAMD failed or its order costs too much
  // The entry (CSC index, its column) that last showed a matrix of this pattern not to be
  // [D J^T; J 0], tested first on the next zero pivot from its few triplets (entry_first,
  // entry_triplet: per entry its triplets; diagonal: per column its entry or -1).
  int witness = -1, witness_column = -1;
  std::vector<int> entry_first, entry_triplet, diagonal;
};

using AnalysisList = std::vector<std::unique_ptr<Analysis>>;  // most recently made last

}  // namespace

struct unthrottled::kkt::Ma27Analyses::Kept {
  AnalysisList analyses;
};

namespace {

// Keeps the analysis of the pattern (of the triplets irn, icn) with the order in ikeep (n
// entries).
Analysis& keep_analysis(AnalysisList& kept, SymmetricCsc pattern, int nz, const int* irn,
                        const int* icn, const int* ikeep) {
  constexpr std::size_t kKept = 4;  // e.g. the main and the restoration phase's systems
  const int n = pattern.n();
  SymbolicLdl symbolic(pattern, ikeep);
  LdlSchedule schedule(pattern, ikeep, symbolic);
  if (kept.size() == kKept) kept.erase(kept.begin());
  kept.push_back(std::make_unique<Analysis>(Analysis{
      std::vector<int>(irn, irn + nz), std::vector<int>(icn, icn + nz),
      std::vector<int>(ikeep, ikeep + n), std::move(pattern), std::move(symbolic),
      std::move(schedule), {}, {}, {}, {}, false, nullptr, -1, -1, {}, {}, {}}));
  return *kept.back();
}

// The kept analysis of exactly this pattern, or null.
Analysis* known_pattern(const AnalysisList& kept, int n, int nz, const int* irn, const int* icn) {
  for (const auto& a : kept) {
    if (a->pattern.n() == n && static_cast<int>(a->irn.size()) == nz &&
        std::equal(irn, irn + nz, a->irn.data()) && std::equal(icn, icn + nz, a->icn.data()))
      return a.get();
  }
  return nullptr;
}

// The analysis MA27AD left for these triplets; rebuilt in IKEEP's order if the cache has
// dropped it since.
Analysis& analysis(AnalysisList& kept, int n, int nz, const int* irn, const int* icn, const int* ikeep) {
  if (Analysis* known = known_pattern(kept, n, nz, irn, icn)) return *known;
  return keep_analysis(kept, SymmetricCsc(n, nz, irn, icn), nz, irn, icn, ikeep);
}

// Multiplications of a numeric factorization in an order: sum over columns of |L(:,k)|^2.
double factor_operations(const SymbolicLdl& symbolic) {
  double operations = 0.0;
  for (int count : symbolic.lnz) operations += static_cast<double>(count) * count;
  return operations;
}

// Set 1: the rows whose diagonal entry is zero (or absent) in the assembled values ax, and
// the dense rows (AMD's criterion: more than max(16, 10 sqrt(n)) entries; e.g. the final
// time's column in every defect), whose early elimination would fill the whole Schur
// complement.
std::vector<int> zero_diagonal_set(const SymmetricCsc& a, const std::vector<double>& ax,
                                   bool with_dense) {
  const int dense = std::max(16, static_cast<int>(10.0 * std::sqrt(static_cast<double>(a.n()))));
  std::vector<int> set(a.n(), 1);
  for (int c = 0; c < a.n(); ++c) {
    if (with_dense && a.ap()[c + 1] - a.ap()[c] > dense) continue;
    for (int p = a.ap()[c]; p < a.ap()[c + 1]; ++p) {
      if (a.ai()[p] == c && ax[p] != 0.0) set[c] = 0;
    }
  }
  return set;
}

// Whether the matrix is [D J^T; J 0] with D diagonal, rows split by `zero` (1: the zero
// block): no nonzero entry couples two rows of D or two rows of the zero block. If not, the
// first such entry and its column are kept as the pattern's witness.
bool is_diagonal_saddle_point(Analysis& kept, const std::vector<int>& zero) {
  const SymmetricCsc& a = kept.pattern;
  for (int c = 0; c < a.n(); ++c) {
    for (int p = a.ap()[c]; p < a.ap()[c + 1]; ++p) {
      const int r = a.ai()[p];
      if (kept.ax[p] != 0.0 && r != c && zero[r] == zero[c]) {
        kept.witness = p;
        kept.witness_column = c;
        return false;
      }
    }
  }
  return true;
}

// Per entry of the pattern, the triplets that add to it, in triplet order; per column, its
// diagonal entry.
void index_entry_triplets(Analysis& kept) {
  const SymmetricCsc& a = kept.pattern;
  const std::vector<int>& entry = a.triplet_entry();
  const std::vector<int>& mirror = a.triplet_mirror();
  const int nz = static_cast<int>(entry.size());
  kept.entry_first.assign(a.nonzeros() + 2, 0);  // + 1: the sink of ignored triplets
  for (int t = 0; t < nz; ++t) {
    ++kept.entry_first[entry[t] + 1];
    ++kept.entry_first[mirror[t] + 1];
  }
  for (int p = 0; p <= a.nonzeros(); ++p) kept.entry_first[p + 1] += kept.entry_first[p];
  kept.entry_triplet.resize(kept.entry_first.back());
  std::vector<int> next(kept.entry_first.begin(), kept.entry_first.end() - 1);
  for (int t = 0; t < nz; ++t) {
    kept.entry_triplet[next[entry[t]]++] = t;
    kept.entry_triplet[next[mirror[t]]++] = t;
  }
  kept.diagonal.assign(a.n(), -1);
  for (int c = 0; c < a.n(); ++c) {
    for (int p = a.ap()[c]; p < a.ap()[c + 1]; ++p) {
      if (a.ai()[p] == c) kept.diagonal[c] = p;
    }
  }
}

// Entry p's value as SymmetricCsc::values() assembles it: its triplets summed from 0.0 in order.
double entry_value(const Analysis& kept, int p, const double* triplet_values) {
  double value = 0.0;
  for (int e = kept.entry_first[p]; e < kept.entry_first[p + 1]; ++e)
    value += triplet_values[kept.entry_triplet[e]];
  return value;
}

// Whether the pattern's witness entry shows, from its own and its two diagonals' triplets,
// that these values are not [D J^T; J 0] (what is_diagonal_saddle_point would find).
bool witness_rules_out_saddle_point(Analysis& kept, const double* triplet_values) {
  if (kept.witness < 0) return false;
  if (kept.entry_first.empty()) index_entry_triplets(kept);
  if (entry_value(kept, kept.witness, triplet_values) == 0.0) return false;
  const auto zero_diagonal = [&](int c) {
    return kept.diagonal[c] < 0 || entry_value(kept, kept.diagonal[c], triplet_values) == 0.0;
  };
  return zero_diagonal(kept.pattern.ai()[kept.witness]) == zero_diagonal(kept.witness_column);
}

// Whether the values are Ipopt's least-squares multiplier system [D J^T; J 0] (the pattern's
// witness spares the full test when it shows not); the full test leaves them in kept.ax.
bool is_least_squares_system(Analysis& kept, const double* triplet_values) {
  if (witness_rules_out_saddle_point(kept, triplet_values)) return false;
  kept.pattern.values(triplet_values, &kept.ax);
  return is_diagonal_saddle_point(kept, zero_diagonal_set(kept.pattern, kept.ax, false));
}

// For a matrix [D J^T; J 0] in kept.ax (is_least_squares_system: Ipopt's least-squares
// multiplier system, D = I), the order that eliminates D's rows first and the zero block's
// last: the Schur complement is then -J D^-1 J^T, negative definite when D > 0 and J has
// full row rank, so every pivot is nonzero without pivoting. Null if CAMD fails or if the
// order costs more than 4x AMD's operations (the landing problems' orders cost less:
// docs/results.md; a prohibitive fill is reported as the zero pivot it was).
const Ordering* zero_diagonal_last_order(Analysis& kept) {
  std::vector<int> set = zero_diagonal_set(kept.pattern, kept.ax, true);
  if (kept.zero_set_tried && set == kept.zero_set) return kept.zero_last.get();
  kept.zero_set_tried = true;
  kept.zero_set = set;
  kept.zero_last.reset();
  std::vector<int> perm(kept.pattern.n());
  if (!unthrottled::kkt::constrained_order(kept.pattern, set.data(), perm.data())) return nullptr;
  SymbolicLdl symbolic(kept.pattern, perm.data());
  constexpr double kMaxOperationsRatio = 4.0;
  if (factor_operations(symbolic) > kMaxOperationsRatio * factor_operations(kept.symbolic))
    return nullptr;
  LdlSchedule schedule(kept.pattern, perm.data(), symbolic);
  kept.zero_last = std::make_unique<Ordering>(
      Ordering{std::move(perm), std::move(symbolic), std::move(schedule)});
  return kept.zero_last.get();
}

}  // namespace

namespace unthrottled::kkt {
Ma27Analyses::Ma27Analyses() : kept_(std::make_unique<Kept>()) {}
Ma27Analyses::~Ma27Analyses() = default;
Ma27Analyses::Ma27Analyses(Ma27Analyses&&) noexcept = default;
Ma27Analyses& Ma27Analyses::operator=(Ma27Analyses&&) noexcept = default;

namespace {
const Ma27Context*& bound_context() {
  thread_local const Ma27Context* context = nullptr;  // Ma27Scope: why per thread
  return context;
}
}  // namespace

Ma27Scope::Ma27Scope(const Ma27Context& context)
    : context_(context), previous_(bound_context()) {
  bound_context() = &context_;
}
Ma27Scope::~Ma27Scope() { bound_context() = previous_; }
}  // namespace unthrottled::kkt

namespace {
// What an entry point works with: the bound context's, or (no Ma27Scope) its own for the
// call: a fresh analysis cache, no floor, no observer, counters nobody reads.
struct Call {
  Call() {
    if (const unthrottled::kkt::Ma27Context* bound = unthrottled::kkt::bound_context()) context = *bound;
    if (context.analyses == nullptr) context.analyses = &own_analyses.emplace();
    if (context.counters == nullptr) context.counters = &own_counters;
  }
  AnalysisList& kept() { return context.analyses->kept().analyses; }
  unthrottled::kkt::Ma27Context context;
  std::optional<unthrottled::kkt::Ma27Analyses> own_analyses;
  unthrottled::KktCounters own_counters;
};
}  // namespace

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
  Call call;
  ++call.context.counters->analyses;
  std::fill_n(info, 20, 0);
  const Analysis* known = known_pattern(call.kept(), *n, *nz, irn, icn);
  if (known == nullptr) {
    SymmetricCsc a(*n, *nz, irn, icn);
    if (!unthrottled::kkt::amd_order(a, ikeep)) {
      info[0] = -1;
      return;
    }
    known = &keep_analysis(call.kept(), std::move(a), *nz, irn, icn, ikeep);
  } else {
    std::copy(known->perm.begin(), known->perm.end(), ikeep);
  }
  if (known->pattern.ignored() > 0) {  // MA27's warning for out-of-range indices
    info[0] = 1;
    info[1] = known->pattern.ignored();
  }
  const SymbolicLdl& symbolic = known->symbolic;
  const int lnz = symbolic.factor_nonzeros();
  info[4] = static_cast<int>(a_needed(*n, *nz, lnz));  // NRLNEC
  info[5] = static_cast<int>(iw_needed(*n, lnz));      // NIRNEC
  info[6] = info[4];
  info[7] = info[5];
  *nsteps = 1;
  *ops = factor_operations(symbolic);
}

void unthrottled_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la,
                        int* iw, int* liw, int* ikeep, int*, int* maxfrt, int*, int*, double*,
                        int* info) {
  Call call;
  unthrottled::KktCounters& counters = *call.context.counters;
  ++counters.factorizations;
  const Timer timer(&counters.factor_seconds);
  std::fill_n(info, 20, 0);
  if (const unthrottled::KktObserver* observer = call.context.observer; observer && *observer)
    (*observer)(unthrottled::KktMatrixView{*n, *nz, irn, icn, a});
  Analysis& kept = analysis(call.kept(), *n, *nz, irn, icn, ikeep);
  iw[0] = 0;  // no usable factor unless this call succeeds
  // AMD's order first; if it meets a zero pivot in a least-squares multiplier system, the
  // order that eliminates its zero block last (any other zero pivot is reported as singular).
  // With a static pivot floor, any other matrix is factored once with the floor instead.
  // The factor goes to A after A(1..NZ), so the values stay readable for both attempts.
  const int* perm = ikeep;
  const SymbolicLdl* symbolic = &kept.symbolic;
  const LdlSchedule* schedule = &kept.schedule;
  const double floor = call.context.pivot_floor;
  const bool perturb = floor > 0.0 && !is_least_squares_system(kept, a);
  if (perturb) ++counters.perturbed_factorizations;
  unthrottled::kkt::FactorStatus status;
  for (int attempt = 0; attempt < (perturb ? 1 : 2); ++attempt) {
    if (attempt == 1) {
      if (!is_least_squares_system(kept, a)) break;  // any other zero pivot is reported
      const Ordering* reordered = zero_diagonal_last_order(kept);
      if (reordered == nullptr) break;
      perm = reordered->perm.data();
      symbolic = &reordered->symbolic;
      schedule = &reordered->schedule;
      ++counters.reorderings;
    }
    const int lnz = symbolic->factor_nonzeros();
    counters.factor_nonzeros = lnz;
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
    double* d = a + *nz;
    double* lx = d + *n;
    if (perturb) {
      status = schedule->factorize(a, lx, d, &kept.y, &kept.upper, floor);
      counters.perturbed_pivots += status.perturbed_pivots;
      break;
    }
    const std::optional<unthrottled::kkt::FactorStatus> leading =
        schedule->leading_zero_pivot(a);
    status = leading ? *leading : schedule->factorize(a, lx, d, &kept.y, &kept.upper);
    if (status.ok) break;
  }
  if (!status.ok) {  // Ipopt then regularizes the matrix and factorizes again
    ++counters.zero_pivots;
    info[0] = -5;
    info[1] = status.zero_pivot + 1;
    return;
  }
  iw[0] = kMagic;
  iw[1] = *n;
  iw[2] = symbolic->factor_nonzeros();
  iw[3] = *nz;
  std::copy_n(perm, *n, iw + kHeader);
  std::copy(symbolic->lp.begin(), symbolic->lp.end(), iw + kHeader + *n);
  const std::vector<int>& li = schedule->row_indices();
  std::copy(li.begin(), li.end(), iw + kHeader + *n + (*n + 1));
  *maxfrt = *n;  // so W in MA27CD has room for a permuted right-hand side
  info[14] = status.negative_pivots;
}

void unthrottled_ma27cd(int* n, double* a, int*, int* iw, int*, double* w, int*, double* rhs,
                        int*, int*, int*, double*) {
  if (iw[0] != kMagic || iw[1] != *n) return;  // no factor: leave RHS as it is
  Call call;
  unthrottled::KktCounters& counters = *call.context.counters;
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
