// The planner fed a bad initial guess: a diverged flight or a
// non-finite sample gives a clear status or error, never a crash or a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/planner/planner.h"

namespace unthrottled {
namespace {

PlanProblem paper_problem() {
  PlanProblem p = scenario_plan_problem(
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml"));
  p.settings.max_iterations = 200;  // bounded work for a hopeless start
  return p;
}

TEST(PlannerGuess, ADivergedFlightAsGuessGivesAStatusNotACrash) {
  // What a diverged closed-loop flight looks like just before it stops: states growing by
  // orders of magnitude (the simulator stops at the last finite state, so all finite).
  const PlanProblem problem = paper_problem();
  GuessTrajectory g = straight_line_guess(problem);
  for (std::size_t i = 0; i < g.x.size(); ++i) g.x[i] *= std::pow(10.0, 8.0 * i / g.x.size());
  const PlanResult r = solve_plan(problem, g);
  std::printf("diverged guess: status %s (%s), %d iterations\n", to_string(r.status),
              r.ipopt_status.c_str(), r.iterations);
  EXPECT_FALSE(r.ipopt_status.empty());
  if (r.status == PlanStatus::kSolved) {
    EXPECT_LT(r.max_violation, 1e-8);  // a solve that recovered must be a real solution
  } else {
    EXPECT_FALSE(r.most_violated.empty());
  }
}

TEST(PlannerGuess, ANonFiniteGuessIsRejectedClearly) {
  const PlanProblem problem = paper_problem();
  GuessTrajectory g = straight_line_guess(problem);
  g.x[g.x.size() / 2][1] = std::numeric_limits<double>::quiet_NaN();
  try {
    const PlanResult r = solve_plan(problem, g);
    EXPECT_NE(r.status, PlanStatus::kSolved) << "a NaN guess cannot be reported as solved";
    EXPECT_FALSE(r.ipopt_status.empty());
  } catch (const std::invalid_argument& e) {
    SUCCEED() << e.what();
  }
}

}  // namespace
}  // namespace unthrottled
