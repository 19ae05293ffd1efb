// The counters the planner benchmarks report for one plan (planar or spatial: both results
// are PlanSummary): Ipopt iterations, ms per iteration and where the time goes (our
// callbacks, the KKT solves, the rest), and with planner/kkt's ldl its factorization counts.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>

#include "unthrottled/planner/plan_problem.h"

namespace unthrottled::bench {

// What the MA27 entry points of planner/kkt did in the plan's Ipopt attempt on ldl (none: zero).
inline KktCounters ldl_counters(const PlanSummary& r) {
  for (const SolveAttempt& a : r.attempts)
    if (a.solver == NlpSolver::kIpopt && a.linear_solver == LinearSolver::kLdl) return a.kkt;
  return {};
}

inline void report(benchmark::State& state, const PlanSummary& r) {
  const KktCounters k = ldl_counters(r);
  if (r.status != PlanStatus::kSolved) state.SkipWithError(("not solved: " + r.final_attempt().message).c_str());
  state.counters["iterations"] = r.iterations;
  state.counters["solve_ms"] = r.solve_time_ms;
  state.counters["ms_per_iter"] = r.solve_time_ms / std::max(1, r.iterations);
  state.counters["callbacks_ms"] = r.function_time_ms;
  state.counters["kkt_solve_ms"] = r.linear_solver_time_ms;
  state.counters["ipopt_other_ms"] = r.solve_time_ms - r.function_time_ms - r.linear_solver_time_ms;
  // 0: the figures are ldl's alone (attempt_policy's MUMPS attempt did not run)
  state.counters["mumps_fallbacks"] = static_cast<double>(std::count_if(
      r.attempts.begin(), r.attempts.end(), [](const SolveAttempt& a) { return a.linear_solver == LinearSolver::kMumps; }));
  if (k.factorizations > 0) {
    state.counters["factorizations"] = k.factorizations;
    state.counters["zero_pivots"] = k.zero_pivots;
    state.counters["reorderings"] = k.reorderings;
    state.counters["perturbed_pivots"] = k.perturbed_pivots;
    state.counters["factor_ms"] = 1e3 * k.factor_seconds;
    state.counters["backsolve_ms"] = 1e3 * k.solve_seconds;
    state.counters["L_nonzeros"] = k.factor_nonzeros;
  }
}

}  // namespace unthrottled::bench
