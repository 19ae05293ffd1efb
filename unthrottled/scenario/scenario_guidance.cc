#include "unthrottled/scenario/scenario_guidance.h"

#include <cmath>
#include <string>

namespace unthrottled {
namespace {

double in_range(YamlReader& r, const std::string& key, double fallback, double lo, double hi,
                bool open_lo) {
  const double v = r.number(key, fallback);
  const bool above = open_lo ? v > lo : v >= lo;
  if (!(std::isfinite(v) && above && v <= hi))
    r.fail(key, "= " + format_number(v) + " must be in " + (open_lo ? "(" : "[") +
                    format_number(lo) + ", " + format_number(hi) + "]");
  return v;
}

int whole(YamlReader& r, const std::string& key, int fallback, int lo, int hi) {
  const double v = r.number(key, fallback);
  if (!(v >= lo && v <= hi && v == std::floor(v)))
    r.fail(key, "= " + format_number(v) + " must be a whole number in [" + std::to_string(lo) +
                    ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

EstimatorSettings read_estimator(YamlReader r, EstimatorSettings e) {
  e.thrust_scale_sigma = in_range(r, "thrust_scale_sigma", e.thrust_scale_sigma, 0.0, 1.0, true);
  e.force_sigma = in_range(r, "force_sigma_n", e.force_sigma, 0.0, 1e4, true);
  e.thrust_scale_walk = in_range(r, "thrust_scale_walk", e.thrust_scale_walk, 0.0, 1.0, true);
  e.force_walk = in_range(r, "force_walk_n", e.force_walk, 0.0, 1e4, true);
  e.velocity_noise = in_range(r, "velocity_noise_m_s", e.velocity_noise, 0.0, 10.0, true);
  e.velocity_walk = in_range(r, "velocity_walk_m_s", e.velocity_walk, 0.0, 10.0, true);
  r.finish();
  return e;
}

}  // namespace

GuidanceSettings read_guidance_settings(YamlReader r) {
  GuidanceSettings g;
  g.rate_hz = in_range(r, "rate_hz", g.rate_hz, 0.0, 100.0, true);
  g.start_time = in_range(r, "start_s", g.start_time, 0.0, 1e3, false);
  g.latency = in_range(r, "latency_s", g.latency, 0.0, 10.0, false);
  g.segments = whole(r, "segments", g.segments, 2, 1000);
  g.max_iterations = whole(r, "max_iterations", g.max_iterations, 1, 10000);
  g.tolerance = in_range(r, "tolerance", g.tolerance, 0.0, 1e-2, true);
  g.min_altitude = in_range(r, "min_altitude_m", g.min_altitude, 0.0, 1e4, false);
  g.min_time_to_go = in_range(r, "min_time_to_go_s", g.min_time_to_go, 0.0, 1e3, false);
  g.touchdown_slack = in_range(r, "touchdown_slack_s", g.touchdown_slack, 0.0, 1e3, false);
  g.estimate = r.boolean("estimate", g.estimate);
  if (auto e = r.optional_section("estimator")) g.estimator = read_estimator(*e, g.estimator);
  r.finish();
  return g;
}

}  // namespace unthrottled
