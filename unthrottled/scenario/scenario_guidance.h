// The `guidance:` section of a scenario: in-flight re-planning with estimation
// (guidance/guidance_settings.h). Every key is optional; defaults in GuidanceSettings.
//   rate_hz: r                 re-plans per second, in (0, 100]
//   start_s: t                 first re-plan, s, in [0, 1e3]
//   latency_s: L               a re-plan is active L s after its measurement, in [0, 10]
//   segments: N                re-plan segments, whole, in [2, 1000]
//   max_iterations: n          whole, in [1, 10000]
//   tolerance: tol             Ipopt tol, in (0, 1e-2]
//   min_altitude_m: h          no re-plan below, >= 0
//   min_time_to_go_s: t        no re-plan closer to touchdown, >= 0
//   touchdown_slack_s: s       touchdown within s of the pre-flight plan's, >= 0
//   estimate: true|false       re-plan with the estimated thrust and force
//   estimator: {thrust_scale_sigma, force_sigma_n, thrust_scale_walk, force_walk_n,
//               velocity_noise_m_s, velocity_walk_m_s}   (> 0)
// Needs a planner section with constant thrust (no motor).
#pragma once

#include "unthrottled/guidance/guidance_settings.h"
#include "unthrottled/scenario/yaml_reader.h"

namespace unthrottled {

/// Reads the section; throws InputError `FILE:LINE: guidance.key: bound` (exit 2).
GuidanceSettings read_guidance_settings(YamlReader reader);

}  // namespace unthrottled
