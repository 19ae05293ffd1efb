// Controllability of the spatial extended system s = [v, q_v, w, delta_1, delta_2]: the AD
// brackets against finite differences of the lower brackets, the ranks against an analytic
// argument, and the in-plane block against the planar analysis (a second implementation).
//
// The argument, at hover with the axisymmetric paper vehicle and roll free: the gimbal
// point lies on the roll axis, so no gimbal angle makes a roll moment, and with Jx = Jy the
// gyroscopic roll term (Jx - Jy) wx wy / Jz vanishes: Jz wz' = 0 identically, wz is a first
// integral and no bracket of any order moves it. The linearization at hover is two copies
// of the planar lateral chain delta -> w -> tilt -> horizontal velocity (x-z and its mirror
// y-z): 8 directions; vz (second order in delta, as in the planar case), the roll angle
// (second order: the bracket of the tilt-x and tilt-y fields) and wz stay out: Kalman rank
// 8. The brackets add vz ([[f,g],g] = d^2 f / d delta^2: -T/m) and the roll angle
// ([[f,[f,g1]],[f,[f,g2]]]: the bracket of the left-invariant rotations about x and y is the
// rotation about z, with q_z component (l T)^2 / (2 Jx Jy)): Lie rank 10 of 11, wz the one
// unreachable direction. Jx != Jy makes [[f,g1],[f,[f,g2]]] move wz by
// -(Jx - Jy) (l T)^2 / (Jx Jy Jz): rank 11; a roll actuator reaches wz and roll linearly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_support.h"
#include "unthrottled/analysis/controllability.h"
#include "unthrottled/analysis/spatial_controllability.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {
namespace {

using testing::kDeg;
namespace ex = extended;

ExtendedState generic_state() {
  ExtendedState s;
  s << 0.7, -0.3, -0.4, 0.08, -0.05, 0.11, 0.9, -0.6, 0.4, -7 * kDeg, 4 * kDeg;
  return s;
}

Vehicle asymmetric_with_roll_actuator() {
  Vehicle v = paper_vehicle();
  v.inertia[1] = 0.15;
  v.roll_actuator = true;
  v.roll_torque_max = 0.1;
  return v;
}

template <class Field>
Eigen::MatrixXd jacobian_fd(const Field& field, const ExtendedState& s) {
  return testing::numerical_jacobian(
      [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return field(ExtendedState(x)); }, s);
}

std::vector<int> coordinates(std::initializer_list<int> list) { return list; }

TEST(SpatialLieBrackets, MatchFiniteDifferencesOfTheLowerBrackets) {
  const Vehicle v = asymmetric_with_roll_actuator();
  const ExtendedState s = generic_state();
  const auto f = [&](const ExtendedState& x) { return extended_drift(x, v); };
  const auto column = [&](int k) {
    return [&v, k](const ExtendedState& x) -> ExtendedState { return lie_bracket_matrix(x, v).col(k); };
  };
  const Eigen::MatrixXd m = lie_bracket_matrix(s, v);
  ASSERT_EQ(m.cols(), 14);
  const Eigen::MatrixXd df = jacobian_fd(f, s);
  // The dynamics do not depend on the velocity: the brackets differentiate q_v, w, delta only.
  EXPECT_EQ(df.leftCols<3>().cwiseAbs().maxCoeff(), 0.0);
  const ExtendedState g1 = ExtendedState::Unit(ex::kDelta1), g2 = ExtendedState::Unit(ex::kDelta2);
  // g3 = df/dtau_roll = e_wz / Jz.
  EXPECT_LT(testing::relative_error(m.col(12), ExtendedState::Unit(ex::kWz) / v.inertia[2]), 1e-15);
  const Eigen::MatrixXd j2 = jacobian_fd(column(2), s), j4 = jacobian_fd(column(4), s),
                        j5 = jacobian_fd(column(5), s);
  const std::vector<std::pair<int, Eigen::VectorXd>> expected = {
      {0, g1}, {1, g2}, {2, -df * g1}, {3, -df * g2},
      {4, j2 * f(s) - df * m.col(2)}, {6, j4 * f(s) - df * m.col(4)},
      {7, j5 * f(s) - df * m.col(5)},
      {8, -j2 * g1}, {9, -jacobian_fd(column(3), s) * g2},
      {10, j5 * m.col(4) - j4 * m.col(5)}, {11, j5 * m.col(2) - j2 * m.col(5)},
      {13, -df * m.col(12)}};
  // Central differences (h = 1e-6) of entries up to (l T / J)^3 ~ 2e6, compounded once per
  // bracket level; measured at most 3.2e-10 ([[f,g1],g1]; the XML properties); bound 2e-9.
  for (const auto& [k, e] : expected) {
    const double error = testing::relative_error(m.col(k), e);
    RecordProperty("column_" + std::to_string(k) + "_relative_error", testing::scientific(error));
    EXPECT_LT(error, 2e-9) << lie_bracket_labels(true)[k];
  }
}

TEST(SpatialLieBrackets, KalmanMatrixUsesTheLinearization) {
  const Vehicle v = asymmetric_with_roll_actuator();
  const ExtendedState s = generic_state();
  const Eigen::MatrixXd a = jacobian_fd([&](const ExtendedState& x) { return extended_drift(x, v); }, s);
  const Eigen::MatrixXd k = kalman_matrix(s, v);
  ASSERT_EQ(k.cols(), 33);
  Eigen::MatrixXd block(kExtendedDim, 3);
  block << ExtendedState::Unit(ex::kDelta1), ExtendedState::Unit(ex::kDelta2),
      ExtendedState::Unit(ex::kWz) / v.inertia[2];
  for (int i = 0; i < kExtendedDim; ++i, block = a * block)  // FD of a: measured ~1e-10 relative
    EXPECT_LT(testing::relative_error(k.middleCols(3 * i, 3), block), 1e-8) << i;
}

TEST(SpatialControllability, RollFreeHoverReachesAllButTheRollRate) {
  const Vehicle v = paper_vehicle();
  const ControllabilityPoint p = controllability_at("hover", ExtendedState::Zero(), v);
  EXPECT_EQ(p.kalman_rank, 8);
  EXPECT_EQ(p.kalman_unreached, coordinates({ex::kVz, ex::kQz, ex::kWz}));
  EXPECT_EQ(p.lie_rank, 10);
  EXPECT_EQ(p.lie_unreached, coordinates({ex::kWz}));
  const double lt = v.lever_arm * v.thrust;
  // [[f,g1],g1] moves vz by -T/m; the tilt-x/tilt-y bracket moves q_z by (l T)^2 / (2 Jx Jy).
  EXPECT_NEAR(p.lie_matrix(ex::kVz, 8), -v.thrust / v.mass, 1e-12);
  EXPECT_NEAR(p.lie_matrix(ex::kQz, 10) / (lt * lt / (2 * v.inertia[0] * v.inertia[1])), 1.0, 1e-12);
  // The smallest nonzero normalized singular value is far above the 1e-9 rank tolerance.
  EXPECT_GT(p.lie_singular_values[9], 1e-4);
  EXPECT_LT(p.lie_singular_values[10], 1e-12);
}

TEST(SpatialControllability, EveryPointOfTheReportLeavesTheRollRateAloneWithRollFree) {
  const ControllabilityReport r = controllability_report(paper_vehicle());
  EXPECT_TRUE(r.axisymmetric);
  EXPECT_EQ(r.input_dim, 2);
  for (const ControllabilityPoint& p : r.points) {
    EXPECT_EQ(p.lie_rank, 10) << p.label;
    EXPECT_EQ(p.lie_unreached, coordinates({ex::kWz})) << p.label;  // Jz wz' = 0 identically
  }
  // No thrust: f no longer depends on delta, every bracket with g1, g2 vanishes.
  EXPECT_EQ(r.zero_thrust.lie_rank, 2);
  EXPECT_EQ(r.zero_thrust.kalman_rank, 2);
}

TEST(SpatialControllability, UnequalPitchInertiasOrARollActuatorReachTheRollRate) {
  Vehicle v = paper_vehicle();
  v.inertia[1] = 0.15;
  const ControllabilityPoint p = controllability_at("hover", ExtendedState::Zero(), v);
  EXPECT_EQ(p.lie_rank, 11);
  const double lt = v.lever_arm * v.thrust;
  const double wz = -(v.inertia[0] - v.inertia[1]) * lt * lt / (v.inertia[0] * v.inertia[1] * v.inertia[2]);
  EXPECT_NEAR(p.lie_matrix(ex::kWz, 11) / wz, 1.0, 1e-12);
  EXPECT_EQ(p.kalman_rank, 8);  // still second order

  Vehicle roll = paper_vehicle();
  roll.roll_actuator = true;
  roll.roll_torque_max = 0.1;
  const ControllabilityPoint q = controllability_at("hover", ExtendedState::Zero(), roll);
  EXPECT_EQ(q.kalman_rank, 10);
  EXPECT_EQ(q.kalman_unreached, coordinates({ex::kVz}));
  EXPECT_EQ(q.lie_rank, 11);
}

// In the x-z plane the spatial fields of f and g2 are tangent to the in-plane states, and
// the chart (vx, vz, q_y, w_y, delta_2) -> (vx, vz, theta = -2 asin q_y, q = -w_y, delta)
// carries them to the planar fields: brackets map by its Jacobian P (push-forward), and so
// do the Kalman columns at hover.
TEST(SpatialControllability, InPlaneBlockIsThePlanarSystem) {
  const unthrottled::Vehicle planar = unthrottled::paper_vehicle();
  const Vehicle v = axisymmetric(planar, 0.00375);
  const std::vector<int> rows = {ex::kVx, ex::kVz, ex::kQy, ex::kWy, ex::kDelta2};
  for (const auto& [vx, vz, theta, q, delta] :
       std::vector<std::array<double, 5>>{{0, 0, 0, 0, 0}, {1.0, -0.5, -5 * kDeg, 0.5, -10 * kDeg}}) {
    unthrottled::ExtendedState sp;
    sp << vx, vz, theta, q, delta;
    ExtendedState s = ExtendedState::Zero();
    s[ex::kVx] = vx;
    s[ex::kVz] = vz;
    s[ex::kQy] = -std::sin(theta / 2);
    s[ex::kWy] = -q;
    s[ex::kDelta2] = delta;
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(5, 5);
    p(2, 2) = -2.0 / std::cos(theta / 2);
    p(3, 3) = -1.0;
    const Eigen::MatrixXd lie = lie_bracket_matrix(s, v);
    const Eigen::MatrixXd lie_in_plane = p * lie(rows, std::vector<int>{1, 3, 5, 7, 9});
    const unthrottled::ControllabilityPoint reference = unthrottled::controllability_at("in-plane", sp, planar);
    EXPECT_LT(testing::relative_error(lie_in_plane, reference.lie_matrix), 1e-12);
    const Eigen::MatrixXd k = kalman_matrix(s, v);
    std::vector<int> inner;  // the delta_2 column of each block B, AB, ..., A^4 B
    for (int i = 0; i < 5; ++i) inner.push_back(2 * i + 1);
    const Eigen::MatrixXd k_in_plane = p * k(rows, inner);
    // A^k B is not a geometric object: away from hover theta' = q != 0 adds the chart's
    // second derivative to the linearization, so the columns map by P at hover only.
    if (sp.isZero()) {
      EXPECT_LT(testing::relative_error(k_in_plane, unthrottled::kalman_matrix(sp, planar)), 1e-12);
      EXPECT_EQ(unthrottled::numerical_rank(k_in_plane), reference.kalman_rank);
    }
    EXPECT_EQ(unthrottled::numerical_rank(lie_in_plane), reference.lie_rank);
    EXPECT_LT(testing::relative_error(unthrottled::normalized_singular_values(lie_in_plane),
                                      reference.lie_singular_values), 1e-12);
    // The delta_2 columns do not leave the plane.
    for (int out : {ex::kVy, ex::kQx, ex::kQz, ex::kWx, ex::kWz, ex::kDelta1})
      EXPECT_EQ(lie(out, std::vector<int>{1, 3, 5, 7, 9}).cwiseAbs().maxCoeff(), 0.0) << out;
  }
}

}  // namespace
}  // namespace unthrottled::spatial
