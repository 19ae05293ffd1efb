// The planner's own interior point (nlp_solver interior_point, planner/interior_point.cc)
// against Ipopt on the same NLPs: the same plan where the optimum is unique, multipliers that
// make the Lagrangian stationary, Ipopt's result wherever it does not converge (infeasible
// problems, warm starts), and the same bits on every solve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "planner_test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;

PlanProblem problem_of(const std::string& scenario, NlpSolver nlp_solver) {
  PlanProblem p = scenario_plan_problem(load_scenario(kSource + "/scenarios/" + scenario));
  p.settings.nlp_solver = nlp_solver;
  return p;
}

double largest_state_difference(const PlannedTrajectory& a, const PlannedTrajectory& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.x.size(); ++k) worst = std::max(worst, (a.x[k] - b.x[k]).lpNorm<Eigen::Infinity>());
  return worst;
}

// A scenario's plan from its LQR-flight guess, by Ipopt alone and by the interior point.
struct BothSolvers {
  PlanResult ipopt, own;
};
BothSolvers solve_with_both(const std::string& scenario) {
  const Scenario s = load_scenario(kSource + "/scenarios/" + scenario);
  PlanProblem p = scenario_plan_problem(s);
  const GuessTrajectory guess = scenario_lqr_guess(s);
  BothSolvers both;
  p.settings.nlp_solver = NlpSolver::kIpopt;
  both.ipopt = solve_plan(p, guess);
  p.settings.nlp_solver = NlpSolver::kInteriorPoint;
  both.own = solve_plan(p, guess);
  return both;
}

TEST(InteriorPoint, PaperMinTimeLandingIsIpoptsPlan) {
  const auto [ipopt, own] = solve_with_both("paper_landing_min_time.yaml");
  ASSERT_EQ(ipopt.status, PlanStatus::kSolved);
  ASSERT_EQ(own.status, PlanStatus::kSolved);
  ASSERT_EQ(own.attempts.size(), 1u);  // Ipopt did not run
  EXPECT_EQ(own.final_attempt().solver, NlpSolver::kInteriorPoint);
  EXPECT_EQ(own.final_attempt().message, "converged");
  EXPECT_TRUE(own.final_attempt().converged);
  const double objective = std::abs(own.objective - ipopt.objective) / ipopt.objective;
  const double states = largest_state_difference(own.trajectory, ipopt.trajectory);
  std::printf("interior point: %d iterations, objective rel. %.2e, states %.2e, violation %.2e\n",
              own.iterations, objective, states, own.max_violation);
  // Measured: objective 3.7e-9 relative, states 6.4e-7, violation 5.9e-11 (both solve to tol
  // 1e-9 and hold the constraints to 1e-10).
  EXPECT_LT(objective, 1e-7);
  EXPECT_LT(states, 1e-5);
  EXPECT_LT(own.max_violation, 1e-9);
}

// The G25 landing's plan has an inequality row that ends active: g(z) sits 1e-10 inside its
// bound and the slack at the bound relaxed by 1e-10, so the row's residual g - s stays at
// 2e-10. The constraint tolerance (1e-10) holds for g itself; measured: converged in 28
// iterations (Ipopt needs 16), objective 8.7e-15 from Ipopt's, violation 1.0e-10 (measured on
// the residual g - s, the solve ran into its iteration limit at the optimum).
TEST(InteriorPoint, SolidMotorLandingConvergesWithItsActiveRowAtTheRelaxedBound) {
  const auto [ipopt, own] = solve_with_both("solid_landing.yaml");
  ASSERT_EQ(ipopt.status, PlanStatus::kSolved);
  ASSERT_EQ(own.status, PlanStatus::kSolved);
  EXPECT_EQ(own.attempts.front().message, "converged");
  const double objective = std::abs(own.objective - ipopt.objective) / ipopt.objective;
  std::printf("G25 landing: interior point %d iterations, objective rel. %.2e, violation %.2e\n",
              own.iterations, objective, own.max_violation);
  EXPECT_LT(objective, 1e-7);
  EXPECT_LE(own.max_violation, 1.5e-10);
}

// Near the end of a solve tau = 1 - mu lets a step stop within mu (v - l) of a bound, below
// the resolution of v: v - l rounds to 0 and the bound multiplier's safeguard mu / (v - l)
// is infinite. The bound then moves out to 16 eps max(1, |v|). A min-time landing from a
// state drawn by bench/planner_robustness (seed 1, draw 172, as its CSV prints it) ended "KKT
// matrix singular" without it (and went to Ipopt); measured: converged in 32 iterations,
// objective 2.4e-9 relative from Ipopt's.
TEST(InteriorPoint, StepToTheResolutionOfABoundKeepsTheKktMatrixRegular) {
  Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  s.initial_state << -1.730352, 4.056975, -1.776826, -0.144163, 1.1122 * testing::kDeg, 0.0;
  PlanProblem p = scenario_plan_problem(s);
  const GuessTrajectory guess = scenario_lqr_guess(s);
  const PlanResult own = solve_plan(p, guess);
  p.settings.nlp_solver = NlpSolver::kIpopt;
  const PlanResult ipopt = solve_plan(p, guess);
  ASSERT_EQ(own.status, PlanStatus::kSolved);
  ASSERT_EQ(ipopt.status, PlanStatus::kSolved);
  EXPECT_EQ(own.attempts.front().message, "converged");
  const double objective = std::abs(own.objective - ipopt.objective) / ipopt.objective;
  std::printf("draw 172: %d iterations, objective rel. %.2e\n", own.iterations, objective);
  EXPECT_LT(objective, 1e-7);
}

// grad J + J^T lambda - z_L + z_U = 0 over the free variables, with the multipliers the
// interior point returns (Ipopt's convention), from the transcription's own derivatives.
TEST(InteriorPoint, MultipliersMakeTheLagrangianStationary) {
  PlanProblem p = problem_of("paper_landing_min_effort.yaml", NlpSolver::kInteriorPoint);
  p.settings.segments = 20;
  const PlanResult r = solve_plan(p, straight_line_guess(p));
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  ASSERT_EQ(r.final_attempt().solver, NlpSolver::kInteriorPoint);
  const Transcription tr(p);
  const int n = tr.variables();
  ASSERT_EQ(r.z.size(), n);
  const double worst = testing::free_stationarity(tr, r);
  Eigen::VectorXd lower, upper;
  tr.variable_bounds(&lower, &upper);
  double complementarity = 0.0;
  for (int i = 0; i < n; ++i) {
    if (lower[i] == upper[i]) continue;
    if (lower[i] > -1e19) complementarity = std::max(complementarity, r.z_lower[i] * (r.z[i] - lower[i]));
    if (upper[i] < 1e19) complementarity = std::max(complementarity, r.z_upper[i] * (upper[i] - r.z[i]));
  }
  std::printf("stationarity %.2e, complementarity %.2e, multipliers max %.2e\n", worst, complementarity,
              r.lambda.lpNorm<Eigen::Infinity>());
  // Measured 1.7e-11 and 7.5e-11 (the barrier parameter ends at 1e-11); the convergence test
  // holds the scaled dual infeasibility to the scenario's tol 1e-6 and mu to 1e-10.
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(complementarity, 1e-9);
  EXPECT_GT(r.lambda.lpNorm<Eigen::Infinity>(), 1e-2);  // the check is not vacuous
}

// The PSOPT comparison problem: the interior point's optimum against Ipopt's solved to 1e-12.
TEST(InteriorPoint, MinimumEffortLandingReachesIpoptsOptimum) {
  PlanProblem p = problem_of("paper_landing_min_effort.yaml", NlpSolver::kInteriorPoint);
  const GuessTrajectory guess = straight_line_guess(p);
  const PlanResult own = solve_plan(p, guess);
  PlanProblem tight = p;
  tight.settings.nlp_solver = NlpSolver::kIpopt;
  tight.settings.tolerance = 1e-12;
  const PlanResult ipopt = solve_plan(tight, guess);
  ASSERT_EQ(own.status, PlanStatus::kSolved);
  ASSERT_EQ(ipopt.status, PlanStatus::kSolved);
  EXPECT_EQ(own.final_attempt().solver, NlpSolver::kInteriorPoint);
  const double objective = (own.objective - ipopt.objective) / ipopt.objective;
  std::printf("min effort: %d iterations, objective rel. %.2e, states %.2e, violation %.2e\n",
              own.iterations, objective, largest_state_difference(own.trajectory, ipopt.trajectory),
              own.max_violation);
  // Measured 8.3e-10 above it (Ipopt at the scenario's tol 1e-6: 6e-10): the barrier
  // parameter ends at 1e-11 whatever the tolerance.
  EXPECT_GE(objective, -1e-9);  // no lower than the optimum
  EXPECT_LT(objective, 1e-8);
  EXPECT_LT(own.max_violation, 1e-9);
}

TEST(InteriorPoint, InfeasibleProblemIsReportedByIpopt) {
  PlanProblem p = problem_of("infeasible.yaml", NlpSolver::kInteriorPoint);
  const PlanResult r = solve_plan(p, straight_line_guess(p));
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  ASSERT_GE(r.attempts.size(), 2u);
  EXPECT_EQ(r.attempts[0].solver, NlpSolver::kInteriorPoint);
  EXPECT_EQ(r.attempts[0].status, PlanStatus::kFailed);
  EXPECT_FALSE(r.attempts[0].converged);
  EXPECT_EQ((SolverChoice{r.attempts[1].solver, r.attempts[1].linear_solver}),
            (SolverChoice{NlpSolver::kIpopt, LinearSolver::kLdl}));
  EXPECT_EQ(r.final_attempt().solver, NlpSolver::kIpopt);
  EXPECT_EQ(r.final_attempt().message, "LOCAL_INFEASIBILITY");
  int iterations = 0;
  for (const SolveAttempt& a : r.attempts) iterations += a.iterations;
  EXPECT_EQ(r.iterations, iterations);
}

TEST(InteriorPoint, WarmStartsAreIpopts) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  PlanProblem p = scenario_plan_problem(s);
  p.settings.nlp_solver = NlpSolver::kInteriorPoint;
  const PlanResult first = solve_plan(p, scenario_lqr_guess(s));
  ASSERT_EQ(first.final_attempt().solver, NlpSolver::kInteriorPoint);
  const PlanResult warm = solve_plan(p, warm_start_guess(first));
  EXPECT_EQ(warm.status, PlanStatus::kSolved);
  ASSERT_EQ(warm.attempts.size(), 1u);
  EXPECT_EQ(warm.final_attempt().solver, NlpSolver::kIpopt);
  EXPECT_LT(std::abs(warm.objective - first.objective) / first.objective, 1e-6);
}

// SolverOptions::warm_start_solver: the interior point restarts a converged plan from its
// multipliers and lands on Ipopt's warm re-solve of the same guess.
TEST(InteriorPoint, WarmStartFromAConvergedPlanIsIpoptsWarmPlan) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  const PlanProblem p = scenario_plan_problem(s);
  const PlanResult first = solve_plan(p, scenario_lqr_guess(s));
  ASSERT_EQ(first.status, PlanStatus::kSolved);
  const GuessTrajectory warm = warm_start_guess(first);
  SolverOptions own_warm;
  own_warm.warm_start_solver = NlpSolver::kInteriorPoint;
  const PlanResult own = solve_plan(p, warm, own_warm);
  const PlanResult ipopt = solve_plan(p, warm);
  ASSERT_EQ(own.attempts.size(), 1u);  // Ipopt did not run
  EXPECT_EQ(own.final_attempt().solver, NlpSolver::kInteriorPoint);
  EXPECT_TRUE(own.final_attempt().converged);
  ASSERT_EQ(ipopt.final_attempt().solver, NlpSolver::kIpopt);
  ASSERT_EQ(ipopt.status, PlanStatus::kSolved);
  const double objective = std::abs(own.objective - ipopt.objective) / ipopt.objective;
  const double states = largest_state_difference(own.trajectory, ipopt.trajectory);
  std::printf("warm start: interior point %d iterations, Ipopt %d; objective rel. %.2e, states %.2e\n",
              own.iterations, ipopt.iterations, objective, states);
  // Both solve to tol 1e-9 from the same point near the optimum; measured: objective 4.1e-8
  // relative, states 7.2e-6 (2 iterations against Ipopt's 1).
  EXPECT_LT(objective, 1e-7);
  EXPECT_LT(states, 2e-5);
  EXPECT_LT(own.max_violation, 1e-9);
  // A cold start takes 26 iterations (the plan above); from the optimum a few suffice.
  EXPECT_LE(own.iterations, 5);
}

TEST(InteriorPoint, SameProblemSameBits) {
  const Scenario s = load_scenario(kSource + "/scenarios/divert.yaml");
  PlanProblem p = scenario_plan_problem(s);
  p.settings.nlp_solver = NlpSolver::kInteriorPoint;
  const GuessTrajectory guess = scenario_lqr_guess(s);
  const PlanResult a = solve_plan(p, guess), b = solve_plan(p, guess);
  ASSERT_EQ(a.z.size(), b.z.size());
  EXPECT_EQ(std::memcmp(a.z.data(), b.z.data(), sizeof(double) * a.z.size()), 0);
  EXPECT_EQ(std::memcmp(a.lambda.data(), b.lambda.data(), sizeof(double) * a.lambda.size()), 0);
}

// What only Ipopt does takes the cold start to Ipopt although nlp_solver is the default.
TEST(InteriorPoint, MumpsLbfgsAndIpoptOptionsAreIpopts) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  const PlanProblem p = scenario_plan_problem(s);
  ASSERT_EQ(p.settings.nlp_solver, NlpSolver::kInteriorPoint);  // the default
  const GuessTrajectory guess = scenario_lqr_guess(s);
  EXPECT_EQ(solve_plan(p, guess).final_attempt().solver, NlpSolver::kInteriorPoint);
  PlanProblem mumps = p;
  mumps.settings.linear_solver = LinearSolver::kMumps;
  PlanProblem lbfgs = p;
  lbfgs.settings.limited_memory_hessian = true;
  lbfgs.settings.max_iterations = 5;  // which solver ran shows in the first iterations
  SolverOptions option;
  option.numeric_options = {{"bound_push", 0.01}};
  SolverOptions floor;
  floor.kkt_pivot_floor = 1e-8;
  EXPECT_EQ(solve_plan(mumps, guess).attempts.front().solver, NlpSolver::kIpopt);
  EXPECT_EQ(solve_plan(lbfgs, guess).attempts.front().solver, NlpSolver::kIpopt);
  for (const SolverOptions& o : {option, floor}) {
    const PlanResult r = solve_plan(p, guess, o);
    EXPECT_EQ(r.status, PlanStatus::kSolved);
    ASSERT_EQ(r.attempts.size(), 1u);
    EXPECT_EQ(r.final_attempt().solver, NlpSolver::kIpopt);
  }
}

// settings.max_iterations bounds the whole solve: the interior point stopped by it reports
// the limit and Ipopt does not run after it.
TEST(InteriorPoint, CallersIterationLimitEndsTheSolve) {
  PlanProblem p = problem_of("paper_landing_min_time.yaml", NlpSolver::kInteriorPoint);
  p.settings.max_iterations = 7;
  const PlanResult r = solve_plan(p, straight_line_guess(p));
  EXPECT_EQ(r.status, PlanStatus::kIterationLimit);
  ASSERT_EQ(r.attempts.size(), 1u);  // Ipopt does not run after it
  EXPECT_EQ(r.final_attempt().solver, NlpSolver::kInteriorPoint);
  EXPECT_EQ(r.final_attempt().status, PlanStatus::kIterationLimit);
  EXPECT_EQ(r.final_attempt().message, "iteration limit");
  EXPECT_EQ(r.iterations, 7);
  EXPECT_GT(r.max_violation, 1e-6);  // stopped on the way
}

// SolverOptions::verbose shows the interior point's iterations, one line per iterate.
TEST(InteriorPoint, VerboseLogShowsEveryIteration) {
  PlanProblem p = problem_of("paper_landing_min_time.yaml", NlpSolver::kInteriorPoint);
  SolverOptions o;
  o.verbose = true;
  ::testing::internal::CaptureStdout();
  const PlanResult r = solve_plan(p, straight_line_guess(p), o);
  const std::string log = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(r.final_attempt().solver, NlpSolver::kInteriorPoint);
  EXPECT_NE(log.find("iter    objective    inf_pr   inf_du lg(mu)"), std::string::npos) << log;
  EXPECT_NE(log.find("interior point: converged after " + std::to_string(r.iterations) + " iterations"),
            std::string::npos) << log;
  int lines = 0;
  for (char c : log) lines += c == '\n';
  EXPECT_EQ(lines, r.iterations + 3);  // header, iterates 0..N, summary
}

TEST(InteriorPoint, ScenarioKeySelectsTheNlpSolver) {
  const testing::TempDir dir;
  auto with = [&](const std::string& value) {
    return testing::min_time_scenario_with(dir, "nlp_solver.yaml", "nlp_solver: " + value);
  };
  EXPECT_EQ(scenario_plan_problem(load_scenario(with("interior_point"))).settings.nlp_solver,
            NlpSolver::kInteriorPoint);
  EXPECT_EQ(scenario_plan_problem(load_scenario(with("ipopt"))).settings.nlp_solver, NlpSolver::kIpopt);
  testing::expect_load_error(load_scenario, with("newton"), "nlp_solver", "not one of interior_point, ipopt");
}

}  // namespace
}  // namespace unthrottled
