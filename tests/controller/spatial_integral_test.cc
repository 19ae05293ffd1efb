// Integral action of the spatial law: its augmented design against the planar one (the
// in-plane block), its flight in the x-z plane against the planar integral-action flight,
// the hover offset of a constant wind (analytic equilibrium of the averaged model without
// it, zero with it) in every model, and rotation of the wind about the vertical.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/integral_action.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/controller/spatial_integral_action.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

using testing::kRollInertia;
using testing::planar_q;
using testing::planar_r;
using testing::rotated_about_vertical;
using testing::scientific;
using testing::spatial_q;
using testing::spatial_r;

constexpr double kHorizontalWeight = 0.1, kVerticalWeight = 1.0;  // scenarios/hover_integral.yaml

IntegralAction spatial_design(const Vehicle& v) {
  return integral_action_lqr(v, spatial_q(), spatial_r(),
                             Integrals(kHorizontalWeight, kHorizontalWeight, kVerticalWeight));
}

unthrottled::IntegralAction planar_design() {
  return unthrottled::integral_action_lqr(unthrottled::paper_vehicle(), planar_q(), planar_r(),
                                          Eigen::Vector2d(kHorizontalWeight, kVerticalWeight));
}

// The augmented CARE of the spatial hover model splits like the plain one: its x-z block
// (with xi_px, xi_pz) is the planar augmented problem, so the in-plane gains are the planar
// integral action's; the y-z block mirrors it. Measured worst difference 1.8e-15.
TEST(SpatialIntegralAction, GainsHoldThePlanarAugmentedGainsInTheirInPlaneBlock) {
  const Vehicle v = axisymmetric(unthrottled::paper_vehicle(), kRollInertia);
  const IntegralAction s = spatial_design(v);
  const unthrottled::IntegralAction p = planar_design();
  EXPECT_LT(s.lqr.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
  EXPECT_EQ(s.lqr.closed_loop_eigenvalues.size(), 10 + kIntegralDim);  // roll free: 10 coordinates
  const GainMatrix in_plane = gains_from_planar(p.state_gains);
  double worst = 0.0;
  for (int row : {input::kDeltaBar1, input::kDeltaBar2, input::kThrustIncrement})
    worst = std::max(worst, (s.state_gains.row(row) - in_plane.row(row)).cwiseAbs().maxCoeff());
  namespace pi = unthrottled::input;
  const int dbar = input::kDeltaBar2, dT = input::kThrustIncrement;
  const double integral_differences[] = {
      s.integral_gains(dbar, 0) - p.integral_gains(pi::kDeltaBar, 0),
      s.integral_gains(dbar, 2) - p.integral_gains(pi::kDeltaBar, 1),
      s.integral_gains(dT, 0) - p.integral_gains(pi::kThrustIncrement, 0),
      s.integral_gains(dT, 2) - p.integral_gains(pi::kThrustIncrement, 1),
      // the mirror: delta_bar_1 pushes -y as delta_bar_2 pushes +x
      s.integral_gains(input::kDeltaBar1, 1) + s.integral_gains(dbar, 0),
      s.integral_gains(input::kDeltaBar1, 0), s.integral_gains(dbar, 1), s.integral_gains(dT, 1)};
  for (double d : integral_differences) worst = std::max(worst, std::abs(d));
  RecordProperty("in_plane_gain_difference", scientific(worst));
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(std::abs(s.integral_gains(dbar, 0)), 0.01);  // the gains are not all 0
  EXPECT_GT(std::abs(s.integral_gains(dT, 2)), 0.1);
  EXPECT_EQ(s.integral_gains.row(input::kRollTorque).norm(), 0.0);
  EXPECT_EQ(s.state_gains.col(error::kRoll).norm(), 0.0);
}

// A wind along x and z on the truth vehicle: the plain law would hold an offset, the
// integrators remove it.
Eigen::Vector3d in_plane_wind() { return Eigen::Vector3d(0.4, 0.0, 0.3); }

// Started in the x-z plane under an in-plane wind, the spatial law with integral action
// flies the planar integral-action flight (controller/integral_action.h) at every step.
// The spatial design's gains differ from the planar's by 1.8e-15 (above); measured worst
// difference 3.6e-10 (states, applied angle, dT) over 12 s.
TEST(SpatialIntegralAction, PlanarEmbeddingReproducesThePlanarIntegralActionFlight) {
  unthrottled::FlightSetup p = testing::planar_setup(PlantModel::kFull);
  p.plant.force_x = in_plane_wind()[0];
  p.plant.force_z = in_plane_wind()[2];
  p.integral = std::make_shared<const unthrottled::IntegralAction>(planar_design());
  p.options.t_max = 12.0;
  FlightSetup s = testing::spatial_setup(PlantModel::kFull);
  s.plant.force = in_plane_wind();
  s.integral = std::make_shared<const IntegralAction>(spatial_design(s.plant));
  s.initial_state = from_planar(p.initial_state);
  s.options.t_max = p.options.t_max;
  const unthrottled::FlightRecord planar = unthrottled::fly(p);
  const FlightRecord spatial = fly(s);
  ASSERT_EQ(planar.x.size(), spatial.x.size());
  double worst = 0.0;
  for (size_t k = 0; k < planar.x.size(); ++k) {
    worst = std::max(worst, (to_planar(spatial.x[k]) - planar.x[k]).cwiseAbs().maxCoeff());
    worst = std::max(worst, std::abs(spatial.control[k].delta[1] - planar.control[k].delta));
    worst = std::max(worst, std::abs(spatial.control[k].thrust_increment - planar.control[k].thrust_increment));
  }
  RecordProperty("max_difference", scientific(worst));
  EXPECT_LT(worst, 1e-9);
  // Not the plain law's flight: the integrators have moved it by the end.
  unthrottled::FlightSetup plain = p;
  plain.integral.reset();
  EXPECT_GT(std::abs(unthrottled::fly(plain).x.back()[unthrottled::state::kPx] -
                     planar.x.back()[unthrottled::state::kPx]), 0.01);
}

// The averaged model's hover equilibrium under a constant wind F with the plain law: the
// mean thrust T + dT along z_b balances m g e_z - F, so z_b, the tilt vector s (the swing's
// axis times its angle) and dT follow from F; the mean deflections are 0 (no moment), and
// the law's rows 0 = K_p (p_sp - p) - K_s s (delta_bar) and dT - u_dT = K_p (p_sp - p) -
// K_s s fix the position offset p - p_sp (three linear equations).
Eigen::Vector3d analytic_offset(const Vehicle& v, const GainMatrix& k, const Eigen::Vector3d& wind) {
  const Eigen::Vector3d thrust = v.mass * v.gravity * Eigen::Vector3d::UnitZ() - wind;  // T_mean z_b
  const double mean_thrust = thrust.norm();
  const double angle = std::atan2(thrust.head<2>().norm(), thrust.z());
  // z_b = (sin a * axis_y, -sin a * axis_x, cos a) for the swing about the horizontal axis.
  const Eigen::Vector2d axis = Eigen::Vector2d(-thrust.y(), thrust.x()) / thrust.head<2>().norm();
  const Eigen::Vector2d tilt = angle * axis;
  const double dT_offset = (mean_thrust - v.thrust) - (v.weight() - v.thrust);  // dT - u_ref,dT
  Eigen::Matrix3d kp;
  Eigen::Vector3d rhs;
  const int rows[] = {input::kDeltaBar1, input::kDeltaBar2, input::kThrustIncrement};
  for (int i = 0; i < 3; ++i) {
    kp.row(i) = k.row(rows[i]).segment<3>(error::kPx);
    rhs[i] = k.row(rows[i]).segment<2>(error::kTiltX).dot(tilt) + (i == 2 ? dT_offset : 0.0);
  }
  return -kp.partialPivLu().solve(rhs);  // K_p (p_sp - p) = rhs
}

Eigen::Vector3d wind() { return Eigen::Vector3d(0.3, -0.25, 0.2); }

FlightSetup windy_hover(PlantModel model, bool integral) {
  FlightSetup s = testing::spatial_setup(model);
  s.plant.force = wind();
  s.reference = hover_reference(s.plant, Eigen::Vector3d(0.0, 0.0, 2.0));  // clear of the ground
  s.initial_state = upright_at_rest(Eigen::Vector3d(0.0, 0.0, 2.0));
  // The plain law's slowest pole is pz's, -0.100 1/s (q_vz = 100 damps it), the integral
  // design's -0.229 +/- 0.219i: 250 s leave e^-25 of the offset, 120 s e^-12.
  s.options.t_max = model == PlantModel::kAveraged ? 250.0 : 120.0;
  if (integral) s.integral = std::make_shared<const IntegralAction>(spatial_design(s.plant));
  return s;
}

// The mean position over the flight's last oscillation period minus the setpoint.
Eigen::Vector3d final_offset(const FlightSetup& s, const FlightRecord& r) {
  const int per_period = static_cast<int>(std::lround(2.0 * 3.141592653589793 / s.law.omega / s.options.step));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < per_period; ++i) sum += r.x[r.x.size() - 1 - i].segment<3>(state::kPx);
  return sum / per_period - s.reference.r.segment<3>(error::kPx);
}

// In the averaged model the plain law settles on the analytic offset (measured difference
// 3.0e-12 m after 250 s, from an offset of 0.20 m in pz); with integral action the offset
// is gone (measured 8.4e-16 m).
TEST(SpatialIntegralAction, AveragedModelWindOffsetIsTheAnalyticEquilibriumAndIntegralActionRemovesIt) {
  const FlightSetup plain = windy_hover(PlantModel::kAveraged, false);
  const Eigen::Vector3d expected = analytic_offset(plain.plant, plain.law.gains, wind());
  const Eigen::Vector3d offset = final_offset(plain, fly(plain));
  RecordProperty("plain_offset_error", scientific((offset - expected).cwiseAbs().maxCoeff()));
  EXPECT_GT(expected.head<2>().cwiseAbs().minCoeff(), 0.03) << expected.transpose();  // both axes
  EXPECT_LT((offset - expected).cwiseAbs().maxCoeff(), 1e-9) << offset.transpose() << " / " << expected.transpose();
  const FlightSetup with = windy_hover(PlantModel::kAveraged, true);
  const Eigen::Vector3d removed = final_offset(with, fly(with));
  RecordProperty("integral_offset", scientific(removed.cwiseAbs().maxCoeff()));
  EXPECT_LT(removed.cwiseAbs().maxCoeff(), 1e-10) << removed.transpose();
}

// The full and actuator models: with integral action the period-mean offset is gone in pz
// (measured 7.8e-10 m full, 7.7e-9 m actuator; bound 1e-6 m) and all but gone
// horizontally (measured 1.0e-4 m, 3.7e-4 m; bound 1e-3 m against a plain offset of
// 3.6e-2 m): the mean deflection swings with the body within each period, so the
// oscillation's far extreme leaves the 30 deg limit for part of it (41.6 deg at its peak)
// and the conditional integration stops xi_px, xi_py there, leaving the period mean of the
// error, not the error, at 0 over the open part.
TEST(SpatialIntegralAction, FullAndActuatorModelsLoseTheWindOffset) {
  for (PlantModel model : {PlantModel::kFull, PlantModel::kActuator}) {
    const FlightSetup plain = windy_hover(model, false);
    const Eigen::Vector3d offset = final_offset(plain, fly(plain));
    const FlightSetup with = windy_hover(model, true);
    const FlightRecord r = fly(with);
    ASSERT_EQ(r.stop_reason, StopReason::kTMax) << to_string(model);
    const Eigen::Vector3d removed = final_offset(with, r);
    RecordProperty(std::string(to_string(model)) + "_plain_offset", scientific(offset.head<2>().cwiseAbs().minCoeff()));
    RecordProperty(std::string(to_string(model)) + "_integral_offset", scientific(removed.head<2>().cwiseAbs().maxCoeff()));
    RecordProperty(std::string(to_string(model)) + "_integral_offset_pz", scientific(std::abs(removed[2])));
    EXPECT_GT(offset.cwiseAbs().minCoeff(), 0.02) << to_string(model) << ": " << offset.transpose();
    EXPECT_LT(removed.head<2>().cwiseAbs().maxCoeff(), 1e-3) << to_string(model) << ": " << removed.transpose();
    EXPECT_LT(std::abs(removed[2]), 1e-6) << to_string(model) << ": " << removed.transpose();
  }
}

// Rotating the wind about the vertical rotates the flight with integral action (the
// integrators are inertial, the design has no preferred horizontal axis): measured 4.9e-15.
TEST(SpatialIntegralAction, RotatingTheWindAboutTheVerticalRotatesTheFlight) {
  const double angle = 1.1;
  FlightSetup a = windy_hover(PlantModel::kFull, true);
  a.options.t_max = 6.0;
  a.initial_state = upright_at_rest(Eigen::Vector3d(0.4, -0.2, 0.8));
  FlightSetup b = a;
  const Eigen::AngleAxisd turn(angle, Eigen::Vector3d::UnitZ());
  b.plant.force = turn * a.plant.force;
  b.initial_state = rotated_about_vertical(a.initial_state, angle);
  const FlightRecord ra = fly(a), rb = fly(b);
  ASSERT_EQ(ra.x.size(), rb.x.size());
  const double worst = testing::rotated_flight_difference(ra, rb, angle);
  RecordProperty("max_difference", scientific(worst));
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace unthrottled::spatial
