// Thrust curves, impulse, mass depletion and the hover intervals on synthetic curves whose
// answers are known in closed form. Tolerances: the curve functions are exact for a
// piecewise-linear curve, so results agree with the closed forms up to rounding; 1e-12
// relative (a few hundred ulps) leaves room for the summation order of the trapezoids and
// the root formula, and nothing more.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {
namespace {

constexpr double kRel = 1e-12;

// (0, 0) implicit -> (1, peak) -> (2, 0).
ThrustCurve triangle(double peak) {
  ThrustCurve c;
  c.name = "TRI";
  c.propellant_mass = 0.0;
  c.loaded_mass = 1.0;
  c.points = {{1.0, peak}, {2.0, 0.0}};
  return c;
}

// Constant thrust from an explicit (0, T) to t_end, then a linear drop to 0 in `ramp` s.
ThrustCurve flat(double thrust, double t_end, double ramp, double propellant) {
  ThrustCurve c;
  c.name = "FLAT";
  c.propellant_mass = propellant;
  c.loaded_mass = propellant + 0.05;
  c.points = {{0.0, thrust}, {t_end, thrust}, {t_end + ramp, 0.0}};
  return c;
}

TEST(MotorCurve, InterpolatesWithImplicitStartAndZeroOutside) {
  const ThrustCurve c = triangle(40.0);
  EXPECT_EQ(curve_problem(c), "");
  ASSERT_EQ(curve_knots(c).size(), 3u);
  EXPECT_EQ(curve_knots(c)[0].time, 0.0);
  EXPECT_EQ(thrust_at(c, -0.1), 0.0);
  EXPECT_EQ(thrust_at(c, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(thrust_at(c, 0.25), 10.0);
  EXPECT_DOUBLE_EQ(thrust_at(c, 1.0), 40.0);
  EXPECT_DOUBLE_EQ(thrust_at(c, 1.5), 20.0);
  EXPECT_EQ(thrust_at(c, 2.0), 0.0);
  EXPECT_EQ(thrust_at(c, 2.5), 0.0);
  EXPECT_EQ(burn_time(c), 2.0);
  EXPECT_EQ(peak_thrust(c).thrust, 40.0);
  EXPECT_EQ(peak_thrust(c).time, 1.0);
}

TEST(MotorCurve, ExplicitFirstPointIsAStepAtIgnition) {
  const ThrustCurve c = flat(5.0, 1.0, 1.0, 0.0);
  EXPECT_EQ(curve_knots(c).size(), 3u);  // no implicit (0, 0) added
  EXPECT_EQ(thrust_at(c, -1e-9), 0.0);
  EXPECT_EQ(thrust_at(c, 0.0), 5.0);
  EXPECT_NEAR(total_impulse(c), 5.0 + 2.5, kRel * 7.5);
}

TEST(MotorCurve, ImpulseOfTriangleMatchesClosedForm) {
  const double peak = 40.0;
  const ThrustCurve c = triangle(peak);
  // I(t) = peak t^2 / 2 on the rise, peak - peak (2 - t)^2 / 2 on the fall.
  EXPECT_NEAR(total_impulse(c), peak, kRel * peak);
  EXPECT_EQ(impulse_at(c, -1.0), 0.0);
  EXPECT_NEAR(impulse_at(c, 0.5), peak * 0.125, kRel * peak);
  EXPECT_NEAR(impulse_at(c, 1.0), peak * 0.5, kRel * peak);
  EXPECT_NEAR(impulse_at(c, 1.5), peak * (1.0 - 0.125), kRel * peak);
  EXPECT_NEAR(impulse_at(c, 3.0), peak, kRel * peak);
  EXPECT_NEAR(average_thrust(c), peak / 2.0, kRel * peak);
}

TEST(MotorCurve, ImpulseOfSampledParabolaMatchesTrapezoidErrorFormula) {
  // T(t) = 4 P t (1 - t) sampled at n + 1 points, h = 1/n. Exact integral 2P/3; for a
  // quadratic the composite trapezoid error is exactly -(h^2/12)(T'(1) - T'(0)) = -2P h^2/3,
  // so the sum is 2P/3 (1 - h^2): an independent check of the summation over 1000 pieces.
  const double peak = 30.0;
  const int n = 1000;
  ThrustCurve c;
  c.propellant_mass = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    c.points.push_back({t, i == n ? 0.0 : 4.0 * peak * t * (1.0 - t)});
  }
  ASSERT_EQ(curve_problem(c), "");
  const double h = 1.0 / n;
  const double expected = 2.0 * peak / 3.0 * (1.0 - h * h);
  EXPECT_NEAR(total_impulse(c), expected, kRel * expected);
  EXPECT_NEAR(impulse_at(c, 1.0), expected, kRel * expected);
}

TEST(MotorCurve, ImpulseRateIsThrust) {
  // dI/dt = T(t): central differences of I against the interpolated thrust, away from knots
  // (I is quadratic on a piece, so the central difference is exact but for rounding:
  // ~1e-14 N s / 2e-4 s = 5e-11 N; 1e-8 N leaves margin).
  ThrustCurve c;
  c.points = {{0.0, 4.0}, {0.1, 30.0}, {0.5, 28.0}, {2.0, 10.0}, {2.4, 0.0}};
  for (double t : {0.05, 0.3, 1.234, 2.2}) {
    const double h = 1e-4;
    EXPECT_NEAR((impulse_at(c, t + h) - impulse_at(c, t - h)) / (2 * h), thrust_at(c, t), 1e-8) << t;
  }
}

TEST(MotorMass, DepletesWithImpulse) {
  ThrustCurve c = triangle(40.0);
  c.propellant_mass = 0.06;
  const double loaded = 3.0;
  EXPECT_EQ(mass_at(c, loaded, 0.0), loaded);
  EXPECT_NEAR(mass_at(c, loaded, 1.0), loaded - 0.03, 1e-15);  // half the impulse
  // Burnout: loaded - propellant, to rounding (measured: exact; bound 1e-15 kg).
  EXPECT_NEAR(mass_at(c, loaded, burn_time(c)), loaded - 0.06, 1e-15);
  EXPECT_NEAR(mass_at(c, loaded, 10.0), loaded - 0.06, 1e-15);
  EXPECT_NEAR(inertia_at(c, loaded, 0.12, 10.0), 0.12 * (loaded - 0.06) / loaded, 1e-15);
}

TEST(MotorHover, FlatCurveWithDepletionMatchesClosedForm) {
  // On the plateau m(t) = m_L - k T t with k = m_p / I_total, so T/W crosses 1 where
  // m = T/g and the upper bound r where m = T/(g r):
  //   t1 = (m_L - T/g) / (k T),  t2 = (m_L - T/(g r)) / (k T).
  const double thrust = 30.0, g = 9.81, loaded = 3.2, propellant = 0.5;
  const ThrustCurve c = flat(thrust, 10.0, 0.01, propellant);
  const double r = max_thrust_to_weight(30.0 * std::numbers::pi / 180.0, ThrustFactorModel::kPaper);
  const double k = propellant / total_impulse(c);
  const double t1 = (loaded - thrust / g) / (k * thrust);
  const double t2 = (loaded - thrust / (g * r)) / (k * thrust);
  ASSERT_GT(t1, 0.0);
  ASSERT_LT(t2, 10.0);
  const std::vector<TimeInterval> hover = thrust_to_weight_intervals(c, loaded, g, 1.0, r);
  ASSERT_EQ(hover.size(), 2u);
  EXPECT_NEAR(hover[0].start, t1, kRel * t2);
  EXPECT_NEAR(hover[0].end, t2, kRel * t2);
  // The tail-off passes back down through (1, r): a short interval inside the ramp.
  EXPECT_GT(hover[1].start, 10.0);
  EXPECT_LT(hover[1].end, 10.01);
  // The ratio at the ends is the bound.
  EXPECT_NEAR(thrust_to_weight_at(c, loaded, g, hover[0].start), 1.0, 1e-12);
  EXPECT_NEAR(thrust_to_weight_at(c, loaded, g, hover[0].end), r, 1e-12);
  EXPECT_NEAR(thrust_to_weight_at(c, loaded, g, hover[1].start), r, 1e-12);
  EXPECT_NEAR(thrust_to_weight_at(c, loaded, g, hover[1].end), 1.0, 1e-12);
}

TEST(MotorHover, FlatCurveConstantMassIsOneMergedInterval) {
  // No propellant: T/W = T / (m g) = 1.0545 on the plateau, inside (1, r) from ignition;
  // on the ramp T = T0 (1 - tau/h) reaches m g at tau = h (1 - m g / T0).
  const double thrust = 30.0, g = 9.81, mass = 2.9, ramp = 0.01;
  const ThrustCurve c = flat(thrust, 10.0, ramp, 0.0);
  const double r = max_thrust_to_weight(30.0 * std::numbers::pi / 180.0, ThrustFactorModel::kPaper);
  const std::vector<TimeInterval> hover = thrust_to_weight_intervals(c, mass, g, 1.0, r);
  ASSERT_EQ(hover.size(), 1u);  // plateau and ramp part merged at t = 10
  EXPECT_EQ(hover[0].start, 0.0);
  EXPECT_NEAR(hover[0].end, 10.0 + ramp * (1.0 - mass * g / thrust), kRel * 10.0);
}

TEST(MotorHover, TriangleConstantMassMatchesClosedForm) {
  // T = P t on the rise: W < T < r W for t in (W/P, r W/P), mirrored on the fall.
  const double peak = 40.0, g = 9.81, mass = 30.0 / g, weight = 30.0, r = 1.0718;
  const ThrustCurve c = triangle(peak);
  const std::vector<TimeInterval> hover = thrust_to_weight_intervals(c, mass, g, 1.0, r);
  ASSERT_EQ(hover.size(), 2u);
  EXPECT_NEAR(hover[0].start, weight / peak, kRel);
  EXPECT_NEAR(hover[0].end, r * weight / peak, kRel);
  EXPECT_NEAR(hover[1].start, 2.0 - r * weight / peak, kRel);
  EXPECT_NEAR(hover[1].end, 2.0 - weight / peak, kRel);
}

TEST(MotorHover, NeverWhenTooWeak) {
  const ThrustCurve c = triangle(20.0);
  EXPECT_TRUE(thrust_to_weight_intervals(c, 3.0, 9.81, 1.0, 1.07).empty());
}

TEST(MotorRange, MatchesDenseSamplingAndEndpoints) {
  // A falling thrust with heavy depletion: T/m peaks inside the piece (slope m + k T^2 = 0),
  // which only the stationary-point solve finds. Dense sampling (1e5 points) is an
  // independent lower bound for the max, within (max curvature) * (step/2)^2 ~ 1e-9.
  ThrustCurve c;
  c.propellant_mass = 2.0;
  c.points = {{0.0, 40.0}, {4.0, 10.0}, {4.5, 0.0}};
  const double loaded = 3.0, g = 9.81;
  const TimeInterval window{0.0, 4.0};
  const RatioRange range = thrust_to_weight_range(c, loaded, g, window);
  double sampled_max = 0.0, sampled_min = 1e300;
  for (int i = 0; i <= 100000; ++i) {
    const double r = thrust_to_weight_at(c, loaded, g, 4.0 * i / 100000.0);
    sampled_max = std::max(sampled_max, r);
    sampled_min = std::min(sampled_min, r);
  }
  EXPECT_GE(range.max, sampled_max - 1e-12);
  EXPECT_NEAR(range.max, sampled_max, 1e-9);
  EXPECT_NEAR(range.min, sampled_min, 1e-12);  // the min is at an end here
  // The interior max really is interior.
  EXPECT_GT(range.max, thrust_to_weight_at(c, loaded, g, 0.0) + 1e-3);
  EXPECT_GT(range.max, thrust_to_weight_at(c, loaded, g, 4.0) + 1e-3);
}

TEST(MotorBurn, FivePercentWindowOfTriangle) {
  const TimeInterval w = thrust_above_fraction_of_peak(triangle(40.0), 0.05);
  EXPECT_NEAR(w.start, 0.05, kRel);
  EXPECT_NEAR(w.end, 1.95, kRel);
}

TEST(MotorDispersion, ScaleStretchAndDelay) {
  ThrustCurve c = triangle(40.0);
  c.propellant_mass = 0.06;
  const ThrustCurve scaled = scale_thrust(c, 1.1);
  EXPECT_NEAR(total_impulse(scaled), 1.1 * total_impulse(c), kRel * 44.0);
  EXPECT_EQ(burn_time(scaled), burn_time(c));
  const ThrustCurve stretched = stretch_burn_time(c, 1.2);
  EXPECT_NEAR(total_impulse(stretched), total_impulse(c), kRel * 40.0);
  EXPECT_NEAR(burn_time(stretched), 2.4, kRel);
  EXPECT_NEAR(thrust_at(stretched, 1.2 * 0.7), thrust_at(c, 0.7) / 1.2, kRel * 40.0);
  const ThrustCurve both = disperse(c, {1.1, 1.2, 0.3});
  EXPECT_NEAR(total_impulse(both), 1.1 * total_impulse(c), kRel * 44.0);
  EXPECT_NEAR(burn_time(both), 2.4, kRel);
  EXPECT_EQ(both.propellant_mass, c.propellant_mass);
  // Commanded at 2 s, lit 0.3 s late: no thrust until 2.3 s.
  EXPECT_NEAR(time_since_ignition(2.5, 2.0, 0.3), 0.2, 1e-15);
  EXPECT_EQ(thrust_at(c, time_since_ignition(2.2, 2.0, 0.3)), 0.0);
  EXPECT_EQ(c.points[0].thrust, 40.0);  // the nominal curve is untouched
}

TEST(MotorClass, Letters) {
  EXPECT_EQ(impulse_class(1.0), '?');
  EXPECT_EQ(impulse_class(2.5), 'A');
  EXPECT_EQ(impulse_class(49.5), 'F');
  EXPECT_EQ(impulse_class(117.5), 'G');
  EXPECT_EQ(impulse_class(160.0), 'G');
  EXPECT_EQ(impulse_class(160.1), 'H');
}

TEST(MotorCurve, ProblemsAreNamed) {
  ThrustCurve c;
  EXPECT_EQ(curve_problem(c), "no thrust points");
  c.points = {{0.1, 10.0}, {0.1, 5.0}, {0.2, 0.0}};
  EXPECT_NE(curve_problem(c).find("not increasing"), std::string::npos);
  c.points = {{0.1, 10.0}, {0.2, -1.0}, {0.3, 0.0}};
  EXPECT_NE(curve_problem(c).find("negative thrust"), std::string::npos);
  c.points = {{0.1, 10.0}, {0.2, 1.0}};
  EXPECT_EQ(curve_problem(c), "last thrust is not 0");
}

}  // namespace
}  // namespace unthrottled
