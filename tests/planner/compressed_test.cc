// The compressed Hermite-Simpson form: its values are the separated form's at the Hermite
// midpoints, its exact Jacobian and Hessian of the Lagrangian match central differences,
// and its plans are the separated form's (same discrete problem, same optimum), with
// multipliers that satisfy the separated form's optimality conditions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "unthrottled/planner/compressed_transcription.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/dynamics.h"
#include "planner_test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;

PlanProblem compressed_problem(const std::string& scenario) {
  PlanProblem p = scenario_plan_problem(load_scenario(kSource + "/scenarios/" + scenario));
  p.settings.transcription = TranscriptionMethod::kHermiteSimpson;
  p.settings.hermite_simpson_form = HermiteSimpsonForm::kCompressed;
  return p;
}

// A random compressed iterate: states and inputs in [-0.3, 0.3], dT in [-1.5, -0.5] N.
Eigen::VectorXd random_iterate(const CompressedTranscription& tr, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd y(tr.variables());
  for (int i = 0; i < y.size(); ++i) y[i] = 0.3 * unit(*rng);
  for (int k = 0; k <= tr.segments(); ++k) {
    y[tr.node_index(k) + kStateDim + input::kThrustIncrement] = -1.0 + 0.5 * unit(*rng);
    if (k < tr.segments()) y[tr.midpoint_input_index(k) + input::kThrustIncrement] = -1.0 + 0.5 * unit(*rng);
  }
  y[tr.tf_index()] = 3.0;
  return y;
}

TEST(CompressedHermiteSimpson, ValuesAreTheSeparatedFormsAtTheHermiteMidpoints) {
  PlanProblem p = compressed_problem("paper_landing_min_time.yaml");
  p.settings.segments = 4;
  p.settings.objective = PlanObjective::kWeightedSum;
  p.settings.glide_slope = 0.4;
  const CompressedTranscription tr(p);
  const Transcription& sep = tr.separated();
  const int n_segments = 4;
  ASSERT_EQ(tr.variables(), 10 * n_segments + 9);
  // Rows: the separated rows less 6 Hermite rows per segment, plus pz >= 0 and the pitch
  // bound on every midpoint state.
  ASSERT_EQ(tr.constraints(), sep.constraints() - 6 * n_segments + 2 * n_segments);
  std::mt19937 rng(11);
  const Eigen::VectorXd y = random_iterate(tr, &rng);
  const std::vector<double> z = tr.separated_point(y.data());
  // The midpoint states: x_m = (x_a + x_b)/2 + h/8 (f_a - f_b) from sim's dynamics.
  const double h = y[tr.tf_index()] / n_segments;
  for (int k = 0; k < n_segments; ++k) {
    const State xa = y.segment<kStateDim>(tr.node_index(k)), xb = y.segment<kStateDim>(tr.node_index(k + 1));
    const Input ua = y.segment<kInputDim>(tr.node_index(k) + kStateDim);
    const Input ub = y.segment<kInputDim>(tr.node_index(k + 1) + kStateDim);
    const State expected = 0.5 * (xa + xb) + h / 8.0 * (averaged_dynamics(xa, ua, p.vehicle) -
                                                         averaged_dynamics(xb, ub, p.vehicle));
    const Eigen::Map<const State> midpoint(z.data() + Transcription::kStride * (2 * k + 1));
    EXPECT_LT((midpoint - expected).cwiseAbs().maxCoeff(), 1e-15) << "segment " << k;
    const Eigen::Map<const Input> um(z.data() + Transcription::kStride * (2 * k + 1) + kStateDim);
    EXPECT_EQ(um, Input(y.segment<kInputDim>(tr.midpoint_input_index(k))));
  }
  std::vector<double> gs(sep.constraints()), gc(tr.constraints());
  sep.constraint_values(z.data(), gs.data());
  tr.constraint_values(y.data(), gc.data());
  int kept = 0;
  for (int r = 0; r < sep.constraints(); ++r) {
    const bool hermite = r < sep.defect_rows() && r % 12 >= 6;
    // At the interpolated midpoints the Hermite defects vanish (rounding: measured 1e-17).
    if (hermite) EXPECT_LT(std::abs(gs[r]), 1e-15) << sep.constraint_name(r, z.data());
    else EXPECT_EQ(gc[kept++], gs[r]) << sep.constraint_name(r, z.data());
  }
  for (int k = 0; k < n_segments; ++k) {  // the midpoint rows: pz_m, theta_m
    EXPECT_EQ(gc[kept + 2 * k], z[Transcription::kStride * (2 * k + 1) + state::kPz]);
    EXPECT_EQ(gc[kept + 2 * k + 1], z[Transcription::kStride * (2 * k + 1) + state::kTheta]);
  }
  EXPECT_EQ(tr.objective(y.data()), sep.objective(z.data()));
}

TEST(CompressedHermiteSimpson, JacobianAndHessianMatchCentralDifferences) {
  for (ThrustFactorModel model : {ThrustFactorModel(ThrustFactorModel::kPaper),
                                  ThrustFactorModel(ThrustFactorModel::kBessel),
                                  ThrustFactorModel(ThrustFactorModel::kBessel, 1.37)}) {
    PlanProblem p = compressed_problem("paper_landing_min_time.yaml");
    p.settings.segments = 3;
    p.settings.objective = PlanObjective::kWeightedSum;  // every objective term
    p.settings.glide_slope = 0.4;
    p.thrust_factor_model = model;
    const CompressedTranscription tr(p);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Eigen::VectorXd y = random_iterate(tr, &rng);
    Eigen::VectorXd lambda(tr.constraints());
    for (int i = 0; i < lambda.size(); ++i) lambda[i] = unit(rng);
    const testing::TranscriptionDerivatives d = testing::transcription_derivatives(tr, y, 0.7, lambda);
    // Central differences: measured at most 5.6e-11 (Jacobian), 1.1e-10 (Hessian, from
    // differences of the Lagrangian gradient), 1.3e-10 (objective gradient); bounds ~5x.
    EXPECT_LT(testing::relative_error(d.jacobian, d.jacobian_numeric), 3e-10);
    ASSERT_TRUE(d.hessian_lower) << "not lower triangle";
    EXPECT_LT(testing::relative_error(d.hessian, d.hessian_numeric), 6e-10);
    EXPECT_LT(testing::relative_error(d.gradient, d.gradient_numeric), 6e-10);
    EXPECT_TRUE(d.unique_entries);
  }
}

// kAuto is the compressed form without a motor, the separated one with a motor; the
// compressed form itself rejects a motor problem.
TEST(CompressedHermiteSimpson, AutoFormIsCompressedWithoutAMotorOnly) {
  PlanProblem plain = compressed_problem("paper_landing_min_time.yaml");
  plain.settings.hermite_simpson_form = HermiteSimpsonForm::kAuto;
  EXPECT_NE(dynamic_cast<const CompressedTranscription*>(make_collocation(plain).get()), nullptr);
  plain.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  EXPECT_NE(dynamic_cast<const Transcription*>(make_collocation(plain).get()), nullptr);
  PlanProblem motor = scenario_plan_problem(load_scenario(kSource + "/scenarios/solid_landing.yaml"));
  ASSERT_TRUE(motor.motor.has_value());
  motor.settings.hermite_simpson_form = HermiteSimpsonForm::kAuto;
  EXPECT_NE(dynamic_cast<const Transcription*>(make_collocation(motor).get()), nullptr);
  motor.settings.hermite_simpson_form = HermiteSimpsonForm::kCompressed;
  EXPECT_THROW(make_collocation(motor), std::invalid_argument);
}

GuessTrajectory scenario_guess(const Scenario& s, const PlanProblem& p) {
  return p.settings.initial_guess == InitialGuessKind::kStraightLine ? straight_line_guess(p)
                                                                     : scenario_lqr_guess(s);
}

// Both forms of each scenario's plan: the same optimum (objective, states, inputs), the
// compressed one with fewer variables and rows and its iterate in the plan layout, from
// which a warm re-solve converges in a few iterations.
TEST(CompressedHermiteSimpson, PlansAreTheSeparatedFormsPlans) {
  for (const char* name : {"paper_landing.yaml", "paper_landing_min_effort.yaml",
                           "paper_landing_min_time.yaml", "divert.yaml"}) {
    const Scenario s = load_scenario(kSource + "/scenarios/" + name);
    PlanProblem separated = scenario_plan_problem(s);
    separated.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
    // Ipopt on both forms: the interior point's paths on the two forms part on divert.yaml
    // (two local minima 5.1 % apart in the objective).
    separated.settings.nlp_solver = NlpSolver::kIpopt;
    PlanProblem compressed = separated;
    compressed.settings.hermite_simpson_form = HermiteSimpsonForm::kCompressed;
    const GuessTrajectory guess = scenario_guess(s, separated);
    const PlanResult a = solve_plan(separated, guess);
    const PlanResult b = solve_plan(compressed, guess);
    ASSERT_EQ(a.status, PlanStatus::kSolved) << name;
    ASSERT_EQ(b.status, PlanStatus::kSolved) << name;
    const int segments = separated.settings.segments;
    EXPECT_EQ(b.variables, a.variables - 6 * segments) << name;
    EXPECT_EQ(b.z.size(), a.z.size()) << name;
    EXPECT_EQ(b.lambda.size(), a.lambda.size()) << name;
    // Measured over the four: objectives within 3.6e-11 relative, states within 6.7e-7,
    // inputs within 7.1e-7 (both solves stop within Ipopt's tolerance, on different paths).
    EXPECT_LT(std::abs(b.objective - a.objective), 2e-10 * std::abs(a.objective)) << name;
    ASSERT_EQ(a.trajectory.x.size(), b.trajectory.x.size());
    double dx = 0.0, du = 0.0;
    for (std::size_t j = 0; j < a.trajectory.x.size(); ++j) {
      dx = std::max(dx, (a.trajectory.x[j] - b.trajectory.x[j]).cwiseAbs().maxCoeff());
      du = std::max(du, (a.trajectory.u[j] - b.trajectory.u[j]).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(dx, 3e-6) << name;
    EXPECT_LT(du, 3e-6) << name;
    EXPECT_LT(b.max_defect, 1e-9) << name;  // Ipopt's constraint tolerance 1e-10 (max 9.6e-11)
    const PlanResult warm = solve_plan(compressed, warm_start_guess(b));
    EXPECT_EQ(warm.status, PlanStatus::kSolved) << name;
    // Measured 1-3 iterations, objectives within 5.0e-9 relative: the warm start's monotone
    // barrier ends near mu = 10 x the start's complementarity (ipopt_solver.cc).
    EXPECT_LE(warm.iterations, 4) << name;
    EXPECT_LT(std::abs(warm.objective - b.objective), 3e-8 * std::abs(b.objective)) << name;
  }
}

// The compressed solve's multipliers in the plan layout are the separated form's: with them
// the separated Lagrangian is stationary, grad J + J^T lambda - z_L + z_U = 0, at the plan.
TEST(CompressedHermiteSimpson, PlanLayoutMultipliersMakeTheSeparatedLagrangianStationary) {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_effort.yaml");
  PlanProblem p = scenario_plan_problem(s);
  p.settings.segments = 20;
  p.settings.hermite_simpson_form = HermiteSimpsonForm::kCompressed;
  p.settings.nlp_solver = NlpSolver::kIpopt;  // Ipopt's multipliers, mapped to the plan layout
  const PlanResult r = solve_plan(p, straight_line_guess(p));
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  PlanProblem q = p;
  q.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  const Transcription sep(q);
  const int n = sep.variables();
  ASSERT_EQ(r.z.size(), n);
  const double worst = testing::free_stationarity(sep, r);
  double hermite = 0.0;
  for (int r2 = 0; r2 < sep.defect_rows(); ++r2)
    if (r2 % 12 >= 6) hermite = std::max(hermite, std::abs(r.lambda[r2]));
  EXPECT_LT(worst, 1e-12);  // measured 2.4e-14
  EXPECT_GT(hermite, 1e-3);  // the Hermite rows carry multipliers: the check is not vacuous
}

}  // namespace
}  // namespace unthrottled
