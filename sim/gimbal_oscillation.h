// The oscillation of a two-axis gimbal about its mean angles (docs/model.md, "The
// oscillation in 3-D"). Inner axis: delta = delta_bar + A sin(w t) e_2, the planar law's
// oscillation; the period-mean thrust along the mean nozzle direction is then T a(A)
// exactly (R_y(delta_bar_2 + A sin) averages to a(A) R_y(delta_bar_2) on e_z). Outer axis:
// the same on e_1 (exact only at delta_bar_2 = 0: the mean direction's x component keeps
// its full sin(delta_bar_2)). Conical: the nozzle sweeps the cone of half-angle A about the
// mean direction, n(t) = R(delta_bar) (sin A cos wt, sin A sin wt, cos A), axial factor
// cos A at every instant, and the period-mean thrust is T cos(A) along the mean direction.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "unthrottled/sim/spatial_dynamics.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled::spatial {

enum class Oscillation { kInnerAxis, kOuterAxis, kConical };

const char* to_string(Oscillation oscillation);
/// Parses "inner_axis" | "outer_axis" | "conical"; returns false on anything else.
bool parse_oscillation(const std::string& word, Oscillation* oscillation);

/// sin and cos of the oscillation phase w t.
struct Phase {
  double sin = 0.0;
  double cos = 1.0;
};

/// The gimbal angles at phase `phase` for mean angles `mean` and amplitude A (rad),
/// before the gimbal limit.
inline Gimbal oscillating_gimbal(Oscillation oscillation, const Gimbal& mean, double amplitude,
                                 const Phase& phase) {
  switch (oscillation) {
    case Oscillation::kInnerAxis: return Gimbal(mean[0], mean[1] + amplitude * phase.sin);
    case Oscillation::kOuterAxis: return Gimbal(mean[0] + amplitude * phase.sin, mean[1]);
    case Oscillation::kConical: break;
  }
  const double s = std::sin(amplitude);
  const Eigen::Vector3d cone(s * phase.cos, s * phase.sin, std::cos(amplitude));
  // R_x(delta_1) R_y(delta_2) applied to the cone's direction, then its gimbal angles.
  const double c1 = std::cos(mean[0]), s1 = std::sin(mean[0]);
  const double c2 = std::cos(mean[1]), s2 = std::sin(mean[1]);
  const Eigen::Vector3d ry(c2 * cone.x() + s2 * cone.z(), cone.y(), -s2 * cone.x() + c2 * cone.z());
  const Eigen::Vector3d n(ry.x(), c1 * ry.y() - s1 * ry.z(), s1 * ry.y() + c1 * ry.z());
  return Gimbal(std::atan2(-n.y(), n.z()), std::asin(std::clamp(n.x(), -1.0, 1.0)));
}

/// The gimbal limit: the cone |delta| <= delta_max scales delta back onto the cone; per
/// axis clamps each angle.
inline Gimbal limit_gimbal(const Vehicle& v, const Gimbal& delta) {
  if (v.gimbal_limit == GimbalLimit::kPerAxis)
    return delta.cwiseMax(-v.delta_max).cwiseMin(v.delta_max);
  const double norm = delta.norm();
  return norm > v.delta_max ? Gimbal(delta * (v.delta_max / norm)) : delta;
}

/// The thrust-factor model of an oscillation: the single-axis ones use `single_axis`
/// (the paper's or Bessel's a(A)), the conical one cos A.
inline ThrustFactorModel thrust_factor_of(Oscillation oscillation, ThrustFactorModel single_axis) {
  if (oscillation != Oscillation::kConical) return single_axis;
  return ThrustFactorModel(ThrustFactorShape::kCosine, single_axis.amplitude_gain);
}

}  // namespace unthrottled::spatial
