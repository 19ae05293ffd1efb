// What the planner's LDL^T (planner/kkt, Ipopt's linear solver "ldl") reports of Ipopt's
// KKT systems: each matrix it is about to factor, to an observer in the solve's options
// (SolverOptions::kkt_observer), and counts of its work, in each attempt's summary
// (SolveAttempt::kkt). No dependency, so planner/kkt and the planner's headers share it.
#pragma once

#include <functional>

namespace unthrottled {

/// A matrix as the LDL^T receives it from Ipopt (MA27's convention): order n, nz triplets
/// (1-based rows irn, columns icn, either triangle, duplicates summed) and their values;
/// valid only during the call that receives it.
struct KktMatrixView {
  int n = 0, nz = 0;
  const int* irn = nullptr;
  const int* icn = nullptr;
  const double* values = nullptr;
};
/// Called with every matrix the LDL^T is about to factorize for Ipopt (tests and tools
/// that need Ipopt's KKT matrices); an empty function for none.
using KktObserver = std::function<void(const KktMatrixView&)>;

/// What the LDL^T did in one Ipopt attempt on ldl (all zero on MUMPS and for the interior
/// point, whose factorizations are its own).
struct KktCounters {
  long analyses = 0, factorizations = 0, zero_pivots = 0, solves = 0;
  long reorderings = 0;  ///< factorizations retried in the zero-diagonal-last order
  long perturbed_factorizations = 0;  ///< factorizations run with a static pivot floor
  long perturbed_pivots = 0;          ///< pivots raised to the floor in those
  double factor_seconds = 0.0, solve_seconds = 0.0;
  long factor_nonzeros = 0;  ///< strictly lower entries of L in the last factorization
};

}  // namespace unthrottled
