// The planner's attempt policy (planner.h: attempt_policy, next_attempt_may_help): which
// solvers a plan tries, in which order, and when the next one runs.
#include <gtest/gtest.h>

#include <vector>

#include "unthrottled/planner/planner.h"

namespace unthrottled {
namespace {

constexpr SolverChoice kInteriorPointLdl{NlpSolver::kInteriorPoint, LinearSolver::kLdl};
constexpr SolverChoice kIpoptLdl{NlpSolver::kIpopt, LinearSolver::kLdl};
constexpr SolverChoice kIpoptMumps{NlpSolver::kIpopt, LinearSolver::kMumps};
using Policy = std::vector<SolverChoice>;

TEST(AttemptPolicy, ColdStartTriesTheInteriorPointThenIpoptOnLdlThenOnMumps) {
  EXPECT_EQ(attempt_policy({}, {}, false), (Policy{kInteriorPointLdl, kIpoptLdl, kIpoptMumps}));
}

TEST(AttemptPolicy, WarmStartIsIpopts) {
  EXPECT_EQ(attempt_policy({}, {}, true), (Policy{kIpoptLdl, kIpoptMumps}));
}

TEST(AttemptPolicy, WarmStartSolverOptionPutsTheInteriorPointFirst) {
  SolverOptions o;
  o.warm_start_solver = NlpSolver::kInteriorPoint;
  EXPECT_EQ(attempt_policy({}, o, true), (Policy{kInteriorPointLdl, kIpoptLdl, kIpoptMumps}));
  PlannerSettings ipopt;  // the cold starts' choice does not bind the warm starts'
  ipopt.nlp_solver = NlpSolver::kIpopt;
  EXPECT_EQ(attempt_policy(ipopt, o, true), (Policy{kInteriorPointLdl, kIpoptLdl, kIpoptMumps}));
  EXPECT_EQ(attempt_policy(ipopt, o, false), (Policy{kIpoptLdl, kIpoptMumps}));
}

TEST(AttemptPolicy, WhatOnlyIpoptDoesSkipsTheInteriorPoint) {
  PlannerSettings ipopt;
  ipopt.nlp_solver = NlpSolver::kIpopt;
  PlannerSettings lbfgs;
  lbfgs.limited_memory_hessian = true;
  SolverOptions option;
  option.numeric_options = {{"bound_push", 0.01}};
  SolverOptions floor;
  floor.kkt_pivot_floor = 1e-8;
  SolverOptions file;
  file.output_file = "ipopt.out";
  for (const PlannerSettings& s : {ipopt, lbfgs})
    EXPECT_EQ(attempt_policy(s, {}, false), (Policy{kIpoptLdl, kIpoptMumps}));
  for (const SolverOptions& o : {option, floor, file})
    EXPECT_EQ(attempt_policy({}, o, false), (Policy{kIpoptLdl, kIpoptMumps}));
}

TEST(AttemptPolicy, MumpsIsIpoptsAloneWithNoFallback) {
  PlannerSettings mumps;
  mumps.linear_solver = LinearSolver::kMumps;
  EXPECT_EQ(attempt_policy(mumps, {}, false), (Policy{kIpoptMumps}));
}

TEST(AttemptPolicy, WithoutTheFallbackIpoptOnLdlIsTheLastAttempt) {
  SolverOptions o;
  o.mumps_fallback = false;
  EXPECT_EQ(attempt_policy({}, o, false), (Policy{kInteriorPointLdl, kIpoptLdl}));
  EXPECT_EQ(attempt_policy({}, o, true), (Policy{kIpoptLdl}));
}

SolveAttempt attempt(NlpSolver solver, PlanStatus status, int iterations, bool converged = false) {
  SolveAttempt a;
  a.solver = solver;
  a.status = status;
  a.iterations = iterations;
  a.converged = converged;
  return a;
}

TEST(AttemptPolicy, ConvergedSolvesAndTheCallersIterationLimitEndThePlan) {
  for (NlpSolver s : {NlpSolver::kInteriorPoint, NlpSolver::kIpopt}) {
    EXPECT_FALSE(next_attempt_may_help(attempt(s, PlanStatus::kSolved, 20, true)));
    EXPECT_FALSE(next_attempt_may_help(attempt(s, PlanStatus::kIterationLimit, 500)));
  }
}

TEST(AttemptPolicy, FailuresGoOnExceptAStartIpoptCouldNotEvaluate) {
  // The interior point's failures, even at its first iterate, are Ipopt's to retry.
  EXPECT_TRUE(next_attempt_may_help(attempt(NlpSolver::kInteriorPoint, PlanStatus::kFailed, 0)));
  EXPECT_TRUE(next_attempt_may_help(attempt(NlpSolver::kInteriorPoint, PlanStatus::kFailed, 12)));
  // Ipopt's acceptable point (kSolved but not converged) and its infeasibility go to MUMPS.
  EXPECT_TRUE(next_attempt_may_help(attempt(NlpSolver::kIpopt, PlanStatus::kSolved, 40)));
  EXPECT_TRUE(next_attempt_may_help(attempt(NlpSolver::kIpopt, PlanStatus::kInfeasible, 279)));
  EXPECT_FALSE(next_attempt_may_help(attempt(NlpSolver::kIpopt, PlanStatus::kFailed, 0)));
}

TEST(AttemptPolicy, SolverWordsRoundTrip) {
  for (NlpSolver s : {NlpSolver::kInteriorPoint, NlpSolver::kIpopt})
    EXPECT_EQ(nlp_solver_named(to_string(s)), s);
  for (LinearSolver s : {LinearSolver::kLdl, LinearSolver::kMumps})
    EXPECT_EQ(linear_solver_named(to_string(s)), s);
  EXPECT_FALSE(nlp_solver_named("newton"));
  EXPECT_FALSE(linear_solver_named("ma57"));
}

}  // namespace
}  // namespace unthrottled
