// The spatial lander's equations of motion against independent references: the planar
// model (embedding), the torque-free rigid body's invariants and its intermediate-axis
// instability, rotation about the vertical, the period mean of the oscillating gimbal, and
// central differences for the Jacobians.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>

#include <Eigen/Geometry>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/simulate.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

using testing::scientific;
using testing::rotated_about_vertical;


constexpr double kStep = 1.0 / 600.0;  // the shipped RK4 step, s

// A gimbal schedule exercising both signs and the oscillation band: delta(t) in rad.
double planar_gimbal(double t) { return 0.06 * std::sin(2.0 * std::numbers::pi * 3.0 * t) + 0.02 * std::cos(1.3 * t); }

// Open-loop systems for the one RK4 loop: the planar and the spatial full model under the
// same in-plane gimbal schedule (the inner gimbal angle is the planar delta).
struct PlanarOpenLoop {
  static constexpr int kDim = unthrottled::kStateDim;
  using Vector = unthrottled::State;
  unthrottled::Vehicle v;
  bool averaged = false;
  Vector derivative(double t, const Vector& x) const {
    if (averaged) return averaged_dynamics<double>(x, unthrottled::Input(planar_gimbal(t), -0.4), v);
    return full_dynamics<double>(x, planar_gimbal(t), v);
  }
};

struct SpatialOpenLoop {
  static constexpr int kDim = kStateDim;
  static constexpr int kAltitude = state::kPz;
  using Vector = State;
  Vehicle v;
  bool averaged = false;
  std::function<Gimbal(double)> gimbal = [](double t) { return Gimbal(0.0, planar_gimbal(t)); };
  Vector derivative(double t, const Vector& x) const {
    if (averaged) {
      const Gimbal d = gimbal(t);
      return averaged_dynamics<double>(x, Input(d[0], d[1], -0.4, 0.0), v);
    }
    return full_dynamics<double>(x, gimbal(t), 0.0, v);
  }
};

SimulationOptions open_loop_options(double t_max) {
  SimulationOptions o;
  o.step = kStep;
  o.t_max = t_max;
  o.stop_at_touchdown = false;
  return o;
}

// The spatial full and averaged models started in the x-z plane with no out-of-plane input
// fly the planar models' trajectories. The two RK4 solutions differ only by how the
// attitude is carried (quaternion vs angle): measured max difference 2.2e-11 (full) and
// 2.1e-11 (averaged) over 4 s.
TEST(SpatialModel, PlanarEmbeddingFullAndAveragedFlyThePlanarTrajectories) {
  const unthrottled::Vehicle planar = unthrottled::paper_vehicle();
  unthrottled::State x0;
  x0 << -2.0, 5.0, 0.8, -1.2, 0.15, -0.3;
  for (bool averaged : {false, true}) {
    const auto p = simulate(PlanarOpenLoop{planar, averaged}, 0.0, x0, open_loop_options(4.0));
    SpatialOpenLoop spatial_loop;
    spatial_loop.v = axisymmetric(planar, 0.01);
    spatial_loop.averaged = averaged;
    const auto s = simulate(spatial_loop, 0.0, from_planar(x0), open_loop_options(4.0));
    ASSERT_EQ(p.x.size(), s.x.size());
    double worst = 0.0;
    for (size_t k = 0; k < p.x.size(); ++k) {
      worst = std::max(worst, (to_planar(s.x[k]) - p.x[k]).cwiseAbs().maxCoeff());
      EXPECT_EQ(s.x[k][state::kPy], 0.0);
      EXPECT_EQ(s.x[k][state::kVy], 0.0);
    }
    RecordProperty(averaged ? "averaged_max_difference" : "full_max_difference", scientific(worst));
    EXPECT_LT(worst, 1e-9) << (averaged ? "averaged" : "full");
  }
}

// Torque-free rigid body (no thrust, no gravity) with J = diag(3, 2, 1) kg m^2.
Vehicle free_body() {
  Vehicle v;
  v.thrust = 0.0;
  v.gravity = 0.0;
  v.inertia = Eigen::Vector3d(3.0, 2.0, 1.0);
  return v;
}

State spinning(const Eigen::Vector3d& w) {
  State x = upright_at_rest(Eigen::Vector3d::Zero());
  x.segment<3>(state::kWx) = w;
  return x;
}

Eigen::Vector3d inertial_momentum(const Vehicle& v, const State& x) {
  return body_to_inertial(x) * v.inertia.cwiseProduct(x.segment<3>(state::kWx));
}

double kinetic_energy(const Vehicle& v, const State& x) {
  const Eigen::Vector3d w = x.segment<3>(state::kWx);
  return 0.5 * w.dot(v.inertia.cwiseProduct(w));
}

// Euler's equations with w x (J w): inertial angular momentum and kinetic energy are
// invariants. RK4 at the shipped step over 100 s of a 1.2 rad/s tumble: measured drift
// 5.1e-13 (momentum) and 1.4e-14 (energy) relative; the quaternion's norm moves by 1.2e-14.
TEST(SpatialModel, TorqueFreeBodyConservesMomentumAndEnergy) {
  SpatialOpenLoop loop;
  loop.v = free_body();
  loop.gimbal = [](double) { return Gimbal::Zero(); };
  const State x0 = spinning(Eigen::Vector3d(0.4, -0.9, 0.7));
  const auto r = simulate(loop, 0.0, x0, open_loop_options(100.0));
  const Eigen::Vector3d h0 = inertial_momentum(loop.v, x0);
  const double e0 = kinetic_energy(loop.v, x0);
  double momentum_drift = 0.0, energy_drift = 0.0, norm_drift = 0.0;
  for (const State& x : r.x) {
    momentum_drift = std::max(momentum_drift, (inertial_momentum(loop.v, x) - h0).norm() / h0.norm());
    energy_drift = std::max(energy_drift, std::abs(kinetic_energy(loop.v, x) - e0) / e0);
    norm_drift = std::max(norm_drift, std::abs(x.segment<4>(state::kQw).norm() - 1.0));
  }
  RecordProperty("momentum_drift", scientific(momentum_drift));
  RecordProperty("energy_drift", scientific(energy_drift));
  RecordProperty("norm_drift", scientific(norm_drift));
  EXPECT_LT(momentum_drift, 1e-10);
  EXPECT_LT(energy_drift, 1e-10);
  EXPECT_LT(norm_drift, 1e-10);
}

// The tennis-racket theorem: a spin about the intermediate axis (y, J = 2) with a 1e-4
// perturbation flips (w_y changes sign) within 100 s; spins about the major (x) and minor
// (z) axes keep their direction, the perturbation bounded. A model without the gyroscopic
// coupling keeps every spin (pyTVC's torque / I per axis) and one that writes it as
// w x w keeps them too: both fail the first expectation.
TEST(SpatialModel, TorqueFreeBodyIntermediateAxisIsUnstableMajorAndMinorAreNot) {
  SpatialOpenLoop loop;
  loop.v = free_body();
  loop.gimbal = [](double) { return Gimbal::Zero(); };
  const double eps = 1e-4;
  auto min_along = [&](const Eigen::Vector3d& w0, int axis) {
    const auto r = simulate(loop, 0.0, spinning(w0), open_loop_options(100.0));
    double lowest = w0[axis];
    for (const State& x : r.x) lowest = std::min(lowest, x[state::kWx + axis]);
    return lowest;
  };
  EXPECT_LT(min_along(Eigen::Vector3d(eps, 1.0, eps), 1), -0.9);  // flipped
  EXPECT_GT(min_along(Eigen::Vector3d(1.0, eps, eps), 0), 0.999);
  EXPECT_GT(min_along(Eigen::Vector3d(eps, eps, 1.0), 2), 0.999);
}

// A body-fixed gimbal schedule on a rotated initial state flies the rotated trajectory
// (the dynamics have no preferred horizontal direction): measured 5.9e-14 over 3 s.
TEST(SpatialModel, RotatingTheInitialStateAboutTheVerticalRotatesTheTrajectory) {
  SpatialOpenLoop loop;
  loop.v = paper_vehicle();
  loop.gimbal = [](double t) { return Gimbal(0.05 * std::cos(7.0 * t), planar_gimbal(t)); };
  State x0 = upright_at_rest(Eigen::Vector3d(-2.0, 1.0, 6.0));
  x0.segment<3>(state::kVx) << 0.5, -0.3, -1.0;
  x0.segment<4>(state::kQw) = attitude_quaternion(Eigen::Vector2d(0.1, -0.2), 0.3);
  x0.segment<3>(state::kWx) << 0.2, -0.1, 0.5;
  const double angle = 0.7;
  const auto a = simulate(loop, 0.0, x0, open_loop_options(3.0));
  const auto b = simulate(loop, 0.0, rotated_about_vertical(x0, angle), open_loop_options(3.0));
  double worst = 0.0;
  for (size_t k = 0; k < a.x.size(); ++k) {
    State d = rotated_about_vertical(a.x[k], angle) - b.x[k];
    worst = std::max(worst, d.cwiseAbs().maxCoeff());
  }
  RecordProperty("max_difference", scientific(worst));
  EXPECT_LT(worst, 1e-9);
}

// The period mean of the full model's v' and w' at a frozen state, by the N-point
// trapezoidal rule on 256 points (exact for trigonometric polynomials of degree < 256; the
// integrand's harmonics of order k fall like A^k / k!, so the rule is at rounding).
State period_mean(const Vehicle& v, const State& x, Oscillation kind, const Gimbal& mean, double amplitude) {
  const int n = 256;
  State sum = State::Zero();
  for (int k = 0; k < n; ++k) {
    const double phase = 2.0 * std::numbers::pi * k / n;
    const Gimbal d = oscillating_gimbal(kind, mean, amplitude, Phase{std::sin(phase), std::cos(phase)});
    sum += full_dynamics<double>(x, d, 0.0, v);
  }
  return sum / n;
}

State tilted_moving_state() {
  State x = upright_at_rest(Eigen::Vector3d(1.0, -2.0, 4.0));
  x.segment<3>(state::kVx) << 0.3, 0.2, -1.0;
  x.segment<4>(state::kQw) = attitude_quaternion(Eigen::Vector2d(-0.15, 0.1), 0.4);
  return x;  // no body rates: the gyroscopic term is the same in both models then
}

// Inner-axis oscillation: mean thrust T J0(A) along the mean nozzle direction, exactly;
// conical: T cos(A), exactly; both force and torque (docs/model.md). Outer axis: exact
// but for the mean direction's x component, which keeps sin(delta_bar_2) unscaled.
TEST(SpatialAveraging, PeriodMeanOfTheFullModelIsTheAveragedModel) {
  const Vehicle v = paper_vehicle();
  const State x = tilted_moving_state();
  const Gimbal mean(0.08, -0.12);
  const double amplitude = 0.3;
  struct Case { Oscillation kind; double factor; };
  for (const Case c : {Case{Oscillation::kInnerAxis, std::cyl_bessel_j(0.0, amplitude)},
                       Case{Oscillation::kConical, std::cos(amplitude)}}) {
    const State full = period_mean(v, x, c.kind, mean, amplitude);
    const Input u(mean[0], mean[1], v.thrust * (c.factor - 1.0), 0.0);
    const State averaged = averaged_dynamics<double>(x, u, v);
    RecordProperty(std::string(to_string(c.kind)) + "_difference", scientific((full - averaged).cwiseAbs().maxCoeff()));
    EXPECT_LT((full - averaged).cwiseAbs().maxCoeff(), 1e-13) << to_string(c.kind);
  }
  // Outer axis at delta_bar_2 = 0 is exact too; at delta_bar_2 != 0 the body-x thrust
  // component differs by T (1 - J0(A)) sin(delta_bar_2).
  const double j0 = std::cyl_bessel_j(0.0, amplitude);
  const State full = period_mean(v, x, Oscillation::kOuterAxis, mean, amplitude);
  const State averaged = averaged_dynamics<double>(x, Input(mean[0], mean[1], v.thrust * (j0 - 1.0), 0.0), v);
  const Eigen::Vector3d body_excess(v.thrust * (1.0 - j0) * std::sin(mean[1]), 0.0, 0.0);
  const Eigen::Vector3d accel_excess = body_to_inertial(x) * body_excess / v.mass;
  EXPECT_LT(((full - averaged).segment<3>(state::kVx) - accel_excess).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_NEAR((full - averaged)[state::kWy], -v.lever_arm * v.thrust * (1.0 - j0) * std::sin(mean[1]) / v.inertia[1], 1e-12);
}

// The conical generator's nozzle stays on the cone: angle A from the mean direction at
// every phase.
TEST(SpatialAveraging, ConicalOscillationSweepsTheConeAboutTheMeanDirection) {
  const Gimbal mean(-0.1, 0.2);
  const double amplitude = 0.25;
  const Eigen::Vector3d axis = nozzle_direction<double>(mean);
  for (int k = 0; k < 16; ++k) {
    const double phase = 2.0 * std::numbers::pi * k / 16;
    const Gimbal d = oscillating_gimbal(Oscillation::kConical, mean, amplitude, Phase{std::sin(phase), std::cos(phase)});
    EXPECT_NEAR(std::acos(nozzle_direction<double>(d).dot(axis)), amplitude, 1e-12);
  }
}

// Automatic-differentiation Jacobians of both models against central differences.
TEST(SpatialModel, JacobiansMatchCentralDifferences) {
  Vehicle v = paper_vehicle();
  v.inertia = Eigen::Vector3d(0.12, 0.1, 0.01);
  v.force = Eigen::Vector3d(0.3, -0.2, 0.1);
  v.misalignment = Eigen::Vector2d(0.01, -0.02);
  State x = tilted_moving_state();
  x.segment<3>(state::kWx) << 0.3, -0.5, 1.2;
  const Input u(0.05, -0.1, -2.0, 0.01);
  StateMatrix a;
  InputMatrix b;
  averaged_dynamics_jacobian(x, u, v, &a, &b);
  Eigen::VectorXd xu(kStateDim + kInputDim);
  xu << x, u;
  const Eigen::MatrixXd numeric = testing::numerical_jacobian(
      [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
        return averaged_dynamics<double>(State(z.head<kStateDim>()), Input(z.tail<kInputDim>()), v);
      }, xu);
  // Central differences with h = 1e-6: truncation ~1e-12, rounding ~1e-10 of |f| ~ 10.
  RecordProperty("averaged_a_error", scientific(testing::relative_error(a, numeric.leftCols(kStateDim))));
  EXPECT_LT(testing::relative_error(a, numeric.leftCols(kStateDim)), 1e-8);
  EXPECT_LT(testing::relative_error(b, numeric.rightCols(kInputDim)), 1e-8);
  StateMatrix af;
  Eigen::Matrix<double, kStateDim, kGimbalDim> bf;
  full_dynamics_jacobian(x, Gimbal(0.05, -0.1), 0.01, v, &af, &bf);
  Eigen::VectorXd xd(kStateDim + kGimbalDim);
  xd << x, 0.05, -0.1;
  const Eigen::MatrixXd nf = testing::numerical_jacobian(
      [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
        return full_dynamics<double>(State(z.head<kStateDim>()), Gimbal(z.tail<kGimbalDim>()), 0.01, v);
      }, xd);
  EXPECT_LT(testing::relative_error(af, nf.leftCols(kStateDim)), 1e-8);
  EXPECT_LT(testing::relative_error(bf, nf.rightCols(kGimbalDim)), 1e-8);
}

// The reduced coordinates: a planar pitch is the tilt (0, -theta) with no roll, a built
// attitude (tilt, roll) is read back, and the tilt angle is |s|.
TEST(SpatialAttitude, ReducedCoordinatesReadBackTiltAndRoll) {
  unthrottled::State planar;
  planar << 1.0, 3.0, -0.5, -1.0, 0.35, 0.2;
  const Error from_state = reduced_coordinates(from_planar(planar));
  EXPECT_LT((from_state - reduced_from_planar(planar)).cwiseAbs().maxCoeff(), 1e-15);
  for (double roll : {-2.5, 0.0, 0.4, 3.0}) {
    State x = upright_at_rest(Eigen::Vector3d::Zero());
    const Eigen::Vector2d tilt(0.2, -0.3);
    x.segment<4>(state::kQw) = attitude_quaternion(tilt, roll);
    const Error e = reduced_coordinates(x);
    EXPECT_NEAR(e[error::kTiltX], tilt.x(), 1e-14);
    EXPECT_NEAR(e[error::kTiltY], tilt.y(), 1e-14);
    EXPECT_NEAR(e[error::kRoll], roll, 1e-14);
    EXPECT_NEAR(tilt_angle(x), tilt.norm(), 1e-14);
  }
}

}  // namespace
}  // namespace unthrottled::spatial
