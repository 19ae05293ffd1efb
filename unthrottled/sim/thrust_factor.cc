#include "unthrottled/sim/thrust_factor.h"

#include <algorithm>
#include <cmath>

namespace unthrottled {

double thrust_factor(double amplitude, ThrustFactorModel model) {
  if (model == ThrustFactorModel::kBessel) return std::cyl_bessel_j(0.0, amplitude);
  return 0.5 * (1.0 + std::cos(amplitude));
}

double thrust_factor_derivative(double amplitude, ThrustFactorModel model) {
  // J0' = -J1.
  if (model == ThrustFactorModel::kBessel) return -std::cyl_bessel_j(1.0, amplitude);
  return -0.5 * std::sin(amplitude);
}

double oscillation_amplitude(double thrust_increment, double thrust, ThrustFactorModel model) {
  if (thrust_increment >= 0.0) return 0.0;
  const double paper = std::acos(std::clamp(1.0 + 2.0 * thrust_increment / thrust, -1.0, 1.0));
  if (model == ThrustFactorModel::kPaper) return paper;
  // Newton on J0(A) = 1 + dT/T from the paper's value, which is within 1e-3 rad for
  // A <= 30 deg; J0 is decreasing on (0, 3.83), so the iteration is well defined there.
  const double target = 1.0 + thrust_increment / thrust;
  double a = paper;
  for (int i = 0; i < 50; ++i) {
    const double residual = std::cyl_bessel_j(0.0, a) - target;
    const double slope = -std::cyl_bessel_j(1.0, a);
    if (slope == 0.0) break;
    const double step = residual / slope;
    a -= step;
    if (std::abs(step) <= 1e-15 * std::max(1.0, a)) break;
  }
  return a;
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
