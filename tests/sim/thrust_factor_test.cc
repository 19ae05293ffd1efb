// Thrust factor a(A) of the oscillation (eqs. 25-27): paper approximation vs exact J0,
// the amplitude inversion, and the case-study numbers of model.md.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/vehicle.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::kDeg;

// The exact mean-thrust factor, independently of the library: the period mean of
// cos(A sin(w t)) by the trapezoidal rule, spectrally accurate for a periodic integrand
// (2000 points: error ~1e-16).
double period_mean_of_cos(double amplitude) {
  const int n = 2000;
  double mean = 0.0;
  for (int k = 0; k < n; ++k) mean += std::cos(amplitude * std::sin(2 * std::numbers::pi * k / n));
  return mean / n;
}

// |a_paper(A) - a_exact(A)| / a_exact(A), the library's paper factor against the quadrature.
double paper_relative_error(double deg) {
  const double exact = period_mean_of_cos(deg * kDeg);
  return std::abs(thrust_factor(deg * kDeg, ThrustFactorModel::kPaper) - exact) / exact;
}

TEST(ThrustFactor, PaperApproximationWithinFiveHundredthsOfAPercentUpTo30Deg) {
  double worst = 0.0;
  for (double deg = 0.0; deg <= 30.0; deg += 0.25) worst = std::max(worst, paper_relative_error(deg));
  EXPECT_LT(worst, 5e-4);
  // The paper quotes the relative error as 4.1e-4 at 30 deg and 7.9e-5 at 20 deg;
  // two printed digits -> tolerance half a unit of the last digit.
  EXPECT_NEAR(paper_relative_error(30.0), 4.1e-4, 0.05e-4);
  EXPECT_NEAR(paper_relative_error(20.0), 7.9e-5, 0.05e-5);
}

TEST(ThrustFactor, PaperApproximationDiffersFromJ0AtFourthOrder) {
  // (1 + cos A)/2 = 1 - A^2/4 + A^4/48 - A^6/1440 + ..., J0(A) = 1 - A^2/4 + A^4/64 -
  // A^6/2304 + ...: they agree to second order and differ by A^4/192 - A^6 (1/1440 -
  // 1/2304) + O(A^8). Measured relative gap to the two-term series: 2e-8 at 2 deg, 3e-8 at
  // 4 deg, 4.1e-7 at 8 deg (the A^8 term); bound 2e-6.
  for (double deg : {2.0, 4.0, 8.0}) {
    const double a = deg * kDeg;
    const double difference = thrust_factor(a, ThrustFactorModel::kPaper) - period_mean_of_cos(a);
    const double series = std::pow(a, 4) / 192.0 - std::pow(a, 6) * (1.0 / 1440.0 - 1.0 / 2304.0);
    EXPECT_NEAR(difference / series, 1.0, 2e-6) << deg;
  }
}

TEST(ThrustFactor, BesselIsTheMeanOfCosOverOnePeriod) {
  for (double deg : {5.0, 19.65, 30.0}) {
    const double a = deg * kDeg;
    EXPECT_NEAR(thrust_factor(a, ThrustFactorModel::kBessel), period_mean_of_cos(a), 1e-14) << deg;
  }
}

// Round trip dT(A) -> A: the paper inversion is a closed-form acos, the Bessel one Newton to
// machine precision; measured 1.6e-14 rad at most; bound 1e-13.
TEST(ThrustFactor, AmplitudeInversionRoundTrips) {
  const double thrust = 30.3129;
  for (auto model : {ThrustFactorModel(ThrustFactorModel::kPaper),
                     ThrustFactorModel(ThrustFactorModel::kBessel),
                     ThrustFactorModel(ThrustFactorModel::kBessel, 1.37),
                     ThrustFactorModel(ThrustFactorModel::kPaper, 1.2)}) {
    for (double deg = 0.5; deg <= 30.0; deg += 0.5) {
      const double a = deg * kDeg;
      const double dT = thrust * (thrust_factor(a, model) - 1.0);
      EXPECT_NEAR(oscillation_amplitude(dT, thrust, model), a, 1e-13) << deg;
    }
    EXPECT_EQ(oscillation_amplitude(0.0, thrust, model), 0.0);
    EXPECT_EQ(oscillation_amplitude(0.5, thrust, model), 0.0);
  }
}

TEST(ThrustFactor, AmplitudeDerivativeMatchesCentralDifferences) {
  const double thrust = 30.3129;
  for (auto model : {ThrustFactorModel(ThrustFactorModel::kPaper),
                     ThrustFactorModel(ThrustFactorModel::kBessel),
                     ThrustFactorModel(ThrustFactorModel::kBessel, 1.37)}) {
    for (double dT : {-1.9, -0.883, -0.2}) {
      const double h = 1e-6;
      const double fd = (oscillation_amplitude(dT + h, thrust, model) -
                         oscillation_amplitude(dT - h, thrust, model)) / (2 * h);
      // Central-difference truncation ~h^2 A''' plus rounding 1e-16/h: ~1e-9 relative;
      // measured 9.8e-10 at most; bound 5e-9.
      EXPECT_NEAR(oscillation_amplitude_derivative(dT, thrust, model), fd, 5e-9 * std::abs(fd));
    }
  }
}

// The pitch-swing factor against the motion it models: the pitch equation of the full model,
// theta'' = (T l / J) sin(delta), delta = A sin(w t), integrated by RK4 (4000 steps per
// period) on its periodic orbit (the initial rate that cancels the drift over one period,
// found by one shooting pass); the mean thrust factor is the length of the period mean of
// (cos, sin)(delta - theta), independent of the orbit's mean pitch.
double integrated_swing_factor(double amplitude, const Vehicle& v, double nu_hz) {
  const double w = 2 * std::numbers::pi * nu_hz;
  const double torque = v.thrust * v.lever_arm / v.inertia;
  const int n = 4000;
  const double h = 1.0 / (nu_hz * n);
  auto accel = [&](double t) { return torque * std::sin(amplitude * std::sin(w * t)); };
  auto period = [&](double q0, double* mean_cos, double* mean_sin) {
    double theta = 0.0, q = q0, c = 0.0, s = 0.0;
    for (int k = 0; k < n; ++k) {
      const double t = k * h;
      c += std::cos(amplitude * std::sin(w * t) - theta);
      s += std::sin(amplitude * std::sin(w * t) - theta);
      // theta'' = f(t) alone: RK4 with k2 = k3.
      const double f0 = accel(t), f1 = accel(t + h / 2), f2 = accel(t + h);
      theta += h * q + h * h / 6.0 * (f0 + 2.0 * f1);
      q += h / 6.0 * (f0 + 4.0 * f1 + f2);
    }
    *mean_cos = c / n;
    *mean_sin = s / n;
    return theta;
  };
  double c = 0.0, s = 0.0;
  const double drift = period(0.0, &c, &s);
  period(-drift * nu_hz, &c, &s);
  return std::hypot(c, s);
}

TEST(ThrustFactor, PitchSwingGainGivesTheMeanThrustOnTheOpenLoopPitchOrbit) {
  const Vehicle v = paper_vehicle();
  const double nu_hz = 3.0;
  const double swing = pitch_swing_ratio(v.thrust, v.lever_arm, v.inertia, nu_hz);
  // s = T l / (J w^2) = 30.3129 * 0.52 / (0.12 * (6 pi)^2) = 15.762708 / 42.636691.
  EXPECT_NEAR(swing, 0.3696982, 1e-7);
  // Without feedback the thrust direction swings by (1 + s) A at first order.
  const ThrustFactorModel model(ThrustFactorModel::kBessel, 1.0 + swing);
  for (double deg : {10.0, 20.0, 25.0, 30.0}) {
    const double a = deg * kDeg;
    const double flown = integrated_swing_factor(a, v, nu_hz);
    // The linear gain omits the sin nonlinearity of the torque and the orbit's higher
    // harmonics: measured differences -2.9e-5 (10 deg), -4.5e-4 (20), -1.1e-3 (25), -2.2e-3
    // (30), ~0.031 A^4; bound 0.04 A^4.
    EXPECT_NEAR(thrust_factor(a, model), flown, 0.04 * std::pow(a, 4)) << deg;
    // The factor without the swing misses it by percents.
    if (deg == 20.0) {
      EXPECT_GT(thrust_factor(a, ThrustFactorModel::kBessel) - flown, 0.02);
    }
  }
}

// a'(A) and a''(A) of a model with an amplitude gain against central differences of a and a'.
TEST(ThrustFactor, AmplitudeGainDerivativesMatchCentralDifferences) {
  for (auto model : {ThrustFactorModel(ThrustFactorModel::kBessel, 1.37),
                     ThrustFactorModel(ThrustFactorModel::kPaper, 0.89)}) {
    for (double a : {-0.3, 1e-4, 0.05, 0.35, 0.52}) {
      const double h = 1e-5;
      const double d1 = (thrust_factor(a + h, model) - thrust_factor(a - h, model)) / (2 * h);
      const double d2 =
          (thrust_factor_derivative(a + h, model) - thrust_factor_derivative(a - h, model)) / (2 * h);
      // Truncation h^2 |a'''| / 6 ~ 1e-10 plus rounding 1e-16 / h ~ 1e-11; bound 1e-9.
      EXPECT_NEAR(thrust_factor_derivative(a, model), d1, 1e-9) << a;
      EXPECT_NEAR(thrust_factor_second_derivative(a, model), d2, 1e-9) << a;
    }
  }
}

TEST(ThrustFactor, CaseStudyNumbers) {
  // model.md: T = 30.313 N, hover dT = -0.883 N, hover A = 19.65 deg, dT_min = -2.031 N,
  // T/W interval (1, 1.0718) for 30 deg; all printed to the last digit shown.
  const Vehicle v = paper_vehicle();
  EXPECT_NEAR(v.thrust, 30.313, 0.0005);
  const double dT_hover = v.weight() - v.thrust;
  EXPECT_NEAR(dT_hover, -0.883, 0.0005);
  EXPECT_NEAR(oscillation_amplitude(dT_hover, v.thrust, ThrustFactorModel::kPaper) / kDeg, 19.65,
              0.005);
  EXPECT_NEAR(thrust_increment_min(v.thrust, v.delta_max, ThrustFactorModel::kPaper), -2.031,
              0.0005);
  EXPECT_NEAR(max_thrust_to_weight(v.delta_max, ThrustFactorModel::kPaper), 1.0718, 0.00005);
}

}  // namespace
}  // namespace unthrottled
