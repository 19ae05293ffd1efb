// Tracking a spatial reference: the reference interpolant, the averaged model in reduced
// coordinates against differences of reduced_coordinates and the hover linearization, the
// Riccati sweep against the hover CARE, and the planar embedding and rotation about the
// vertical of a planned landing tracked with time-varying gains.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/controller/spatial_reference.h"
#include "unthrottled/controller/spatial_tvlqr.h"
#include "unthrottled/controller/tvlqr.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"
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

// The paper landing's plan (scenarios/paper_landing.yaml), planned once.
const unthrottled::ReferenceTrajectory& planned_landing() {
  static const unthrottled::ReferenceTrajectory ref = [] {
    const Scenario s = load_scenario(testing::kSource + "/scenarios/paper_landing.yaml");
    const PlanRun run = plan_scenario(s);
    if (!run.solved()) throw std::runtime_error("paper_landing did not plan");
    return planned_reference(s, run);
  }();
  return ref;
}

// A planar reference in the x-z plane, the vehicle made axisymmetric.
ReferenceTrajectory lifted(const unthrottled::ReferenceTrajectory& planar) {
  return testing::lifted_reference(planar, axisymmetric(planar.vehicle, kRollInertia));
}

// A state off the x-z plane: tilted, rolled, spinning and moving.
State tilted_spinning_state() {
  State x = upright_at_rest(Eigen::Vector3d(-1.0, 0.5, 2.0));
  x.segment<3>(state::kVx) << 0.4, -0.6, -0.3;
  x.segment<4>(state::kQw) = attitude_quaternion(Eigen::Vector2d(0.15, -0.25), 0.7);
  x.segment<3>(state::kWx) << 0.3, -0.2, 0.5;
  return x;
}

TEST(SpatialReference, RejectsBadSamplesAndNonUnitQuaternions) {
  const Vehicle v = paper_vehicle();
  std::vector<State> x(2, upright_at_rest(Eigen::Vector3d::Zero()));
  std::vector<Input> u(2, hover_input(v));
  EXPECT_THROW(make_reference_trajectory({0.0, 0.0}, x, u, v), std::invalid_argument);
  EXPECT_THROW(make_reference_trajectory({0.0, 1.0, 2.0}, x, u, v), std::invalid_argument);
  x[1][state::kQw] = 1.01;
  EXPECT_THROW(make_reference_trajectory({0.0, 1.0}, x, u, v), std::invalid_argument);
}

TEST(SpatialReference, InterpolatesAtSamplesWithUnitQuaternionsAndHoldsTheFinalStateAfterTheEnd) {
  const ReferenceTrajectory ref = lifted(planned_landing());
  for (std::size_t k = 1; k + 1 < ref.t.size(); k += 13) {
    EXPECT_LT((reference_point_at(ref, ref.t[k]).x - ref.x[k]).norm(), 1e-12) << k;
    const double mid = 0.5 * (ref.t[k] + ref.t[k + 1]);
    EXPECT_NEAR(reference_point_at(ref, mid).x.segment<4>(state::kQw).norm(), 1.0, 1e-15);
  }
  const Reference after = reference_at(ref, ref.final_time() + 1.0);
  EXPECT_EQ(after.u, hover_input(ref.vehicle));
  EXPECT_EQ(after.r, reduced_coordinates(ref.x.back()));
}

// The feed-forward is in the swing frame: the law turns it back by the body's roll, so a
// rolled body on the reference gets the reference's body-axes deflection exactly.
TEST(SpatialReference, FeedForwardOfARolledBodyIsTheBodyAxesInput) {
  const Vehicle v = paper_vehicle();
  const State x = tilted_spinning_state();
  const Input u(0.03, -0.05, -1.0, 0.0);
  const Reference r = law_reference(x, u);
  const Law law = make_law(v, GainMatrix::Zero(), 3.0, ThrustFactorModel::kPaper, Oscillation::kInnerAxis);
  const Input flown = averaged_command(law, GainMatrix::Zero(), 0.0, x, r);
  EXPECT_LT((flown.head<3>() - u.head<3>()).cwiseAbs().maxCoeff(), 1e-15);
}

// F(r, u) against the rate of reduced_coordinates along the averaged flow by central
// differences (h = 1e-6: truncation ~1e-12, rounding ~1e-10; measured 6.8e-11).
TEST(SpatialReference, ReducedRateIsTheRateOfTheReducedCoordinatesAlongTheFlow) {
  Vehicle v = paper_vehicle();
  v.inertia = Eigen::Vector3d(0.12, 0.1, 0.004);
  const State x = tilted_spinning_state();
  Eigen::Vector2d cs;
  const Error r = reduced_coordinates(x, &cs);
  const Input us(0.04, -0.03, -1.2, 0.0);  // swing frame
  const Input ub(cs[0] * us[0] + cs[1] * us[1], -cs[1] * us[0] + cs[0] * us[1], us[2], us[3]);
  const State f = averaged_dynamics<double>(x, ub, v);
  const double h = 1e-6;
  Error numeric = (reduced_coordinates(State(x + h * f)) - reduced_coordinates(State(x - h * f))) / (2.0 * h);
  const double gap = (reduced_dynamics(v, r, us) - numeric).cwiseAbs().maxCoeff();
  RecordProperty("rate_difference", scientific(gap));
  EXPECT_LT(gap, 2e-9);
}

// The Jacobians: at hover the analytic hover_linearization (to rounding), and
// at a tilted, rolled, spinning state central differences of F (step 1e-5: truncation
// and rounding ~1e-10; measured 1.7e-11 for A, 1.1e-11 for B, relative).
TEST(SpatialReference, ReducedLinearizationIsTheHoverOneAtHoverAndDifferencesOfTheRateElsewhere) {
  Vehicle v = paper_vehicle();
  v.inertia = Eigen::Vector3d(0.12, 0.1, 0.004);
  v.roll_actuator = true;
  ErrorMatrix a, a_hover;
  ErrorInputMatrix b, b_hover;
  reduced_linearization(v, Error::Zero(), hover_input(v), &a, &b);
  hover_linearization(v, &a_hover, &b_hover);
  EXPECT_LT((a - a_hover).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((b - b_hover).cwiseAbs().maxCoeff(), 1e-13);  // entries up to 1/Jz = 250: measured 1.4e-14
  const Error r = reduced_coordinates(tilted_spinning_state());
  const Input u(0.04, -0.03, -1.2, 0.01);
  reduced_linearization(v, r, u, &a, &b);
  Eigen::VectorXd z(kErrorDim + kInputDim);
  z << r, u;
  const Eigen::MatrixXd numeric = testing::numerical_jacobian(
      [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
        return reduced_dynamics(v, Error(y.head<kErrorDim>()), Input(y.tail<kInputDim>()));
      },
      z, 1e-5);
  const double ea = testing::relative_error(a, numeric.leftCols(kErrorDim));
  const double eb = testing::relative_error(b, numeric.rightCols(kInputDim));
  RecordProperty("a_error", scientific(ea));
  RecordProperty("b_error", scientific(eb));
  EXPECT_LT(ea, 1e-9);
  EXPECT_LT(eb, 1e-9);
}

ReferenceTrajectory hover_reference_trajectory(const Vehicle& v, int knots, double dt) {
  std::vector<double> t;
  for (int k = 0; k <= knots; ++k) t.push_back(dt * k);
  const State x = upright_at_rest(Eigen::Vector3d(0.0, 0.0, 1.0));
  return make_reference_trajectory(t, std::vector<State>(t.size(), x),
                                   std::vector<Input>(t.size(), hover_input(v)), v);
}

// On a hover reference P(t) = P_care solves the Riccati equation exactly (so K(t) = K_lqr
// to rounding, measured 2.2e-16), and from a zero terminal weight the gains converge to the
// CARE gains far from tf (the slowest closed-loop mode is ~ -0.1/s: 60 s leave exp(-12) ~
// 6e-6 of gains ~1; measured 1.3e-5), with roll free (10 coordinates) and with a roll
// actuator (12).
TEST(SpatialTvlqr, EqualsTheHoverCareSolutionOnAHoverReference) {
  for (bool roll_actuator : {false, true}) {
    Vehicle v = axisymmetric(unthrottled::paper_vehicle(), kRollInertia);
    const Input r = spatial_r();
    const LqrResult care = hover_lqr(v, spatial_q(), r);
    GainMatrix k_care = gain_matrix(v, care);
    ErrorMatrix p_care = riccati_matrix(v, care);
    if (roll_actuator) {
      // At hover the roll pair decouples: its own CARE, r'' = tau / Jz, beside the 10-state
      // one (the 12-state CARE fails linear_quadratic_regulator's conditioning check).
      v.roll_actuator = true;
      v.roll_torque_max = 0.1;
      const Eigen::Matrix2d a{{0.0, 1.0}, {0.0, 0.0}};
      const Eigen::Vector2d b(0.0, 1.0 / v.inertia[2]);
      const Eigen::Matrix2d q = Eigen::Vector2d(spatial_q()[error::kRoll], spatial_q()[error::kRollRate]).asDiagonal();
      const LqrResult roll = unthrottled::linear_quadratic_regulator(a, b, q, Eigen::Matrix<double, 1, 1>(r[input::kRollTorque]));
      const int idx[2] = {error::kRoll, error::kRollRate};
      for (int i = 0; i < 2; ++i) {
        k_care(input::kRollTorque, idx[i]) = roll.K(0, i);
        for (int j = 0; j < 2; ++j) p_care(idx[i], idx[j]) = roll.P(i, j);
      }
    }
    const GainSchedule s = time_varying_lqr(hover_reference_trajectory(v, 50, 0.1), spatial_q(),
                                            r, p_care, 4);
    double worst = 0.0;
    for (const GainMatrix& K : s.K) worst = std::max(worst, (K - k_care).cwiseAbs().maxCoeff());
    RecordProperty(std::string("stationary_difference_roll_") + (roll_actuator ? "actuated" : "free"), scientific(worst));
    EXPECT_LT(worst, 1e-12);
    const GainSchedule z = time_varying_lqr(hover_reference_trajectory(v, 600, 0.1), spatial_q(),
                                            r, ErrorMatrix::Zero(), 4);
    const double far = (z.K.front() - k_care).cwiseAbs().maxCoeff();
    RecordProperty(std::string("converged_difference_roll_") + (roll_actuator ? "actuated" : "free"), scientific(far));
    EXPECT_LT(far, 5e-5);
    EXPECT_GT((z.K.back() - k_care).cwiseAbs().maxCoeff(), 0.1);  // K(tf) = 0: the sweep moved
    if (!roll_actuator) EXPECT_EQ(z.K.front().row(input::kRollTorque).norm(), 0.0);
  }
}


// The planar TVLQR along the plan (the paper landing's weights, the hover CARE solution as
// terminal weight), and the spatial one along the lifted plan (the same weights mirrored).
// The sweep takes more RK4 steps where |A| + |B R^-1 B^T P| is large, and the spatial
// matrices' norms are larger by their out-of-plane block; with at least 64 steps a segment
// the two sweeps' RK4 truncation no longer sets their gap (gains apart by 1.6e-7 relative
// with 4, 1.1e-9 with 64: measured).
constexpr int kLandingSubsteps = 64;

struct LandingGains {
  unthrottled::GainSchedule planar;
  ReferenceTrajectory reference;
  GainSchedule spatial;
};

const LandingGains& landing_gains() {
  static const LandingGains g = [] {
    const unthrottled::ReferenceTrajectory& planar = planned_landing();
    LandingGains out;
    const unthrottled::LqrResult hp = unthrottled::hover_lqr(planar.vehicle, planar_q(), planar_r());
    out.planar = unthrottled::time_varying_lqr(planar, planar_q(), planar_r(), hp.P, kLandingSubsteps);
    out.reference = lifted(planar);
    const LqrResult hs = hover_lqr(out.reference.vehicle, spatial_q(), spatial_r());
    out.spatial = time_varying_lqr(out.reference, spatial_q(), spatial_r(),
                                   riccati_matrix(out.reference.vehicle, hs), kLandingSubsteps);
    return out;
  }();
  return g;
}

// In the x-z plane the spatial linearization's in-plane block is the planar one and the
// out-of-plane block decouples from it, so the in-plane gains are the planar TVLQR gains
// at every knot (theta = -s_y, q = -Omega_y). Between knots the spatial sweep sees the
// attitude interpolated as a quaternion (Hermite on cos, sin of theta/2, renormalized)
// where the planar one interpolates theta: both O(h^4) with h = 7.8 ms, apart by up to
// 1.3e-9 rad (measured), and that moves the gains by 1.1e-9 relative to max |K| (measured).
TEST(SpatialTvlqr, PlanarEmbeddingGainsAreThePlanarTvlqrGainsAtEveryKnot) {
  const LandingGains& g = landing_gains();
  ASSERT_EQ(g.planar.K.size(), g.spatial.K.size());
  double worst = 0.0, scale = 0.0, moved = 0.0;
  for (std::size_t k = 0; k < g.planar.K.size(); ++k) {
    worst = std::max(worst, (planar_gains(g.spatial.K[k], Oscillation::kInnerAxis) - g.planar.K[k]).cwiseAbs().maxCoeff());
    scale = std::max(scale, g.planar.K[k].cwiseAbs().maxCoeff());
    moved = std::max(moved, (g.planar.K[k] - g.planar.K.back()).cwiseAbs().maxCoeff());
  }
  double attitude = 0.0;  // the two interpolants' pitch apart, mid-segment
  for (std::size_t k = 0; k + 1 < g.reference.t.size(); ++k) {
    const double mid = 0.5 * (g.reference.t[k] + g.reference.t[k + 1]);
    attitude = std::max(attitude, std::abs(to_planar(reference_point_at(g.reference, mid).x)[unthrottled::state::kTheta] -
                                           unthrottled::reference_at(planned_landing(), mid).x[unthrottled::state::kTheta]));
  }
  std::printf("planar embedding: spatial vs planar TVLQR gains, max diff %.3e (scale %.3f); "
              "interpolated pitch apart by %.3e rad\n", worst, scale, attitude);
  RecordProperty("interpolated_pitch_difference", scientific(attitude));
  RecordProperty("gain_difference", scientific(worst / scale));
  EXPECT_LT(worst, 5e-9 * scale);
  EXPECT_GT(moved, 1e-2 * scale);  // the gains vary along the plan: not the hover ones
  for (const GainMatrix& K : g.spatial.K) {
    EXPECT_EQ(K.row(input::kRollTorque).norm(), 0.0);
    EXPECT_EQ(K.col(error::kRoll).norm(), 0.0);
  }
}

// A start off the plan: 0.1 m left and 0.02 rad pitched.
unthrottled::State planar_start() {
  unthrottled::State x = planned_landing().x.front();
  x[unthrottled::state::kPx] += 0.1;
  x[unthrottled::state::kTheta] += 0.02;
  return x;
}

unthrottled::FlightSetup planar_tracking(PlantModel model) {
  unthrottled::FlightSetup p = testing::planar_setup(model);
  auto tracking = std::make_shared<unthrottled::Tracking>();
  tracking->reference = planned_landing();
  tracking->gains = landing_gains().planar;
  p.tracking = tracking;
  p.initial_state = planar_start();
  return p;
}

FlightSetup spatial_tracking(PlantModel model, const ReferenceTrajectory& ref, const GainSchedule& gains,
                             const State& start) {
  FlightSetup s = testing::spatial_setup(model);
  auto tracking = std::make_shared<Tracking>();
  tracking->reference = ref;
  tracking->gains = gains;
  s.tracking = tracking;
  s.initial_state = start;
  return s;
}

// The lifted plan tracked with the lifted gains flies the planar tracked flight in every
// plant model, step for step; what differs is the attitude interpolated as a quaternion
// (Hermite on cos, sin of theta/2, renormalized, against Hermite on theta: O(h^4) with
// h = 7.8 ms, 1.3e-9 rad apart) and the gains' 1.1e-9 (measured worst: full 5.9e-9, averaged 5.8e-9,
// actuator 2.0e-8, in m, m/s, rad and rad/s).
TEST(SpatialTvlqr, PlanarEmbeddingTracksThePlanarTrackedFlightInEveryModel) {
  const LandingGains& g = landing_gains();
  for (PlantModel model : {PlantModel::kFull, PlantModel::kAveraged, PlantModel::kActuator}) {
    const unthrottled::FlightRecord planar = unthrottled::fly(planar_tracking(model));
    const FlightRecord spatial = fly(spatial_tracking(model, g.reference, g.spatial, from_planar(planar_start())));
    ASSERT_EQ(planar.x.size(), spatial.x.size()) << to_string(model);
    ASSERT_EQ(planar.stop_reason, StopReason::kTouchdown) << to_string(model);
    double worst = 0.0;
    for (std::size_t k = 0; k < planar.x.size(); ++k) {
      worst = std::max(worst, (to_planar(spatial.x[k]) - planar.x[k]).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(spatial.control[k].delta[1] - planar.control[k].delta));
    }
    std::printf("planar embedding, %s: max difference %.3e over %zu steps\n", to_string(model), worst,
                planar.x.size());
    RecordProperty(std::string(to_string(model)) + "_max_difference", scientific(worst));
    EXPECT_LT(worst, 5e-8) << to_string(model);
  }
}

// Rotating the lifted plan about the vertical (positions, velocities, attitudes; body-axes
// inputs and rates unchanged) and the start with it rotates the tracked flight: the
// reduced coordinates, the weights (x and y alike) and the vehicle have no preferred
// horizontal direction (measured 7.8e-15 full, 2e-15 averaged, each reference with its
// own TVLQR gains).
TEST(SpatialTvlqr, RotatingThePlanAboutTheVerticalRotatesTheTrackedFlight) {
  const double angle = 1.1;
  const LandingGains& g = landing_gains();
  std::vector<State> x;
  for (const State& xk : g.reference.x) x.push_back(rotated_about_vertical(xk, angle));
  const ReferenceTrajectory turned = make_reference_trajectory(g.reference.t, x, g.reference.u, g.reference.vehicle);
  const LqrResult hs = hover_lqr(turned.vehicle, spatial_q(), spatial_r());
  const GainSchedule turned_gains =
      time_varying_lqr(turned, spatial_q(), spatial_r(), riccati_matrix(turned.vehicle, hs), kLandingSubsteps);
  State start = from_planar(planar_start());
  start[state::kPy] += 0.1;  // off the plane too
  start[state::kVy] -= 0.05;
  for (PlantModel model : {PlantModel::kFull, PlantModel::kAveraged}) {
    const FlightRecord a = fly(spatial_tracking(model, g.reference, g.spatial, start));
    const FlightRecord b = fly(spatial_tracking(model, turned, turned_gains, rotated_about_vertical(start, angle)));
    ASSERT_EQ(a.x.size(), b.x.size()) << to_string(model);
    double worst = 0.0, off_plane = 0.0;
    for (std::size_t k = 0; k < a.x.size(); ++k) {
      worst = std::max(worst, (rotated_about_vertical(a.x[k], angle) - b.x[k]).cwiseAbs().maxCoeff());
      off_plane = std::max(off_plane, std::abs(a.x[k][state::kPy]));
    }
    std::printf("rotation about the vertical, %s: max difference %.3e\n", to_string(model), worst);
    RecordProperty(std::string(to_string(model)) + "_max_difference", scientific(worst));
    EXPECT_LT(worst, 1e-9) << to_string(model);
    EXPECT_GT(off_plane, 0.05) << to_string(model);  // the flight leaves the plane
  }
}

}  // namespace
}  // namespace unthrottled::spatial
