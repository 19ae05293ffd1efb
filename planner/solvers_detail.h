// Internal to the planner: the two NLP solvers as Planner::solve (solve.cc) runs them, each
// run one SolveAttempt on one solve's NlpInstance.
#pragma once

#include <memory>

#include "unthrottled/planner/compressed_transcription.h"
#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/kkt/sparse_ldl.h"
#include "unthrottled/planner/nlp_instance_detail.h"
#include "unthrottled/planner/planner.h"

namespace unthrottled::planner_detail {

/// What a Planner keeps over its solves besides Ipopt's applications: the analyses of the
/// KKT patterns (Ipopt's, through MA27, and the interior point's) and the compressed
/// transcription's derivative schedules; memos of the patterns alone, no setting.
struct PlannerWorkspace {
  kkt::Ma27Analyses ipopt_kkt;
  kkt::LdlAnalyses interior_point_kkt;
  CompressedScheduleCache schedules;
};

/// A cold start solved by the planner's own interior point (interior_point_detail.h) within
/// min(settings.max_iterations, its own cap), its KKT patterns analysed by `analyses`. The
/// result's one attempt says how it ended; a run that neither converged nor stopped at the
/// caller's iteration limit is kFailed and carries only that attempt, for the next solver.
PlanResult solve_with_interior_point(const NlpInstance& instance, const PlannerSettings& settings,
                                     bool verbose, kkt::LdlAnalyses& analyses);

/// Ipopt, keeping between solves of the same structure an application for cold starts and
/// one for warm starts (planner.h's Planner). The result's one attempt is Ipopt's run.
class IpoptSolver {
 public:
  IpoptSolver();
  ~IpoptSolver();

  /// ldl's KKT patterns are analysed by `analyses` (the Planner's workspace).
  PlanResult solve(const NlpInstance& instance, const PlannerSettings& settings,
                   const SolverOptions& options, LinearSolver linear_solver,
                   kkt::Ma27Analyses& analyses);
  int reused_solves() const { return reused_; }

 private:
  struct Applications;  ///< the kept applications (ipopt_solver.cc)
  std::unique_ptr<Applications> applications_;
  int reused_ = 0;
};

/// What a result says of its final iterate z: the trajectory, the largest defect and
/// violation, and everything in the plan layout.
void describe_iterate(const CollocationNlp& collocation, PlanResult* result);

}  // namespace unthrottled::planner_detail
