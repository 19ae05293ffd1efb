#include "unthrottled/scenario/scenario_guidance.h"

namespace unthrottled {
namespace {

EstimatorSettings read_estimator(YamlReader r) {
  EstimatorSettings e;
  e.thrust_scale_sigma = r.number("thrust_scale_sigma");
  e.force_sigma = r.number("force_sigma_n");
  e.thrust_scale_walk = r.number("thrust_scale_walk");
  e.force_walk = r.number("force_walk_n");
  e.velocity_noise = r.number("velocity_noise_m_s");
  e.velocity_walk = r.number("velocity_walk_m_s");
  e.burn_time_stretch_sigma = r.number("burn_time_stretch_sigma");
  r.finish();
  return e;
}

IgnitionSettings read_ignition(YamlReader r) {
  IgnitionSettings i;
  i.search_span = r.number("search_span_s");
  i.baseline = r.number("baseline_s");
  i.detection_speed = r.number("detection_speed_m_s");
  i.fit_delay = r.number("fit_delay_s");
  r.finish();
  return i;
}

}  // namespace

GuidanceSettings read_guidance_settings(YamlReader r) {
  GuidanceSettings g;
  g.rate_hz = r.number("rate_hz");
  g.start_time = r.number("start_s");
  g.latency = r.number("latency_s");
  g.segments = r.integer("segments");
  g.max_iterations = r.integer("max_iterations");
  g.tolerance = r.number("tolerance");
  g.min_altitude = r.number("min_altitude_m");
  g.min_time_to_go = r.number("min_time_to_go_s");
  g.touchdown_slack = r.number("touchdown_slack_s");
  g.estimate = r.boolean("estimate");
  g.design_thrust_scale = r.number("design_thrust_scale");
  if (auto e = r.optional_section("estimator")) g.estimator = read_estimator(*e);
  if (auto i = r.optional_section("ignition")) g.ignition = read_ignition(*i);
  r.finish();
  return g;
}

}  // namespace unthrottled
