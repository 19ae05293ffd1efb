// Plans solved with planner/kkt's LDL^T (the default KKT solver) against the same plans
// solved with MUMPS: same status, final time, objective and trajectory to tight tolerances
// on the paper landing (both transcriptions, N = 60 and 200). The vertical descent and the
// divert have more than one local minimum, which the two solvers' iterates reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/planner.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;

struct Case {
  const char* name;
  const char* scenario;
  TranscriptionMethod method;
  int segments;
};

// Ipopt runs on MUMPS after Ipopt on ldl failed (attempt_policy).
long mumps_fallbacks(const PlanResult& r) {
  return std::count_if(r.attempts.begin(), r.attempts.end(), [](const SolveAttempt& a) {
    return a.linear_solver == LinearSolver::kMumps;
  });
}

struct Pair {
  PlanResult ldl, mumps;
  long fallbacks = 0;  ///< of the ldl solve: it must succeed on its own
};

// ldl: the default NLP solver unless `nlp_solver` names one; mumps is always Ipopt's.
Pair solve_both(const Case& c, std::optional<NlpSolver> nlp_solver = std::nullopt) {
  const Scenario s = load_scenario(kSource + "/scenarios/" + c.scenario);
  PlanProblem problem = scenario_plan_problem(s);
  problem.settings.transcription = c.method;
  problem.settings.segments = c.segments;
  const GuessTrajectory guess = scenario_lqr_guess(s);
  EXPECT_EQ(problem.settings.linear_solver, LinearSolver::kLdl);  // the default
  if (nlp_solver) problem.settings.nlp_solver = *nlp_solver;
  Pair p;
  p.ldl = solve_plan(problem, guess);
  p.fallbacks = mumps_fallbacks(p.ldl);
  problem.settings.linear_solver = LinearSolver::kMumps;
  p.mumps = solve_plan(problem, guess);
  return p;
}

class KktAgainstMumps : public ::testing::TestWithParam<Case> {};

TEST_P(KktAgainstMumps, SamePlan) {
  const Case c = GetParam();
  const auto [ldl, mumps, fallbacks] = solve_both(c, NlpSolver::kIpopt);  // the KKT solvers inside Ipopt
  ASSERT_EQ(mumps.status, PlanStatus::kSolved) << mumps.final_attempt().message;
  ASSERT_EQ(ldl.status, PlanStatus::kSolved) << ldl.final_attempt().message;
  EXPECT_EQ(fallbacks, 0);
  double dx = 0.0, du = 0.0;
  for (std::size_t i = 0; i < ldl.trajectory.x.size(); ++i) {
    dx = std::max(dx, (ldl.trajectory.x[i] - mumps.trajectory.x[i]).cwiseAbs().maxCoeff());
    du = std::max(du, (ldl.trajectory.u[i] - mumps.trajectory.u[i]).cwiseAbs().maxCoeff());
  }
  std::printf("%s N=%d: iterations ldl %d mumps %d, |dtf| %.1e, |dobjective| %.1e, max|dx| %.1e, max|du| %.1e\n",
              c.scenario, c.segments, ldl.iterations, mumps.iterations,
              std::abs(ldl.trajectory.tf - mumps.trajectory.tf), std::abs(ldl.objective - mumps.objective), dx, du);
  // Two solves of the same NLP to Ipopt's tolerance. Measured worst over the cases (at
  // N = 200): |dtf| 6.0e-9 s, |dobjective| 6.0e-9, max |dx| 6.9e-7, max |du| 9.9e-6 (dT,
  // in newtons); bounds 3e-8, 3e-8, 3e-6, 4e-5.
  EXPECT_NEAR(ldl.trajectory.tf, mumps.trajectory.tf, 3e-8);
  EXPECT_NEAR(ldl.objective, mumps.objective, 3e-8 * (1.0 + std::abs(mumps.objective)));
  EXPECT_LE(dx, 3e-6);
  EXPECT_LE(du, 4e-5);
  EXPECT_LE(ldl.max_defect, 1e-8);
  EXPECT_LE(ldl.max_violation, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, KktAgainstMumps,
    ::testing::Values(Case{"PaperHS60", "paper_landing_min_time.yaml", TranscriptionMethod::kHermiteSimpson, 60},
                      Case{"PaperTrapezoidal60", "paper_landing_min_time.yaml", TranscriptionMethod::kTrapezoidal, 60},
                      Case{"PaperHS200", "paper_landing_min_time.yaml", TranscriptionMethod::kHermiteSimpson, 200}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// The vertical minimum-time descent has a flat attitude (theta, q free while delta_bar = 0),
// and its discrete problem more than one stationary point: measured tf 6.379371 s with the
// default ldl solve (the interior point, 88 iterations; Ipopt with ldl 107) and 6.379509 s
// with MUMPS (67), 2.2e-5 relative, both feasible to 1e-10. ldl must land at least as low,
// feasible.
TEST(KktSolve, VerticalLdlLandsAtLeastAsLowAsMumps) {
  const auto [ldl, mumps, fallbacks] =
      solve_both({"Vertical", "vertical.yaml", TranscriptionMethod::kHermiteSimpson, 60});
  ASSERT_EQ(mumps.status, PlanStatus::kSolved) << mumps.final_attempt().message;
  ASSERT_EQ(ldl.status, PlanStatus::kSolved) << ldl.final_attempt().message;
  EXPECT_EQ(fallbacks, 0);
  std::printf("vertical: tf ldl %.6f s (%d iterations), mumps %.6f s (%d iterations)\n",
              ldl.trajectory.tf, ldl.iterations, mumps.trajectory.tf, mumps.iterations);
  EXPECT_LE(ldl.max_defect, 1e-8);
  EXPECT_LE(ldl.max_violation, 1e-8);
  EXPECT_LE(ldl.objective, mumps.objective * (1.0 + 1e-6));
  EXPECT_NEAR(ldl.trajectory.tf, mumps.trajectory.tf, 1e-3 * mumps.trajectory.tf);
}

// The divert: both are feasible local minima (defects and bounds hold); measured tf 6.753 s
// with the default ldl solve (the interior point; Ipopt with ldl the same) and 6.719 s with
// MUMPS, so the ldl plan is 0.5 % slower here.
TEST(KktSolve, DivertIsALocalMinimumNearMumps) {
  const auto [ldl, mumps, fallbacks] =
      solve_both({"Divert", "divert.yaml", TranscriptionMethod::kHermiteSimpson, 60});
  ASSERT_EQ(mumps.status, PlanStatus::kSolved) << mumps.final_attempt().message;
  ASSERT_EQ(ldl.status, PlanStatus::kSolved) << ldl.final_attempt().message;
  EXPECT_EQ(fallbacks, 0);
  std::printf("divert: tf ldl %.6f s (%d iterations), mumps %.6f s (%d iterations)\n",
              ldl.trajectory.tf, ldl.iterations, mumps.trajectory.tf, mumps.iterations);
  EXPECT_LE(ldl.max_defect, 1e-8);
  EXPECT_LE(ldl.max_violation, 1e-8);
  EXPECT_NEAR(ldl.trajectory.tf, mumps.trajectory.tf, 0.03 * mumps.trajectory.tf);
}

// With a static pivot floor the LDL^T reports the unregularized KKT matrices' inertia as
// MUMPS does, so Ipopt takes MUMPS's path, into MUMPS's local minimum whether it is the
// lower one or not. Min-time landings from two states drawn by bench/planner_robustness
// (seed 1, draws 445 and 476, as its CSV prints them); measured tf without / with the floor
// / MUMPS: 5.6244 / 5.4827 / 5.4827 s (47 iterations with the floor and with MUMPS) and
// 3.2351 / 3.5301 / 3.5301 s (50 and 50).
TEST(KktSolve, StaticPivotingFollowsMumpsIntoItsLocalMinimum) {
  const double drawn[2][5] = {{-4.444008, 2.709616, -1.521075, 1.830783, -2.6500},
                              {-2.901497, 1.649698, 1.455113, 0.830779, 8.5250}};
  for (const auto& x0 : drawn) {  // px, pz, vx, vz, theta in deg (q = 0)
    Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
    s.initial_state << x0[0], x0[1], x0[2], x0[3], x0[4] * testing::kDeg, 0.0;
    PlanProblem problem = scenario_plan_problem(s);
    const GuessTrajectory guess = scenario_lqr_guess(s);
    SolverOptions pivoted;
    pivoted.kkt_pivot_floor = kkt::kStaticPivotFloor;
    const PlanResult ldl = solve_plan(problem, guess, pivoted);
    const KktCounters counters = ldl.final_attempt().kkt;
    EXPECT_EQ(mumps_fallbacks(ldl), 0);
    const PlanResult unpivoted = solve_plan(problem, guess);
    problem.settings.linear_solver = LinearSolver::kMumps;
    const PlanResult mumps = solve_plan(problem, guess);
    ASSERT_EQ(mumps.status, PlanStatus::kSolved) << mumps.final_attempt().message;
    ASSERT_EQ(ldl.status, PlanStatus::kSolved) << ldl.final_attempt().message;
    EXPECT_GT(counters.perturbed_pivots, 0);
    EXPECT_EQ(counters.zero_pivots, 0);  // every zero pivot was perturbed, none regularized
    std::printf("tf: ldl without a pivot floor %.6f s (%d iterations), with %.6f s (%d), "
                "mumps %.6f s (%d)\n", unpivoted.trajectory.tf, unpivoted.iterations,
                ldl.trajectory.tf, ldl.iterations, mumps.trajectory.tf, mumps.iterations);
    EXPECT_LE(ldl.max_defect, 1e-8);
    EXPECT_LE(ldl.max_violation, 1e-8);
    EXPECT_EQ(ldl.iterations, mumps.iterations);
    // Two solves to Ipopt's tolerance on one path; the minima above differ by >= 2.5 %.
    EXPECT_NEAR(ldl.trajectory.tf, mumps.trajectory.tf, 1e-6 * mumps.trajectory.tf);
  }
}

// A plan the LDL^T alone cannot finish (Ipopt misled by a wrong inertia: see
// ipopt_solver.cc) is solved again with MUMPS. Forcing a failure: a tolerance no solver
// meets, so Ipopt stops at an acceptable point; an iteration limit is the caller's, no
// reason to solve again.
TEST(KktSolve, FailedLdlSolveFallsBackToMumps) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  PlanProblem problem = scenario_plan_problem(s);
  SolverOptions unreachable;
  unreachable.numeric_options = {{"tol", 1e-30}};
  unreachable.integer_options = {{"acceptable_iter", 2}};
  const PlanResult r = solve_plan(problem, scenario_lqr_guess(s), unreachable);
  ASSERT_EQ(r.attempts.size(), 2u);  // Ipopt's options: no interior point
  EXPECT_EQ(r.attempts[0].linear_solver, LinearSolver::kLdl);
  EXPECT_EQ(r.attempts[1].linear_solver, LinearSolver::kMumps);
  EXPECT_EQ(r.final_attempt().message, "STOP_AT_ACCEPTABLE_POINT");
  EXPECT_EQ(r.iterations, r.attempts[0].iterations + r.attempts[1].iterations);
  // Without the fallback the ldl run's own result is returned.
  unreachable.mumps_fallback = false;
  const PlanResult ldl_only = solve_plan(problem, scenario_lqr_guess(s), unreachable);
  EXPECT_EQ(mumps_fallbacks(ldl_only), 0);
  EXPECT_NE(ldl_only.final_attempt().message, "SUCCESS");
  EXPECT_LT(ldl_only.iterations, r.iterations);  // r adds the MUMPS run's iterations

  problem.settings.max_iterations = 3;
  const PlanResult limited = solve_plan(problem, scenario_lqr_guess(s));
  EXPECT_EQ(mumps_fallbacks(limited), 0);
  EXPECT_EQ(limited.status, PlanStatus::kIterationLimit);
  EXPECT_EQ(limited.iterations, 3);
}

// The scenario's planner section picks the solver; another value is a FILE:LINE error.
TEST(KktSolve, ScenarioKeySelectsTheLinearSolver) {
  const testing::TempDir dir;
  auto with = [&](const std::string& value) {
    return testing::min_time_scenario_with(dir, "linear_solver.yaml", "linear_solver: " + value);
  };
  EXPECT_EQ(scenario_plan_problem(load_scenario(with("mumps"))).settings.linear_solver, LinearSolver::kMumps);
  EXPECT_EQ(scenario_plan_problem(load_scenario(with("ldl"))).settings.linear_solver, LinearSolver::kLdl);
  testing::expect_load_error(load_scenario, with("pardiso"), "linear_solver", "not one of ldl, mumps");
}

}  // namespace
}  // namespace unthrottled
