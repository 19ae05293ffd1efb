// MA27's Fortran calling convention (MA27ID/AD/BD/CD) over the sparse LDL^T of sparse_ldl.h,
// so Ipopt's MA27 interface (linear_solver ma27, fed through its HSL loader) factors its KKT
// systems with it. The factor lives in the caller's IW and A arrays, as with MA27; a
// per-thread cache keeps the analysis of each pattern (pivot pairing, order, symbolic
// factorization) across factorizations and across Ipopt runs on the same layout.
#pragma once

namespace unthrottled::kkt {
/// What the MA27 entry points did on this thread since the last reset (for benchmarks).
struct Ma27Counters {
  long analyses = 0;  ///< patterns analysed anew (not found in the per-thread cache)
  long pairings = 0;  ///< pivot pairings and symbolic factorizations made
  long factorizations = 0, zero_pivots = 0, solves = 0;
  double factor_seconds = 0.0, solve_seconds = 0.0;
  long factor_entries = 0;  ///< scalar rows in L's block columns, last factorization
  long pivot_pairs = 0;     ///< 2x2 pivots of the last factorization
  long mumps_fallbacks = 0;  ///< plans solve_plan solved again with MUMPS (ipopt_solver.cc)
};
Ma27Counters& ma27_counters();
}  // namespace unthrottled::kkt

extern "C" {

/// Defaults: ICNTL(1..30), CNTL(1..5). None is used: the pivots are static, so MA27's pivot
/// threshold CNTL(1) (Ipopt's ma27_pivtol) has no effect.
void unthrottled_ma27id(int* icntl, double* cntl);
/// Analysis: finds or makes the pattern's analysis, names it in IKEEP; INFO(5), INFO(6) =
/// the A and IW lengths MA27BD will need (an estimate before the first factorization).
void unthrottled_ma27ad(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw,
                        int* ikeep, int* iw1, int* nsteps, int* iflag, int* icntl, double* cntl,
                        int* info, double* ops);
/// Factorization of the values in A(1..NZ); the factor goes to A and IW. INFO(1): 0 ok,
/// -3/-4 IW/A too short (INFO(2) = length needed), -5 singular: a singular pivot block
/// (INFO(2) = its step); INFO(15) = number of negative eigenvalues.
void unthrottled_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la,
                        int* iw, int* liw, int* ikeep, int* nsteps, int* maxfrt, int* iw1,
                        int* icntl, double* cntl, int* info);
/// Solve with the factor in A and IW: RHS in, solution out; W holds MAXFRT doubles.
void unthrottled_ma27cd(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt,
                        double* rhs, int* iw1, int* nsteps, int* icntl, double* cntl);
}
