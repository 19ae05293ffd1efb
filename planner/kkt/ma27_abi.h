// MA27's Fortran calling convention (MA27ID/AD/BD/CD) over the sparse LDL^T of sparse_ldl.h,
// so Ipopt's MA27 interface (linear_solver ma27, fed through its HSL loader) factors its KKT
// systems with it. The state lives in the caller's IKEEP, IW and A arrays, as with MA27
// (a per-thread cache spares MA27BD rebuilding the pattern it analysed).
#pragma once

#include <functional>

namespace unthrottled::kkt {
/// What the MA27 entry points did on this thread since the last reset (for benchmarks).
struct Ma27Counters {
  long analyses = 0, factorizations = 0, zero_pivots = 0, solves = 0;
  long reorderings = 0;  ///< factorizations retried in the zero-diagonal-last order
  long perturbed_factorizations = 0;  ///< factorizations run with a static pivot floor
  long perturbed_pivots = 0;          ///< pivots raised to the floor in those
  double factor_seconds = 0.0, solve_seconds = 0.0;
  long factor_nonzeros = 0;  ///< strictly lower entries of L in the last factorization
};
Ma27Counters& ma27_counters();

/// A matrix as MA27BD receives it: order n, nz triplets (1-based rows irn, columns icn,
/// either triangle, duplicates summed) and their values.
struct KktMatrixView {
  int n = 0, nz = 0;
  const int* irn = nullptr;
  const int* icn = nullptr;
  const double* values = nullptr;
};
/// Called with every matrix MA27BD is about to factorize on this thread (tests and tools
/// that need Ipopt's KKT matrices); an empty function (the default) for none.
void set_factorization_observer(std::function<void(const KktMatrixView&)> observer);

/// Static pivot perturbation in MA27BD on this thread (LdlSchedule::factorize's
/// pivot_floor). A per-thread setting because MA27's calling convention carries no context
/// for Ipopt to pass on: IpoptSolver sets it for one solve and restores it after. With a floor > 0 every matrix but a least-squares multiplier system
/// [D J^T; J 0] (factored exactly, in the order that eliminates its zero block last) is
/// factored once, in AMD's order, with each pivot |d_k| <= floor max_i |A(i,k)| raised to
/// +-floor max_i |A(i,k)|, and its inertia reported, instead of a zero pivot being reported
/// singular for Ipopt to regularize; Ipopt's iterative refinement against the unperturbed
/// matrix removes the perturbation's error. 0 (the default): no perturbation, and the
/// factors are SuiteSparse ldl_numeric's bit for bit.
void set_static_pivot_floor(double floor);
double static_pivot_floor();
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
