// The thrust model the estimators (thrust_estimator.h, spatial_thrust_estimator.h) filter a
// solid motor with: the nominal motor as the dispersion draws it (sim/motor.h `disperse`),
// T(tau) = (k / s) T_nom(tau / s), m(tau) = m_nom(tau / s), tau = t - t_ign, so the thrust
// acceleration for k = 1 is
//   a(t; s) = g(t_ign + tau / s) / s,   g = T_nom / m_nom,
//   da/ds = -(g + g' tau / s) / s^2,     g' = (T_nom' m_nom - T_nom m_nom') / m_nom^2.
#pragma once

#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// Bounds of the stretch state (10 sigma of the default dispersion's 2 %): a guard against
/// a diverging linearization (the curve and its mass stay defined), not a prior.
inline constexpr double kStretchMin = 0.8, kStretchMax = 1.25;

struct StretchedThrust {
  double accel = 0.0;     ///< m/s^2, a(t; s) for k = 1
  double accel_ds = 0.0;  ///< m/s^2 per unit of s
};

/// a(t; s) and da/ds of `motor` (lit at its ignition time) on the vehicle `loaded` at ignition.
StretchedThrust stretched_thrust(const Motor& motor, const Vehicle& loaded, double t, double stretch);

/// m(t) of the stretched motor's vehicle, kg.
double stretched_mass(const Motor& motor, const Vehicle& loaded, double t, double stretch);

/// The prior of (k, s) at a filter's (re)start: k = r s with the thrust ratio r = k / s
/// (what the first instants of a burn measure, and what a flat stretch of the curve pins)
/// and s independent: var k = var r + r^2 var s, cov(k, s) = r var s. With independent k
/// and s instead, each correction of r would move s by var s / (var k + var s) of it (14 %
/// with the default sigmas), a stretch read from no change of the curve's shape. `p` holds
/// var r at (k, k) on entry.
template <class Matrix>
void couple_scale_and_stretch(Matrix* p, int k, int s, double thrust_scale, double stretch_variance) {
  (*p)(s, s) = stretch_variance;
  (*p)(k, k) += thrust_scale * thrust_scale * stretch_variance;
  (*p)(k, s) = (*p)(s, k) = thrust_scale * stretch_variance;
}

}  // namespace unthrottled
