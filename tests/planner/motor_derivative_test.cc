// The planner's derivatives with a solid motor: the entries a motor adds (powered duration
// through T(tau), m(tau), J(tau); ignition time through the coast rows; the centered and
// motor-effort objectives) match central differences of the constraint values, of the
// objective and of the Lagrangian gradient, and Ipopt's own checker reports no errors.
// Tolerance 1e-7 relative, as the constant-thrust derivative test: central differences with
// h = 1e-6 max(1, |z_i|) have truncation O(h^2 f''') ~ 1e-12 and rounding ~1e-10 / h ~ 1e-10
// relative to entries of order 1-100. The random points avoid the curve's knots by more
// than the step (a knot within 3e-6 s of one of ~30 points is a ~1e-4 chance per draw, and
// the seed is fixed), where T(tau) has a kink and differences would not converge.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"
#include "planner_test_support.h"

namespace unthrottled {
namespace {

// A G-class curve shape (knots from the AeroTech G25 file, shortened) and a flat curve.
ThrustCurve g_like_curve() {
  ThrustCurve c;
  c.name = "G-LIKE";
  c.propellant_mass = 0.0625;
  c.loaded_mass = 0.1197;
  c.points = {{0.035, 30.5}, {0.13, 40.7}, {0.65, 37.6}, {1.8, 35.3}, {2.6, 24.3},
              {3.8, 7.6},    {4.8, 0.0}};
  return c;
}

ThrustCurve flat_curve(double thrust, double burn_time, double propellant_mass) {
  ThrustCurve c;
  c.name = "FLAT";
  c.propellant_mass = propellant_mass;
  c.loaded_mass = 2.0 * propellant_mass;
  c.points = {{0.0, thrust}, {burn_time - 0.01, thrust}, {burn_time, 0.0}};
  return c;
}

PlanProblem motor_problem(const ThrustCurve& curve) {
  PlanProblem p;
  p.vehicle = paper_vehicle();
  p.vehicle.mass = 2.7;
  p.vehicle.inertia = 0.11;
  p.motor = Motor(curve, 0.0, true);
  p.initial_state << -3.0, 30.0, 0.4, -12.0, 0.02, 0.05;
  p.settings.tf_min = 0.5;
  p.settings.tf_max = 4.0;
  return p;
}

void check_derivatives(const PlanProblem& p, const std::string& tag, unsigned seed) {
  const Transcription tr(p);
  ASSERT_TRUE(tr.has_motor());
  const int n = tr.variables(), m = tr.constraints();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd z(n), lambda(m);
  for (int i = 0; i < n; ++i) z[i] = 0.3 * unit(rng);
  for (int j = 0; j < tr.points(); ++j) {
    z[Transcription::kStride * j + kStateDim + input::kThrustIncrement] = -1.0 + 0.5 * unit(rng);  // dT < 0
  }
  z[tr.tf_index()] = 2.3 + 0.2 * unit(rng);        // powered duration, s
  z[tr.ignition_index()] = 0.8 + 0.3 * unit(rng);  // ignition time, s
  for (int i = 0; i < m; ++i) lambda[i] = unit(rng);
  const double sigma = 0.7;

  const testing::TranscriptionDerivatives d = testing::transcription_derivatives(tr, z, sigma, lambda);
  // Central differences: measured at most 1.2e-10 (Jacobian), 3.8e-10 (its motor columns),
  // 5.2e-10 (Hessian), 4.1e-10 (its motor columns), 1.6e-9 (objective gradient); bounds ~5x.
  EXPECT_LT(testing::relative_error(d.jacobian, d.jacobian_numeric), 6e-10) << tag;
  // The columns of the powered duration and the ignition time on their own (they are
  // small beside the defects' identity entries).
  for (int col : {tr.tf_index(), tr.ignition_index()}) {
    EXPECT_LT(testing::relative_error(d.jacobian.col(col), d.jacobian_numeric.col(col)), 2e-9)
        << tag << " column " << col;
    EXPECT_GT(d.jacobian_numeric.col(col).cwiseAbs().maxCoeff(), 1e-3) << tag << " column " << col;
  }
  ASSERT_TRUE(d.hessian_lower) << "not lower triangle";
  EXPECT_LT(testing::relative_error(d.hessian, d.hessian_numeric), 2.5e-9) << tag;
  for (int col : {tr.tf_index(), tr.ignition_index()}) {
    EXPECT_LT(testing::relative_error(d.hessian.col(col), d.hessian_numeric.col(col)), 2e-9)
        << tag << " Hessian column " << col;
  }
  EXPECT_LT(testing::relative_error(d.gradient, d.gradient_numeric), 8e-9) << tag;
  EXPECT_TRUE(d.unique_entries) << tag;
}

TEST(PlannerMotorDerivatives, SparseJacobianAndHessianMatchCentralDifferences) {
  unsigned seed = 11;
  for (const ThrustCurve& curve : {g_like_curve(), flat_curve(36.0, 5.0, 0.06)}) {
    for (TranscriptionMethod method :
         {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
      for (PlanObjective objective : {PlanObjective::kWeightedSum, PlanObjective::kCentered}) {
        for (ThrustFactorModel model : {ThrustFactorModel(ThrustFactorModel::kPaper), ThrustFactorModel(ThrustFactorModel::kBessel), ThrustFactorModel(ThrustFactorModel::kBessel, 1.37)}) {
          PlanProblem p = motor_problem(curve);
          p.settings.transcription = method;
          p.settings.segments = 4;
          p.settings.objective = objective;
          p.settings.time_weight = 0.5;
          p.settings.glide_slope = 0.4;
          p.thrust_factor_model = model;
          const std::string tag = curve.name + " " + to_string(method) + " " +
                                  to_string(objective) +
                                  (model.shape == ThrustFactorShape::kBessel ? " bessel" : " paper") + (model.amplitude_gain != 1.0 ? " swing" : "");
          check_derivatives(p, tag, seed++);
        }
      }
    }
  }
}


// Ipopt's checker (first and second order) at the ignition guess of a G-like problem:
// an implementation independent of our central differences.
TEST(PlannerMotorDerivatives, IpoptCheckerFindsNoErrors) {
  for (PlanObjective objective : {PlanObjective::kMinTime, PlanObjective::kCentered}) {
    PlanProblem p = motor_problem(g_like_curve());
    p.settings.segments = 6;
    p.settings.objective = objective;
    p.settings.regularization = 0.1;
    const testing::TempDir dir(to_string(objective));
    const std::string file = (dir / "ipopt.txt").string();
    SolverOptions options;
    options.output_file = file;
    options.string_options = {{"derivative_test", "second-order"}};
    options.integer_options = {{"max_iter", 0}};
    solve_plan(p, ignition_guess(p), options);
    const std::string log = testing::read_file(file);
    ASSERT_NE(log.find("Starting derivative checker for second derivatives"), std::string::npos) << log;
    EXPECT_NE(log.find("No errors detected by derivative checker."), std::string::npos)
        << to_string(objective) << "\n" << log;
  }
}

}  // namespace
}  // namespace unthrottled
