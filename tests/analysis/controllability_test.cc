// Controllability of the extended system s = [vx, vz, theta, q, delta] (paper Sec. 2.2):
// the automatic-differentiation brackets against finite differences of the lower brackets,
// the ranks the paper states (Kalman 4, Lie 5 at hover), the drop at T = 0, the admissible
// T/W interval (the command: tests/cli/controllability_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "unthrottled/analysis/controllability.h"
#include "unthrottled/sim/vehicle.h"
#include "test_support.h"

namespace unthrottled {
namespace {
using testing::kDeg;

ExtendedState generic_state() {
  ExtendedState s;
  s << 0.7, -0.4, 12 * kDeg, 0.9, -7 * kDeg;
  return s;
}

/// Jacobian of a field R^5 -> R^5 by test_support's central differences.
template <class Field>
Eigen::MatrixXd jacobian_fd(const Field& field, const ExtendedState& s) {
  return testing::numerical_jacobian(
      [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return field(ExtendedState(x)); }, s);
}

TEST(LieBrackets, MatchFiniteDifferencesOfTheLowerBrackets) {
  const Vehicle v = paper_vehicle();
  const ExtendedState s = generic_state();
  const auto f = [&](const ExtendedState& x) { return extended_drift(x, v); };
  const auto column = [&](int k) {
    return [&v, k](const ExtendedState& x) -> ExtendedState { return lie_bracket_matrix(x, v).col(k); };
  };
  const ExtendedMatrix m = lie_bracket_matrix(s, v);
  ExtendedState g = ExtendedState::Zero();
  g[extended::kDelta] = 1.0;
  const Eigen::MatrixXd df = jacobian_fd(f, s);
  // [a, b] = Db a - Da b with g constant: Dg = 0.
  const Eigen::VectorXd fg = -df * g;
  const Eigen::VectorXd ffg = jacobian_fd(column(1), s) * f(s) - df * m.col(1);
  const Eigen::VectorXd fffg = jacobian_fd(column(2), s) * f(s) - df * m.col(2);
  const Eigen::VectorXd fgg = -jacobian_fd(column(1), s) * g;
  // Central differences with h = 1e-6 on entries up to (T l / J)^3 ~ 2e6: truncation
  // ~h^2 and rounding ~1e-16/h relative, compounded once per bracket level. Measured
  // 9.5e-12, 2.9e-11, 1.1e-10, 3.1e-10 for [f,g], [f,[f,g]], [f,[f,[f,g]]], [[f,g],g];
  // bounds 5x.
  EXPECT_LT(testing::relative_error(m.col(0), g), 1e-15);
  EXPECT_LT(testing::relative_error(m.col(1), fg), 5e-11);
  EXPECT_LT(testing::relative_error(m.col(2), ffg), 1.5e-10);
  EXPECT_LT(testing::relative_error(m.col(3), fffg), 5e-10);
  EXPECT_LT(testing::relative_error(m.col(4), fgg), 1.5e-9);
}

TEST(LieBrackets, KalmanMatrixUsesTheLinearization) {
  const Vehicle v = paper_vehicle();
  const ExtendedState s = generic_state();
  const Eigen::MatrixXd a = jacobian_fd([&](const ExtendedState& x) { return extended_drift(x, v); }, s);
  const ExtendedMatrix k = kalman_matrix(s, v);
  Eigen::VectorXd column = Eigen::VectorXd::Unit(5, extended::kDelta);
  for (int i = 0; i < kExtendedDim; ++i, column = a * column)
    EXPECT_LT(testing::relative_error(k.col(i), column), 5e-10) << i;  // FD of a: measured 1.1e-10
}

TEST(Controllability, PaperRanksAtHover) {
  const ControllabilityPoint p = controllability_at("hover", ExtendedState::Zero(), paper_vehicle());
  EXPECT_EQ(p.kalman_rank, 4);  // the vz row of the Kalman matrix is zero at hover
  EXPECT_EQ(p.lie_rank, 5);     // [[f,g],g] moves vz
  const ExtendedMatrix k = kalman_matrix(ExtendedState::Zero(), paper_vehicle());
  EXPECT_EQ(k.row(extended::kVz).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(std::abs(p.lie_matrix(extended::kVz, 4)), 1.0);  // T/m = 10.1 m/s^2
  // The smallest normalized singular value is well clear of the 1e-9 rank tolerance.
  EXPECT_GT(p.lie_singular_values.minCoeff(), 1e-4);
}

TEST(Controllability, RankDropsAtZeroThrust) {
  const ControllabilityReport r = controllability_report(paper_vehicle(), ThrustFactorModel::kPaper);
  ASSERT_FALSE(r.points.empty());
  EXPECT_EQ(r.points.front().label, "hover");
  for (const auto& p : r.points) EXPECT_EQ(p.lie_rank, 5) << p.label;
  // No thrust: f no longer depends on delta, every bracket with g vanishes; only g is left.
  EXPECT_EQ(r.zero_thrust.thrust, 0.0);
  EXPECT_EQ(r.zero_thrust.lie_rank, 1);
  EXPECT_EQ(r.zero_thrust.kalman_rank, 1);
}

TEST(Controllability, AdmissibleThrustToWeight) {
  const ControllabilityReport r = controllability_report(paper_vehicle(), ThrustFactorModel::kPaper);
  EXPECT_DOUBLE_EQ(r.min_thrust_to_weight, 1.0);
  EXPECT_NEAR(r.max_thrust_to_weight, 2.0 / (1.0 + std::cos(30 * kDeg)), 1e-12);  // eq. 29
  EXPECT_NEAR(r.thrust_to_weight, 1.03, 1e-4);
  EXPECT_TRUE(r.hover_capable);
}

TEST(Controllability, NumericalRankScalesColumns) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(3, 3);
  m(2, 2) = 1e-12;  // a tiny but independent column
  EXPECT_EQ(numerical_rank(m), 3);
  m.col(2) = 1e6 * m.col(0);
  EXPECT_EQ(numerical_rank(m), 2);
  EXPECT_EQ(numerical_rank(Eigen::MatrixXd::Zero(3, 3)), 0);
}

}  // namespace
}  // namespace unthrottled
