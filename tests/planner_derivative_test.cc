// The planner's derivatives: Ipopt's own derivative checker (first and second order) on
// the paper scenario reports no errors, and the sparse Jacobian and Hessian of the
// Lagrangian match central differences of the constraint values and of the Lagrangian
// gradient at a random point, for both transcriptions and both thrust-factor models.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "app/scenario.h"
#include "app/scenario_planner.h"
#include "planner/planner.h"
#include "planner/transcription.h"
#include "test_support.h"

namespace unthrottled {
namespace {

const std::string kSource = UNTHROTTLED_SOURCE_DIR;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs Ipopt's derivative checker at the starting point (max_iter 0: check, then stop).
std::string ipopt_derivative_check(const PlanProblem& problem, const GuessTrajectory& guess,
                                   const std::string& tag) {
  const std::string file =
      (std::filesystem::temp_directory_path() / ("planner_derivative_" + tag + ".txt")).string();
  SolverOptions options;
  options.output_file = file;
  options.file_print_level = 5;
  options.string_options = {{"derivative_test", "second-order"}};
  options.integer_options = {{"max_iter", 0}};
  solve_plan(problem, guess, options);
  const std::string text = read_text(file);
  std::filesystem::remove(file);
  return text;
}

TEST(PlannerDerivatives, IpoptCheckerFindsNoErrorsOnPaperScenario) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing.yaml");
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
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing.yaml");
  PlanProblem problem = scenario_plan_problem(s);
  // Every objective term, the glide slope and the bessel coupling.
  problem.settings.objective = PlanObjective::kWeightedSum;
  problem.settings.time_weight = 0.5;
  problem.settings.glide_slope = 0.5;
  for (TranscriptionMethod method :
       {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
    for (ThrustFactorModel model : {ThrustFactorModel::kPaper, ThrustFactorModel::kBessel}) {
      PlanProblem p = problem;
      p.settings.transcription = method;
      p.settings.segments = 8;
      p.thrust_factor_model = model;
      const std::string tag = std::string(to_string(method)) +
                              (model == ThrustFactorModel::kBessel ? "_bessel" : "_paper");
      const std::string log = ipopt_derivative_check(p, scenario_lqr_guess(s), tag);
      EXPECT_NE(log.find("No errors detected by derivative checker."), std::string::npos)
          << tag << "\n" << log;
    }
  }
}

// Dense matrix of sparse triplets (duplicates summed); `symmetric` mirrors the lower part.
Eigen::MatrixXd dense(int rows, int cols, const std::vector<int>& r, const std::vector<int>& c,
                      const std::vector<double>& v, bool symmetric) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, cols);
  for (std::size_t k = 0; k < v.size(); ++k) {
    m(r[k], c[k]) += v[k];
    if (symmetric && r[k] != c[k]) m(c[k], r[k]) += v[k];
  }
  return m;
}

TEST(PlannerDerivatives, SparseJacobianAndHessianMatchCentralDifferences) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing.yaml");
  for (TranscriptionMethod method :
       {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
    for (ThrustFactorModel model : {ThrustFactorModel::kPaper, ThrustFactorModel::kBessel}) {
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
        z[Transcription::kStride * j + kStateDim + 1] = -1.0 + 0.5 * unit(rng);  // dT < 0
      }
      z[tr.tf_index()] = 3.0;
      for (int i = 0; i < m; ++i) lambda[i] = unit(rng);
      const double sigma = 0.7;

      std::vector<int> jr(tr.jacobian_nonzeros()), jc(tr.jacobian_nonzeros());
      std::vector<double> jv(tr.jacobian_nonzeros());
      tr.jacobian_structure(jr.data(), jc.data());
      tr.jacobian_values(z.data(), jv.data());
      const auto g = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd out(m);
        tr.constraint_values(x.data(), out.data());
        return out;
      };
      const Eigen::MatrixXd j_sparse = dense(m, n, jr, jc, jv, false);
      const Eigen::MatrixXd j_numeric = testing::numerical_jacobian(g, z);
      EXPECT_LT(testing::relative_error(j_sparse, j_numeric), 1e-7) << to_string(method);

      // Gradient of the Lagrangian sigma J + lambda^T g, from the exact first derivatives.
      const auto lagrangian_gradient = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd grad(n);
        tr.objective_gradient(x.data(), grad.data());
        std::vector<double> values(jv.size());
        tr.jacobian_values(x.data(), values.data());
        Eigen::VectorXd out = sigma * grad;
        for (std::size_t k = 0; k < values.size(); ++k) out[jc[k]] += lambda[jr[k]] * values[k];
        return out;
      };
      std::vector<int> hr(tr.hessian_nonzeros()), hc(tr.hessian_nonzeros());
      std::vector<double> hv(tr.hessian_nonzeros());
      tr.hessian_structure(hr.data(), hc.data());
      tr.hessian_values(z.data(), sigma, lambda.data(), hv.data());
      for (std::size_t k = 0; k < hr.size(); ++k) ASSERT_GE(hr[k], hc[k]) << "not lower triangle";
      const Eigen::MatrixXd h_sparse = dense(n, n, hr, hc, hv, true);
      const Eigen::MatrixXd h_numeric = testing::numerical_jacobian(lagrangian_gradient, z);
      EXPECT_LT(testing::relative_error(h_sparse, h_numeric), 1e-7) << to_string(method);

      // Objective gradient against differences of the objective.
      const auto f = [&](const Eigen::VectorXd& x) {
        return Eigen::VectorXd::Constant(1, tr.objective(x.data()));
      };
      Eigen::VectorXd grad(n);
      tr.objective_gradient(z.data(), grad.data());
      EXPECT_LT(testing::relative_error(grad.transpose(), testing::numerical_jacobian(f, z)), 1e-8);

      // No duplicate entries in either pattern.
      std::set<std::pair<int, int>> seen;
      for (std::size_t k = 0; k < jr.size(); ++k) EXPECT_TRUE(seen.insert({jr[k], jc[k]}).second);
      seen.clear();
      for (std::size_t k = 0; k < hr.size(); ++k) EXPECT_TRUE(seen.insert({hr[k], hc[k]}).second);
    }
  }
}

}  // namespace
}  // namespace unthrottled
