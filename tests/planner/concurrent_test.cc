// Planners solving at the same time on different threads, each with its own options: every
// setting and counter travels with its Planner (the solve's options in, the attempt's
// summary out), so neither solve sees the other's, whichever thread runs it.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;

struct SolveCase {
  PlanProblem problem;
  GuessTrajectory guess;
};

SolveCase min_time_case() {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  SolveCase c{scenario_plan_problem(s), scenario_lqr_guess(s)};
  c.problem.settings.segments = 30;
  c.problem.settings.nlp_solver = NlpSolver::kIpopt;  // every solve through ldl's MA27 calls
  return c;
}

// One Planner's plans, and the matrices its observer was shown.
struct PlannerRun {
  std::vector<PlanResult> plans;
  long observed = 0;
};

constexpr int kSolves = 3;

SolverOptions options_counting(double pivot_floor, long* observed) {
  SolverOptions o;
  o.kkt_pivot_floor = pivot_floor;
  o.kkt_observer = [observed](const KktMatrixView&) { ++*observed; };
  return o;
}

// A cold solve, then re-plans warm-started from the plan before.
void solve_run(const SolveCase& c, Planner& planner, PlannerRun* run) {
  GuessTrajectory guess = c.guess;
  for (int i = 0; i < kSolves; ++i) {
    run->plans.push_back(planner.solve(c.problem, guess));
    guess = warm_start_guess(run->plans.back());
  }
}

// The sum of a run's ldl counters over its plans' attempts.
KktCounters total_counters(const PlannerRun& run) {
  KktCounters total;
  for (const PlanResult& p : run.plans)
    for (const SolveAttempt& a : p.attempts) {
      total.factorizations += a.kkt.factorizations;
      total.perturbed_factorizations += a.kkt.perturbed_factorizations;
    }
  return total;
}

void expect_same_plans(const PlannerRun& expected, const PlannerRun& actual, const char* which) {
  ASSERT_EQ(actual.plans.size(), expected.plans.size());
  for (std::size_t i = 0; i < expected.plans.size(); ++i) {
    const PlanResult& e = expected.plans[i];
    const PlanResult& a = actual.plans[i];
    ASSERT_EQ(a.status, PlanStatus::kSolved) << which << " solve " << i;
    EXPECT_EQ(a.iterations, e.iterations) << which << " solve " << i;
    EXPECT_EQ(a.objective, e.objective) << which << " solve " << i;  // bit for bit
    EXPECT_EQ(a.z, e.z) << which << " solve " << i;
    EXPECT_EQ(a.final_attempt().kkt.factorizations, e.final_attempt().kkt.factorizations);
    EXPECT_EQ(a.final_attempt().kkt.perturbed_pivots, e.final_attempt().kkt.perturbed_pivots);
  }
}

// Two planners built on this thread, one with ldl's static pivot floor and one without,
// each with its own observer, solve the same re-plans at once on two other threads. Each
// gets, bit for bit, the plans it gets alone on this thread; only the floored one perturbs
// a pivot; each observer sees exactly its own planner's factorizations. A floor or an
// observer shared between planners would show in the other's counters, one kept per thread
// would not reach the solving threads at all.
TEST(PlannerConcurrency, PlannersOnTwoThreadsKeepTheirOwnPivotFloorAndObserver) {
  const SolveCase c = min_time_case();
  PlannerRun floored_alone, plain_alone;
  {
    Planner floored(options_counting(kkt::kStaticPivotFloor, &floored_alone.observed));
    solve_run(c, floored, &floored_alone);
    Planner plain(options_counting(0.0, &plain_alone.observed));
    solve_run(c, plain, &plain_alone);
  }
  EXPECT_GT(total_counters(floored_alone).perturbed_factorizations, 0);
  EXPECT_EQ(total_counters(plain_alone).perturbed_factorizations, 0);

  PlannerRun floored_run, plain_run;
  Planner floored(options_counting(kkt::kStaticPivotFloor, &floored_run.observed));
  Planner plain(options_counting(0.0, &plain_run.observed));
  std::thread a([&] { solve_run(c, floored, &floored_run); });
  std::thread b([&] { solve_run(c, plain, &plain_run); });
  a.join();
  b.join();

  expect_same_plans(floored_alone, floored_run, "floored");
  expect_same_plans(plain_alone, plain_run, "plain");
  EXPECT_EQ(total_counters(plain_run).perturbed_factorizations, 0);
  EXPECT_GT(floored_run.observed, 0);
  EXPECT_GT(plain_run.observed, 0);
  EXPECT_EQ(floored_run.observed, total_counters(floored_run).factorizations);
  EXPECT_EQ(plain_run.observed, total_counters(plain_run).factorizations);
  EXPECT_EQ(floored_run.observed, floored_alone.observed);
  EXPECT_EQ(plain_run.observed, plain_alone.observed);
}

}  // namespace
}  // namespace unthrottled
