// The installed motor (sim/propulsion.h) against the thrust curve written out by hand (its
// knots, midpoints and trapezoid impulse), a midpoint-rule quadrature of its own thrust for
// I(t), finite differences for the rates, and the closed form of the mass at burnout. The rates are
// exact slopes, checked by central differences with h = 1e-6 s inside a piece (truncation
// zero for linear thrust and for the quadratic mass); what is left is rounding, eps |f| / h:
// ~4e-9 N/s for T ~ 40 N (measured 3.9e-9), ~3e-10 kg/s for m ~ 3 kg (1.9e-10), ~1e-11
// kg m^2/s for J ~ 0.1 (7.6e-12); bounds 2e-8, 1e-9, 5e-11.
#include <gtest/gtest.h>

#include <cmath>

#include "motor_test_support.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/propulsion.h"

namespace unthrottled {
namespace {

using testing::g_like;

Vehicle loaded_vehicle() {
  Vehicle v = paper_vehicle();
  v.mass = 2.9;
  v.inertia = 0.11;
  return v;
}

TEST(Motor, ThrustInterpolatesTheFilePointsFromZeroAtIgnition) {
  const double t_ign = 1.7;
  const Motor motor(g_like(), t_ign);
  // The RASP curve by hand: linear from (0, 0) through the file's points, 0 from the last on.
  const double knot_t[] = {0.0, 0.035, 0.13, 1.8, 2.6, 3.8, 4.8};
  const double knot_T[] = {0.0, 30.5, 40.7, 35.3, 24.3, 7.6, 0.0};
  for (int k = 0; k + 1 < 7; ++k) {
    // Knots and midpoints: exact by construction up to rounding of the slope (measured 7.5e-14 N).
    EXPECT_NEAR(motor.thrust(t_ign + knot_t[k]), knot_T[k], 5e-13) << k;
    EXPECT_NEAR(motor.thrust(t_ign + 0.5 * (knot_t[k] + knot_t[k + 1])),
                0.5 * (knot_T[k] + knot_T[k + 1]), 5e-13) << k;
  }
  EXPECT_EQ(motor.thrust(t_ign - 1e-9), 0.0);
  EXPECT_EQ(motor.thrust(motor.burnout_time()), 0.0);
  EXPECT_DOUBLE_EQ(motor.burnout_time(), t_ign + 4.8);
}

TEST(Motor, ImpulseIsTheTrapezoidSumAndTheQuadratureOfTheThrust) {
  const double t_ign = 1.7;
  const Motor motor(g_like(), t_ign);
  // Trapezoids of the hand curve above, written out: 114.15575 N s.
  const double by_hand = 0.5 * 0.035 * 30.5 + 0.5 * 0.095 * (30.5 + 40.7) +
                         0.5 * 1.67 * (40.7 + 35.3) + 0.5 * 0.8 * (35.3 + 24.3) +
                         0.5 * 1.2 * (24.3 + 7.6) + 0.5 * 1.0 * 7.6;
  EXPECT_NEAR(motor.total_impulse(), by_hand, 1e-12 * by_hand);
  EXPECT_NEAR(total_impulse(g_like()), by_hand, 1e-12 * by_hand);
  // I(t) against the midpoint rule on motor.thrust with h = 1e-5 s: exact on each linear
  // piece; a cell holding a knot errs by at most |slope jump| h^2 / 8 (1.1e-8 N s for the
  // 871 N/s jump at ignition, six knots: <= 7e-8 N s; measured 6.2e-10 N s); bound 5e-9.
  const double h = 1e-5;
  double quadrature = 0.0, t = t_ign - 0.1;
  for (double checkpoint = t_ign; checkpoint < t_ign + 5.5; checkpoint += 0.37) {
    for (; t + 0.5 * h < checkpoint; t += h) quadrature += h * motor.thrust(t + 0.5 * h);
    EXPECT_NEAR(motor.impulse(t), quadrature, 5e-9) << t;
    EXPECT_NEAR(impulse_at(g_like(), t - t_ign), quadrature, 5e-9) << t;
  }
}

TEST(Motor, MassAtBurnoutIsLoadedMinusPropellant) {
  const Vehicle v = loaded_vehicle();
  const Motor motor(g_like(), 0.4);
  // Exact to rounding (measured: exact; bound 1e-15 kg).
  EXPECT_NEAR(motor.sample(v, motor.burnout_time()).mass, v.mass - 0.0625, 1e-15);
  EXPECT_NEAR(motor.sample(v, 100.0).mass, v.mass - 0.0625, 1e-15);
  EXPECT_EQ(motor.sample(v, 0.0).mass, v.mass);
  EXPECT_NEAR(motor.sample(v, 2.0).mass, mass_at(g_like(), v.mass, 1.6), 1e-12);
  const Vehicle at = motor.vehicle_at(v, 2.0);
  EXPECT_NEAR(at.inertia, v.inertia * at.mass / v.mass, 1e-15);
  EXPECT_EQ(Motor(g_like(), 0.4, false).vehicle_at(v, 2.0).inertia, v.inertia);
}

TEST(Motor, RatesMatchCentralDifferences) {
  const Vehicle v = loaded_vehicle();
  const Motor motor(g_like(), 0.4);
  const double h = 1e-6;
  for (double t : {0.5, 1.0, 2.9, 3.5, 4.9}) {
    const MotorSample s = motor.sample(v, t);
    const MotorSample lo = motor.sample(v, t - h), hi = motor.sample(v, t + h);
    EXPECT_NEAR(s.thrust_rate, (hi.thrust - lo.thrust) / (2 * h), 2e-8) << t;
    EXPECT_NEAR(s.mass_rate, (hi.mass - lo.mass) / (2 * h), 1e-9) << t;
    EXPECT_NEAR(s.inertia_rate, (hi.inertia - lo.inertia) / (2 * h), 5e-11) << t;
  }
}

TEST(Motor, RejectsAnInvalidCurve) {
  ThrustCurve c = g_like();
  c.points.back().thrust = 1.0;  // last thrust must be 0
  EXPECT_THROW(Motor(c, 0.0), std::invalid_argument);
}

TEST(Motor, AveragedDynamicsWithInstantPropulsionEqualTheVehicleForm) {
  // The InstantPropulsion overload must be the same function as the Vehicle form.
  const Vehicle v = Motor(g_like(), 0.0).vehicle_at(loaded_vehicle(), 1.0);
  const State x = (State() << 0.3, 5.0, -0.2, -3.0, 0.05, -0.1).finished();
  const Input u(0.02, -1.5);
  const State a = averaged_dynamics<double>(x, u, v);
  const State b = averaged_dynamics<double, double>(
      x, u, v, InstantPropulsion<double>{v.thrust, v.mass, v.inertia});
  EXPECT_EQ((a - b).norm(), 0.0);
}

TEST(Motor, SpatialVehicleAtTimeIsThePlanarOneWithEachInertiaScaledByTheMass) {
  // The axisymmetric vehicle of the planar one: T(t) and m(t) the planar motor's, Jx = Jy the
  // planar J(t), and Jz / m held; without inertia scaling the inertia stays the loaded one.
  const spatial::Vehicle loaded = spatial::axisymmetric(loaded_vehicle(), 0.004);
  for (bool scale : {true, false}) {
    const Motor motor(g_like(), 0.4, scale);
    for (double t : {0.0, 0.5, 2.9, 6.0}) {
      const Vehicle planar = motor.vehicle_at(loaded_vehicle(), t);
      const spatial::Vehicle v = spatial::vehicle_at(motor, loaded, t);
      EXPECT_EQ(v.thrust, planar.thrust) << t;
      EXPECT_EQ(v.mass, planar.mass) << t;
      EXPECT_NEAR(v.inertia[0], planar.inertia, 1e-16) << t;
      EXPECT_EQ(v.inertia[1], v.inertia[0]) << t;
      const double roll_per_mass = scale ? 0.004 / loaded.mass : 0.004 / v.mass;
      EXPECT_NEAR(v.inertia[2] / v.mass, roll_per_mass, 1e-16) << t;
    }
  }
}

}  // namespace
}  // namespace unthrottled
