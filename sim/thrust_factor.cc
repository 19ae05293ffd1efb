#include "unthrottled/sim/thrust_factor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace unthrottled {
namespace {

// Below this |x| J1(x)/x uses its Taylor series 1/2 - x^2/16 (error < 1e-13).
constexpr double kSeriesBelow = 1e-4;

// std::cyl_bessel_j takes x >= 0 only: J0 is even, J1 odd.
double bessel_j0(double x) { return std::cyl_bessel_j(0.0, std::abs(x)); }
double bessel_j1(double x) { return std::copysign(std::cyl_bessel_j(1.0, std::abs(x)), x); }

double shape_value(double x, ThrustFactorShape shape) {
  if (shape == ThrustFactorShape::kBessel) return bessel_j0(x);
  if (shape == ThrustFactorShape::kCosine) return std::cos(x);
  return 0.5 * (1.0 + std::cos(x));
}

double shape_derivative(double x, ThrustFactorShape shape) {
  if (shape == ThrustFactorShape::kBessel) return -bessel_j1(x);  // J0' = -J1
  if (shape == ThrustFactorShape::kCosine) return -std::sin(x);
  return -0.5 * std::sin(x);
}

double shape_second_derivative(double x, ThrustFactorShape shape) {
  if (shape == ThrustFactorShape::kBessel) {
    // J0'' = -J0 + J1(x)/x.
    const double j1_over_x = std::abs(x) < kSeriesBelow ? 0.5 - x * x / 16.0 : bessel_j1(x) / x;
    return -bessel_j0(x) + j1_over_x;
  }
  if (shape == ThrustFactorShape::kCosine) return -std::cos(x);
  return -0.5 * std::cos(x);
}

}  // namespace

double pitch_swing_ratio(double thrust, double lever_arm, double inertia, double nu_hz) {
  const double w = 2.0 * std::numbers::pi * nu_hz;
  return thrust * lever_arm / (inertia * w * w);
}

double thrust_factor(double amplitude, ThrustFactorModel model) {
  return shape_value(model.amplitude_gain * amplitude, model.shape);
}

double thrust_factor_derivative(double amplitude, ThrustFactorModel model) {
  const double g = model.amplitude_gain;
  return g * shape_derivative(g * amplitude, model.shape);
}

double thrust_factor_second_derivative(double amplitude, ThrustFactorModel model) {
  const double g = model.amplitude_gain;
  return g * g * shape_second_derivative(g * amplitude, model.shape);
}

double oscillation_amplitude(double thrust_increment, double thrust, ThrustFactorModel model) {
  if (thrust_increment >= 0.0) return 0.0;
  // The thrust-direction amplitude x = g A with shape(x) = 1 + dT/T.
  if (model.shape == ThrustFactorShape::kCosine)
    return std::acos(std::clamp(1.0 + thrust_increment / thrust, -1.0, 1.0)) / model.amplitude_gain;
  const double paper = std::acos(std::clamp(1.0 + 2.0 * thrust_increment / thrust, -1.0, 1.0));
  double x = paper;
  if (model.shape == ThrustFactorShape::kBessel) {
    // Newton on J0(x) = 1 + dT/T from the paper's value, which is within 1e-3 rad for
    // x <= 30 deg; J0 is decreasing on (0, 3.83), so the iteration is well defined there.
    const double target = 1.0 + thrust_increment / thrust;
    for (int i = 0; i < 50; ++i) {
      const double slope = -bessel_j1(x);
      if (slope == 0.0) break;
      const double step = (bessel_j0(x) - target) / slope;
      x -= step;
      if (std::abs(step) <= 1e-15 * std::max(1.0, x)) break;
    }
  }
  return x / model.amplitude_gain;
}

double oscillation_amplitude_derivative(double thrust_increment, double thrust,
                                        ThrustFactorModel model) {
  if (thrust_increment >= 0.0) return 0.0;
  const double a = oscillation_amplitude(thrust_increment, thrust, model);
  // a(A(dT)) = 1 + dT/T  =>  dA/d(dT) = 1 / (T a'(A)).
  return 1.0 / (thrust * thrust_factor_derivative(a, model));
}

double thrust_increment_min(double thrust, double amplitude_max, ThrustFactorModel model) {
  return thrust * (thrust_factor(amplitude_max, model) - 1.0);
}

double max_thrust_to_weight(double amplitude_max, ThrustFactorModel model) {
  return 1.0 / thrust_factor(amplitude_max, model);
}

}  // namespace unthrottled
