// The planner fed a bad initial guess: a diverged flight or a non-finite sample ends with a
// definite status, never a crash or a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/planner/planner.h"
#include "test_support.h"

namespace unthrottled {
namespace {

PlanProblem paper_problem() {
  PlanProblem p = scenario_plan_problem(load_scenario(testing::kSource + "/scenarios/paper_landing_min_time.yaml"));
  p.settings.max_iterations = 200;  // bounded work for a hopeless start
  return p;
}

// From states grown by 8 orders of magnitude Ipopt needs over a hundred iterations to
// recover (measured: solved after 123); bounded to 50 it stops there, and the result says
// so (iteration limit, the worst constraint named, far from feasible: measured max
// violation 0.94 on a px defect) instead of crashing or hanging.
TEST(PlannerGuess, ADivergedFlightAsGuessEndsAtTheIterationLimit) {
  // What a diverged closed-loop flight looks like just before it stops: states growing by
  // orders of magnitude (the simulator stops at the last finite state, so all finite).
  PlanProblem problem = paper_problem();
  problem.settings.max_iterations = 50;
  GuessTrajectory g = straight_line_guess(problem);
  for (std::size_t i = 0; i < g.x.size(); ++i) g.x[i] *= std::pow(10.0, 8.0 * i / g.x.size());
  const PlanResult r = solve_plan(problem, g);
  EXPECT_EQ(r.status, PlanStatus::kIterationLimit) << to_string(r.status);
  EXPECT_EQ(r.final_attempt().message, "MAXITER_EXCEEDED");
  EXPECT_EQ(r.iterations, problem.settings.max_iterations);
  EXPECT_GT(r.max_violation, 1e-2);
  EXPECT_NE(r.most_violated.find("defect"), std::string::npos) << r.most_violated;
}

// A NaN in the guess stops Ipopt before its first iteration with its own status.
TEST(PlannerGuess, ANonFiniteGuessFailsBeforeTheFirstIteration) {
  const PlanProblem problem = paper_problem();
  GuessTrajectory g = straight_line_guess(problem);
  g.x[g.x.size() / 2][1] = std::numeric_limits<double>::quiet_NaN();
  const PlanResult r = solve_plan(problem, g);
  EXPECT_EQ(r.status, PlanStatus::kFailed) << to_string(r.status);
  EXPECT_EQ(r.final_attempt().message, "INVALID_NUMBER_DETECTED");
  EXPECT_EQ(r.iterations, 0);
}

}  // namespace
}  // namespace unthrottled
