// When in-flight guidance re-plans and over what horizon: shared by the planar
// (in_flight_guidance.h) and the spatial (spatial_guidance.h) guidance.
#pragma once

#include <algorithm>

#include "unthrottled/guidance/guidance_settings.h"

namespace unthrottled {

inline constexpr double kReplanTimeEps = 1e-9;  ///< s, below any step: "at or after" on the step grid

/// The first re-plan time after t on the grid of 1 / rate_hz from `next`.
inline double next_replan_time(double next, double t, double rate_hz) {
  while (next <= t + kReplanTimeEps) next += 1.0 / rate_hz;
  return next;
}

/// Re-planning ends below min_altitude (m, as sensed) or within min_time_to_go of the
/// pre-flight plan's touchdown.
inline bool replanning_ends(const GuidanceSettings& s, double altitude, double touchdown_time, double t) {
  return altitude < s.min_altitude || touchdown_time - t < s.min_time_to_go;
}

/// A re-plan's duration bounds and guess, s: touchdown within touchdown_slack of the
/// pre-flight plan's `touchdown_time` (a shrinking horizon), at least one control step; the
/// guess the previous plan's touchdown, within the bounds.
struct ReplanHorizon {
  double tf_min = 0.0, tf_max = 0.0, tf_guess = 0.0;
};
inline ReplanHorizon replan_horizon(const GuidanceSettings& s, double step, double touchdown_time,
                                    double t_active, double previous_touchdown) {
  ReplanHorizon h;
  h.tf_min = std::max(step, touchdown_time - s.touchdown_slack - t_active);
  h.tf_max = std::max(h.tf_min, touchdown_time + s.touchdown_slack - t_active);
  h.tf_guess = std::clamp(previous_touchdown - t_active, h.tf_min, h.tf_max);
  return h;
}

}  // namespace unthrottled
