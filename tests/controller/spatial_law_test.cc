// The spatial law against the planar law (embedding), its hover LQR against the planar
// LQR and central differences, rotation about the vertical, and regulation to a setpoint
// out of the plane in the full and actuator models.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>

#include <Eigen/Geometry>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

using testing::kRollInertia;
using testing::planar_q;
using testing::planar_r;
using testing::planar_setup;
using testing::rotated_about_vertical;
using testing::scientific;
using testing::spatial_q;
using testing::spatial_r;
using testing::spatial_setup;


// The hover LQR's x-z block is the planar LQR's (theta = -s_y, q = -Omega_y) and its y-z
// block the mirror (vy and s_x: delta_bar_1 pushes -y): CARE solutions of the 10-state and
// the 6-state problems agree to 1e-12.
TEST(SpatialLaw, HoverLqrGainsHoldThePlanarGainsInTheirInPlaneBlock) {
  const unthrottled::Vehicle planar = unthrottled::paper_vehicle();
  const Vehicle v = axisymmetric(planar, kRollInertia);
  const unthrottled::GainMatrix kp = unthrottled::gain_matrix(unthrottled::hover_lqr(planar, planar_q(), planar_r()));
  const GainMatrix ks = gain_matrix(v, hover_lqr(v, spatial_q(), spatial_r()));
  namespace ps = unthrottled::state;
  namespace pi = unthrottled::input;
  RecordProperty("in_plane_gain_difference",
                 scientific(std::max((ks.row(input::kDeltaBar2).head<3>() - Eigen::RowVector3d(kp(0, ps::kPx), 0.0, kp(0, ps::kPz))).cwiseAbs().maxCoeff(),
                                     std::abs(ks(input::kThrustIncrement, error::kVx + 2) - kp(1, ps::kVz)))));
  for (int row : {pi::kDeltaBar, pi::kThrustIncrement}) {
    const int srow = row == pi::kDeltaBar ? input::kDeltaBar2 : input::kThrustIncrement;
    EXPECT_NEAR(ks(srow, error::kPx), kp(row, ps::kPx), 1e-12);
    EXPECT_NEAR(ks(srow, error::kPx + 2), kp(row, ps::kPz), 1e-12);
    EXPECT_NEAR(ks(srow, error::kVx), kp(row, ps::kVx), 1e-12);
    EXPECT_NEAR(ks(srow, error::kVx + 2), kp(row, ps::kVz), 1e-12);
    EXPECT_NEAR(ks(srow, error::kTiltY), -kp(row, ps::kTheta), 1e-12);
    EXPECT_NEAR(ks(srow, error::kTiltRateY), -kp(row, ps::kQ), 1e-12);
  }
  // The mirror: delta_bar_1 on (py, vy, s_x, Omega_x) is -delta_bar_2 on (px, vx) and
  // +delta_bar_2 on (s_y, Omega_y).
  EXPECT_NEAR(ks(input::kDeltaBar1, error::kPx + 1), -ks(input::kDeltaBar2, error::kPx), 1e-12);
  EXPECT_NEAR(ks(input::kDeltaBar1, error::kVx + 1), -ks(input::kDeltaBar2, error::kVx), 1e-12);
  EXPECT_NEAR(ks(input::kDeltaBar1, error::kTiltX), ks(input::kDeltaBar2, error::kTiltY), 1e-12);
  EXPECT_NEAR(ks(input::kDeltaBar1, error::kTiltRateX), ks(input::kDeltaBar2, error::kTiltRateY), 1e-12);
  EXPECT_EQ(ks.row(input::kRollTorque).norm(), 0.0);  // roll is free
  EXPECT_EQ(ks.col(error::kRoll).norm(), 0.0);
}

// r' of the averaged model in the error coordinates, by central differences of
// reduced_coordinates along the flow (h = 1e-6), for the linearization check below.
Error reduced_rate(const Vehicle& v, const Error& r, const Input& u) {
  const State x = state_of(r);
  const State f = averaged_dynamics<double>(x, u, v);
  const double h = 1e-6;
  return (reduced_coordinates(State(x + h * f)) - reduced_coordinates(State(x - h * f))) / (2.0 * h);
}

// The analytic hover linearization against nested central differences of the nonlinear
// averaged model in the error coordinates (outer step 1e-4; measured 1.7e-9 for A and
// 1e-9 for B, relative).
TEST(SpatialLaw, HoverLinearizationMatchesCentralDifferencesOfTheAveragedModel) {
  Vehicle v = paper_vehicle();
  v.inertia = Eigen::Vector3d(0.12, 0.1, 0.004);
  v.roll_actuator = true;
  ErrorMatrix a;
  ErrorInputMatrix b;
  hover_linearization(v, &a, &b);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(kErrorDim + kInputDim);
  const Input hover = hover_input(v);
  auto rate = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    return reduced_rate(v, Error(y.head<kErrorDim>()), Input(hover + y.tail<kInputDim>()));
  };
  const Eigen::MatrixXd numeric = testing::numerical_jacobian(rate, z, 1e-4);
  RecordProperty("a_error", scientific(testing::relative_error(a, numeric.leftCols(kErrorDim))));
  RecordProperty("b_error", scientific(testing::relative_error(b, numeric.rightCols(kInputDim))));
  EXPECT_LT(testing::relative_error(a, numeric.leftCols(kErrorDim)), 1e-7);
  EXPECT_LT(testing::relative_error(b, numeric.rightCols(kInputDim)), 1e-7);
}

// Started in the x-z plane with the planar gains, the spatial law flies the planar law's
// trajectory in each plant model; what differs is the attitude carried as a quaternion
// (measured worst differences: full 1.1e-10, averaged 4.7e-11, actuator 8.1e-10).
TEST(SpatialLaw, PlanarEmbeddingReproducesThePlanarClosedLoopInEveryModel) {
  for (PlantModel model : {PlantModel::kFull, PlantModel::kAveraged, PlantModel::kActuator}) {
    const unthrottled::FlightSetup p = planar_setup(model);
    FlightSetup s = spatial_setup(model);
    s.initial_state = from_planar(p.initial_state);
    s.law.gains = gains_from_planar(p.law.gains);
    const unthrottled::FlightRecord planar = unthrottled::fly(p);
    const FlightRecord spatial = fly(s);
    ASSERT_EQ(planar.x.size(), spatial.x.size()) << to_string(model);
    double worst = 0.0;
    for (size_t k = 0; k < planar.x.size(); ++k) {
      worst = std::max(worst, (to_planar(spatial.x[k]) - planar.x[k]).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(spatial.control[k].delta[1] - planar.control[k].delta));
    }
    RecordProperty(std::string(to_string(model)) + "_max_difference", scientific(worst));
    EXPECT_LT(worst, 1e-9) << to_string(model);
  }
}

State out_of_plane_start() {
  State x = upright_at_rest(Eigen::Vector3d(-2.0, 1.0, 2.0));
  x.segment<3>(state::kVx) << 0.4, -0.6, 0.0;
  x.segment<4>(state::kQw) = attitude_quaternion(Eigen::Vector2d(0.05, -0.08), 0.3);
  x.segment<3>(state::kWx) << 0.0, 0.0, 0.2;
  return x;
}

// Rotating the start and the setpoint about the vertical rotates the closed-loop flight
// (the law's error coordinates have no preferred horizontal direction): measured 4.2e-15.
TEST(SpatialLaw, RotatingStartAndSetpointAboutTheVerticalRotatesTheFlight) {
  const double angle = 1.1;
  FlightSetup a = spatial_setup(PlantModel::kFull);
  a.initial_state = out_of_plane_start();
  a.reference = hover_reference(a.plant, Eigen::Vector3d(0.5, -0.3, 0.5));
  FlightSetup b = a;
  b.initial_state = rotated_about_vertical(a.initial_state, angle);
  b.reference.r.segment<3>(error::kPx) =
      Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0.5, -0.3, 0.5);
  const FlightRecord ra = fly(a), rb = fly(b);
  ASSERT_EQ(ra.x.size(), rb.x.size());
  const double worst = testing::rotated_flight_difference(ra, rb, angle);
  RecordProperty("max_difference", scientific(worst));
  EXPECT_LT(worst, 1e-9);
}

// planar_gains reads back the planar law's gains from their spatial layout: exactly for the
// inner axis (x-z block), and for the outer axis the delta_bar row's lateral and attitude
// gains (px, vx, theta, q) from the mirrored y-z block (gains_from_planar leaves its pz, vz
// columns to delta_bar_2).
TEST(SpatialLaw, PlanarGainsOfAnOscillationsPlaneReadBackThePlanarGains) {
  const unthrottled::GainMatrix planar = unthrottled::gain_matrix(
      unthrottled::hover_lqr(unthrottled::paper_vehicle(), planar_q(), planar_r()));
  const GainMatrix spatial = gains_from_planar(planar);
  EXPECT_EQ(planar_gains(spatial, Oscillation::kInnerAxis), planar);
  const unthrottled::GainMatrix outer = planar_gains(spatial, Oscillation::kOuterAxis);
  namespace ps = unthrottled::state;
  for (int column : {ps::kPx, ps::kVx, ps::kTheta, ps::kQ})
    EXPECT_EQ(outer(unthrottled::input::kDeltaBar, column), planar(unthrottled::input::kDeltaBar, column)) << column;
  EXPECT_THROW(planar_gains(spatial, Oscillation::kConical), std::logic_error);
}

}  // namespace
}  // namespace unthrottled::spatial
