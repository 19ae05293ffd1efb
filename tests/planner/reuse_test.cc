// A Planner that keeps its Ipopt applications (one for cold starts, one for warm starts)
// between solves of one structure gives the results of fresh solves (solve_plan) bit for
// bit: cold and warm starts, changed initial states and thrust (as guidance re-plans), a
// cold start after warm ones (no option left over), and a problem of another structure (a
// new application).
#include <gtest/gtest.h>

#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;

// The same iterations and the same final iterate, multipliers and objective, exactly: the
// kept application must not change a single operation of Ipopt's.
void expect_identical(const PlanResult& kept, const PlanResult& fresh) {
  EXPECT_EQ(kept.status, fresh.status);
  EXPECT_EQ(kept.final_attempt().message, fresh.final_attempt().message);
  EXPECT_EQ(kept.iterations, fresh.iterations);
  EXPECT_EQ(kept.objective, fresh.objective);
  ASSERT_EQ(kept.z.size(), fresh.z.size());
  EXPECT_EQ(kept.z, fresh.z);
  EXPECT_EQ(kept.z_lower, fresh.z_lower);
  EXPECT_EQ(kept.z_upper, fresh.z_upper);
  EXPECT_EQ(kept.lambda, fresh.lambda);
}

TEST(PlannerReuse, KeptApplicationGivesTheFreshSolvesResults) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  PlanProblem problem = scenario_plan_problem(s);
  problem.settings.segments = 30;  // a few solves; the reuse does not depend on N
  problem.settings.nlp_solver = NlpSolver::kIpopt;  // the cold start too is Ipopt's
  const GuessTrajectory lqr = scenario_lqr_guess(s);
  Planner planner;

  const PlanResult cold = planner.solve(problem, lqr);
  ASSERT_EQ(cold.status, PlanStatus::kSolved);
  expect_identical(cold, solve_plan(problem, lqr));
  EXPECT_EQ(planner.reused_solves(), 0);

  // The first warm start builds the warm-start application.
  const GuessTrajectory warm = warm_start_guess(cold);
  const PlanResult again = planner.solve(problem, warm);
  EXPECT_EQ(planner.reused_solves(), 0);
  expect_identical(again, solve_plan(problem, warm));

  // A re-plan: moved start, 2 % less thrust, from the previous solution.
  PlanProblem moved = problem;
  moved.initial_state[state::kPx] += 0.1;
  moved.initial_state[state::kVz] -= 0.05;
  moved.vehicle.thrust *= 0.98;
  GuessTrajectory shifted = warm;
  shifted.z.head<kStateDim>() = moved.initial_state;
  const PlanResult replan = planner.solve(moved, shifted);
  EXPECT_EQ(planner.reused_solves(), 1);
  ASSERT_EQ(replan.status, PlanStatus::kSolved);
  expect_identical(replan, solve_plan(moved, shifted));

  // A cold start after warm ones: the warm-start options are not carried over.
  const PlanResult cold_again = planner.solve(problem, lqr);
  EXPECT_EQ(planner.reused_solves(), 2);
  expect_identical(cold_again, cold);

  // Another structure (N) gets its own application; its results are a fresh solve's too.
  PlanProblem finer = problem;
  finer.settings.segments = 40;
  const PlanResult other = planner.solve(finer, lqr);
  EXPECT_EQ(planner.reused_solves(), 2);
  expect_identical(other, solve_plan(finer, lqr));
}

}  // namespace
}  // namespace unthrottled
