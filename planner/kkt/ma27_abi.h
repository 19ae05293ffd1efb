// MA27's Fortran calling convention (MA27ID/AD/BD/CD) over the sparse LDL^T of sparse_ldl.h,
// so Ipopt's MA27 interface (linear_solver ma27, fed through its HSL loader) factors its KKT
// systems with it. The factors live in the caller's IKEEP, IW and A arrays, as with MA27;
// the settings, counters and kept analyses of a solve come from the Ma27Scope it runs in.
#pragma once

#include <memory>

#include "unthrottled/planner/ldl_report.h"

namespace unthrottled::kkt {

/// The analyses MA27AD made (pattern, symbolic factorization, numeric schedule), found by
/// the triplets' pattern, for MA27BD (building them is half the cost of a factorization)
/// and for the next solve of the same pattern (a warm re-plan): a cache of the last few,
/// never the only copy of anything (MA27BD rebuilds a dropped one in IKEEP's order). Owned
/// by whoever calls Ipopt (a Planner's workspace, kept over its solves).
class Ma27Analyses {
 public:
  Ma27Analyses();
  ~Ma27Analyses();
  Ma27Analyses(Ma27Analyses&&) noexcept;
  Ma27Analyses& operator=(Ma27Analyses&&) noexcept;

  struct Kept;  ///< the analyses (ma27_abi.cc)
  Kept& kept() { return *kept_; }

 private:
  std::unique_ptr<Kept> kept_;
};

/// What the MA27 entry points work with during one solve: the caller's analyses, the
/// static pivot floor (LdlSchedule::factorize's pivot_floor), an observer and the counters
/// they add to. With a floor > 0 every matrix but a least-squares multiplier system
/// [D J^T; J 0] (factored exactly, in the order that eliminates its zero block last) is
/// factored once, in AMD's order, with each pivot |d_k| <= floor max_i |A(i,k)| raised to
/// +-floor max_i |A(i,k)|, and its inertia reported, instead of a zero pivot being reported
/// singular for Ipopt to regularize; Ipopt's iterative refinement against the unperturbed
/// matrix removes the perturbation's error. 0: no perturbation, and the factors are
/// SuiteSparse ldl_numeric's bit for bit.
struct Ma27Context {
  Ma27Analyses* analyses = nullptr;
  double pivot_floor = 0.0;
  const KktObserver* observer = nullptr;  ///< null or empty: none
  KktCounters* counters = nullptr;        ///< null: not counted
};

/// Binds `context` to the MA27 entry points called on this thread while the scope lives
/// (the binding before it is restored after). The one per-thread state of planner/kkt:
/// Ipopt 3.11 hands MA27 only arrays, and its public headers (the Debian package's
/// /usr/include/coin) declare no class through which a solver could be given context.
/// Without a scope the entry points keep nothing: no floor, no observer, no counters, and
/// each MA27BD rebuilds its analysis in IKEEP's order.
class Ma27Scope {
 public:
  explicit Ma27Scope(const Ma27Context& context);
  ~Ma27Scope();
  Ma27Scope(const Ma27Scope&) = delete;
  Ma27Scope& operator=(const Ma27Scope&) = delete;

 private:
  Ma27Context context_;
  const Ma27Context* previous_;
};

/// The floor to set: sqrt of the machine epsilon (PARDISO's choice: the perturbation's
/// error and the round-off of L's 1/floor growth are then both ~1e-8 relative).
inline constexpr double kStaticPivotFloor = 1e-8;
}  // namespace unthrottled::kkt

extern "C" {

/// Defaults: ICNTL(1..30), CNTL(1..5). None is used: there is no pivoting, so MA27's pivot
/// threshold CNTL(1) (Ipopt's ma27_pivtol) has no effect.
void unthrottled_ma27id(int* icntl, double* cntl);
/// Analysis: AMD order into IKEEP; INFO(5), INFO(6) = the A and IW lengths MA27BD will need.
void unthrottled_ma27ad(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw,
                        int* ikeep, int* iw1, int* nsteps, int* iflag, int* icntl, double* cntl,
                        int* info, double* ops);
/// Factorization of the values in A(1..NZ) in the order of IKEEP; the factor goes to A and
/// IW. INFO(1): 0 ok, -3/-4 IW/A too short (INFO(2) = length needed), -5 singular: a zero
/// pivot (INFO(2) = its step); INFO(15) = number of negative eigenvalues (of the perturbed
/// matrix under a static pivot floor).
void unthrottled_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la,
                        int* iw, int* liw, int* ikeep, int* nsteps, int* maxfrt, int* iw1,
                        int* icntl, double* cntl, int* info);
/// Solve with the factor in A and IW: RHS in, solution out; W holds MAXFRT (= N) doubles.
void unthrottled_ma27cd(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt,
                        double* rhs, int* iw1, int* nsteps, int* icntl, double* cntl);
}
