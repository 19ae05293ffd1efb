// The compressed Hermite-Simpson form of the spatial transcription (spatial_compressed.h):
// its values are the separated form's at the Hermite midpoints, its exact derivatives match
// central differences, and its plans are the separated form's plans.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/spatial_compressed.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "planner_test_support.h"
#include "spatial_test_support.h"

namespace unthrottled::spatial {
namespace {

using testing::kSource;
using testing::scientific;

// spatial_divert's problem (a 3-D landing with a crosswind) at `segments` segments, solved
// by Ipopt: from the scenario's LQR guess the interior point's paths on the two forms end in
// two local minima 4.3e-5 apart in the objective (2.74718 and 2.74730, the body rates apart
// by up to 3.3 rad/s early in the divert), Ipopt's in the same one on both forms.
PlanProblem divert_problem(int segments, HermiteSimpsonForm form) {
  PlanProblem p = scenario_spatial_plan_problem(load_scenario(kSource + "/scenarios/spatial_divert.yaml"));
  p.settings.segments = segments;
  p.settings.nlp_solver = NlpSolver::kIpopt;
  p.settings.hermite_simpson_form = form;
  return p;
}

Eigen::VectorXd random_iterate(const CompressedTranscription& tr, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd y(tr.variables());
  for (int i = 0; i < y.size(); ++i) y[i] = 0.3 * unit(*rng);
  for (int k = 0; k <= tr.segments(); ++k) {
    double* node = y.data() + tr.node_index(k);
    node[Transcription::kAmplitudeSquared] = 0.06 + 0.03 * unit(*rng);  // A near 0.25 rad
    if (k < tr.segments()) y[tr.midpoint_input_index(k) + 2] = 0.06 + 0.03 * unit(*rng);
  }
  y[tr.tf_index()] = 3.0;
  return y;
}

// The rows are the separated form's at z(y) (Hermite rows dropped), z's midpoint states
// the Hermite interpolant (x_a + x_b)/2 + h/8 (f_a - f_b) written out here.
TEST(SpatialCompressed, ValuesAreTheSeparatedFormsAtTheHermiteMidpoints) {
  const PlanProblem p = divert_problem(4, HermiteSimpsonForm::kCompressed);
  const CompressedTranscription tr(p, nullptr, straight_line_guess(p));
  const Transcription& sep = tr.separated();
  std::mt19937 rng(3);
  const Eigen::VectorXd y = random_iterate(tr, &rng);
  const std::vector<double> z = tr.separated_point(y.data());
  const double h = y[tr.tf_index()] / tr.segments();
  double worst = 0.0;
  for (int k = 0; k < tr.segments(); ++k) {
    const PlanState fa = sep.point_rate(y.data() + tr.node_index(k));
    const PlanState fb = sep.point_rate(y.data() + tr.node_index(k + 1));
    const PlanState xm = 0.5 * (Eigen::Map<const PlanState>(y.data() + tr.node_index(k)) +
                                Eigen::Map<const PlanState>(y.data() + tr.node_index(k + 1))) +
                         h / 8.0 * (fa - fb);
    worst = std::max(worst, (xm - Eigen::Map<const PlanState>(z.data() + Transcription::kStride * (2 * k + 1)))
                                .cwiseAbs()
                                .maxCoeff());
  }
  EXPECT_EQ(worst, 0.0);
  std::vector<double> g(tr.constraints()), gs(sep.constraints());
  tr.constraint_values(y.data(), g.data());
  sep.constraint_values(z.data(), gs.data());
  EXPECT_EQ(sep.defect_rows(), 2 * kPlanStateDim * tr.segments());
  // The Simpson rows first, then every row after the defects.
  for (int k = 0; k < tr.segments(); ++k)
    for (int i = 0; i < kPlanStateDim; ++i)
      EXPECT_EQ(g[kPlanStateDim * k + i], gs[2 * kPlanStateDim * k + i]);
  const int kept = sep.constraints() - kPlanStateDim * tr.segments();
  for (int r = sep.defect_rows(); r < sep.constraints(); ++r)
    EXPECT_EQ(g[r - kPlanStateDim * tr.segments()], gs[r]);
  EXPECT_EQ(tr.constraints(), kept + tr.midpoint_rows());
  EXPECT_EQ(tr.midpoint_rows(), tr.segments());  // pz >= 0 on each midpoint
  EXPECT_EQ(tr.objective(y.data()), sep.objective(z.data()));
}

TEST(SpatialCompressed, JacobianAndHessianMatchCentralDifferences) {
  for (PlanObjective objective : {PlanObjective::kWeightedSum, PlanObjective::kMinTime}) {
    PlanProblem p = divert_problem(3, HermiteSimpsonForm::kCompressed);
    p.settings.objective = objective;
    const CompressedTranscription tr(p, nullptr, straight_line_guess(p));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Eigen::VectorXd y = random_iterate(tr, &rng);
    Eigen::VectorXd lambda(tr.constraints());
    for (int i = 0; i < lambda.size(); ++i) lambda[i] = unit(rng);
    const testing::TranscriptionDerivatives d = testing::transcription_derivatives(tr, y, 0.7, lambda);
    const double jacobian = testing::relative_error(d.jacobian, d.jacobian_numeric);
    const double hessian = testing::relative_error(d.hessian, d.hessian_numeric);
    const double gradient = testing::relative_error(d.gradient, d.gradient_numeric);
    RecordProperty(std::string("errors_") + to_string(objective),
                   scientific(jacobian) + " " + scientific(hessian) + " " + scientific(gradient));
    EXPECT_LT(jacobian, 3e-10);
    ASSERT_TRUE(d.hessian_lower);
    EXPECT_LT(hessian, 1.5e-9);
    EXPECT_LT(gradient, 5e-10);
    EXPECT_TRUE(d.unique_entries);
  }
}

// Both forms of spatial_divert's plan (60 segments): the same optimum, the compressed one
// with 12 N fewer variables and its iterate in the plan layout. Measured: objectives equal
// to 12 digits, states within 5.7e-10 (30 and 32 iterations).
TEST(SpatialCompressed, PlansAreTheSeparatedFormsPlans) {
  const PlanProblem separated = divert_problem(60, HermiteSimpsonForm::kSeparated);
  const PlanProblem compressed = divert_problem(60, HermiteSimpsonForm::kCompressed);
  const GuessTrajectory guess =
      scenario_spatial_lqr_guess(load_scenario(kSource + "/scenarios/spatial_divert.yaml"));
  const PlanResult a = solve_plan(separated, guess);
  const PlanResult b = solve_plan(compressed, guess);
  ASSERT_EQ(a.status, PlanStatus::kSolved);
  ASSERT_EQ(b.status, PlanStatus::kSolved);
  EXPECT_EQ(b.variables, a.variables - kPlanStateDim * 60);
  EXPECT_EQ(b.z.size(), a.z.size());
  const double objective = std::abs(b.objective - a.objective) / std::abs(a.objective);
  double dx = 0.0;
  ASSERT_EQ(a.trajectory.plan_x.size(), b.trajectory.plan_x.size());
  for (std::size_t j = 0; j < a.trajectory.plan_x.size(); ++j)
    dx = std::max(dx, (a.trajectory.plan_x[j] - b.trajectory.plan_x[j]).cwiseAbs().maxCoeff());
  RecordProperty("objective_relative", scientific(objective));
  RecordProperty("states", scientific(dx));
  RecordProperty("iterations", std::to_string(a.iterations) + " " + std::to_string(b.iterations));
  EXPECT_LT(objective, 1e-8);
  EXPECT_LT(dx, 1e-6);
  EXPECT_LT(b.max_defect, 1e-9);
}

}  // namespace
}  // namespace unthrottled::spatial
