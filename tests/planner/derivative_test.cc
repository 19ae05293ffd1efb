// The planner's derivatives: Ipopt's own derivative checker (first and second order) on
// the paper scenario reports no errors, and the sparse Jacobian and Hessian of the
// Lagrangian match central differences of the constraint values and of the Lagrangian
// gradient at a random point, for both transcriptions and both thrust-factor models.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"
#include "planner_test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;


// Runs Ipopt's derivative checker at the starting point (max_iter 0: check, then stop).
std::string ipopt_derivative_check(const PlanProblem& problem, const GuessTrajectory& guess,
                                   const std::string& tag) {
  const testing::TempDir dir(tag);
  const std::string file = (dir / "ipopt.txt").string();
  SolverOptions options;
  options.output_file = file;
  options.file_print_level = 5;
  options.string_options = {{"derivative_test", "second-order"}};
  options.integer_options = {{"max_iter", 0}};
  solve_plan(problem, guess, options);
  return testing::read_file(file);
}

TEST(PlannerDerivatives, IpoptCheckerFindsNoErrorsOnPaperScenario) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  // N = 10 rather than the scenario's 60: Ipopt 3.11's checker searches the sparse
  // pattern for every entry (quadratic in n) and takes minutes at N = 60. The pattern is
  // the same per segment for any N, and the central-difference test below covers it too.
  PlanProblem problem = scenario_plan_problem(s);
  problem.settings.segments = 10;
  const std::string log = ipopt_derivative_check(problem, scenario_lqr_guess(s), "paper");
  ASSERT_NE(log.find("Starting derivative checker for second derivatives"), std::string::npos) << log;
  EXPECT_NE(log.find("No errors detected by derivative checker."), std::string::npos) << log;
  EXPECT_EQ(log.find("Derivative checker detected"), std::string::npos) << log;
}

TEST(PlannerDerivatives, IpoptCheckerFindsNoErrorsOnOtherVariants) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  PlanProblem problem = scenario_plan_problem(s);
  // Every objective term, the glide slope and the bessel coupling.
  problem.settings.objective = PlanObjective::kWeightedSum;
  problem.settings.time_weight = 0.5;
  problem.settings.glide_slope = 0.5;
  for (TranscriptionMethod method :
       {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
    for (ThrustFactorModel model : {ThrustFactorModel(ThrustFactorModel::kPaper), ThrustFactorModel(ThrustFactorModel::kBessel), ThrustFactorModel(ThrustFactorModel::kBessel, 1.37)}) {
      PlanProblem p = problem;
      p.settings.transcription = method;
      p.settings.segments = 8;
      p.thrust_factor_model = model;
      const std::string tag = std::string(to_string(method)) +
                              (model.shape == ThrustFactorShape::kBessel ? "_bessel" : "_paper") + (model.amplitude_gain != 1.0 ? "_swing" : "");
      const std::string log = ipopt_derivative_check(p, scenario_lqr_guess(s), tag);
      EXPECT_NE(log.find("No errors detected by derivative checker."), std::string::npos)
          << tag << "\n" << log;
    }
  }
}

TEST(PlannerDerivatives, SparseJacobianAndHessianMatchCentralDifferences) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  for (TranscriptionMethod method :
       {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
    for (ThrustFactorModel model : {ThrustFactorModel(ThrustFactorModel::kPaper), ThrustFactorModel(ThrustFactorModel::kBessel), ThrustFactorModel(ThrustFactorModel::kBessel, 1.37)}) {
      PlanProblem p = scenario_plan_problem(s);
      p.settings.transcription = method;
      p.settings.segments = 3;
      p.settings.objective = PlanObjective::kWeightedSum;
      p.settings.glide_slope = 0.4;
      p.thrust_factor_model = model;
      const Transcription tr(p);
      const int n = tr.variables(), m = tr.constraints();
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      Eigen::VectorXd z(n), lambda(m);
      for (int i = 0; i < n; ++i) z[i] = 0.3 * unit(rng);
      for (int j = 0; j < tr.points(); ++j) {
        z[Transcription::kStride * j + kStateDim + input::kThrustIncrement] = -1.0 + 0.5 * unit(rng);  // dT < 0
      }
      z[tr.tf_index()] = 3.0;
      for (int i = 0; i < m; ++i) lambda[i] = unit(rng);
      const double sigma = 0.7;

      const testing::TranscriptionDerivatives d =
          testing::transcription_derivatives(tr, z, sigma, lambda);
      // Central differences: measured at most 6.2e-11 (Jacobian), 2.7e-10 (Hessian, from
      // differences of the Lagrangian gradient), 1.1e-10 (objective gradient); bounds ~5x.
      EXPECT_LT(testing::relative_error(d.jacobian, d.jacobian_numeric), 3e-10) << to_string(method);
      ASSERT_TRUE(d.hessian_lower) << "not lower triangle";
      EXPECT_LT(testing::relative_error(d.hessian, d.hessian_numeric), 1.5e-9) << to_string(method);
      // Objective gradient against differences of the objective.
      EXPECT_LT(testing::relative_error(d.gradient, d.gradient_numeric), 5e-10);
      // No duplicate entries in either pattern.
      EXPECT_TRUE(d.unique_entries);
    }
  }
}

}  // namespace
}  // namespace unthrottled
