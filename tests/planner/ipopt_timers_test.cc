// Ipopt 3.11 calls the planner's CpuTime() and SysTime() (planner/ipopt_timers.cc) instead of
// its own getrusage-based ones. Fails if an Ipopt version stops calling them through its PLT
// (or stops timing its tasks with them): then ipopt_timers.cc no longer does anything.
#include <gtest/gtest.h>

#include "unthrottled/planner/ipopt_timers_detail.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "test_support.h"

namespace unthrottled {
namespace {

// strace -c -e getrusage of this solve with Ipopt's own timers counts 10546 calls in 29
// iterations (one getrusage per CpuTime or SysTime call), and this test measured the same
// 10546 calls reaching ipopt_timers.cc; it requires at least 100 per iteration.
TEST(IpoptTimers, IpoptsTaskTimersCallThePlannersClocks) {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/paper_landing_min_time.yaml");
  PlanProblem p = scenario_plan_problem(s);
  p.settings.nlp_solver = NlpSolver::kIpopt;
  const GuessTrajectory guess = scenario_lqr_guess(s);
  const long before = planner_detail::ipopt_timer_calls();
  const PlanResult r = solve_plan(p, guess);
  const long calls = planner_detail::ipopt_timer_calls() - before;
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  ASSERT_EQ(r.final_attempt().solver, NlpSolver::kIpopt);
  std::printf("%ld timer calls in %d Ipopt iterations\n", calls, r.iterations);
  EXPECT_GE(calls, 100L * r.iterations);
}

}  // namespace
}  // namespace unthrottled
