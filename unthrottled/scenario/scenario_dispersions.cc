#include "unthrottled/scenario/scenario_dispersions.h"

#include <cmath>
#include <numbers>
#include <string>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double non_negative(YamlReader& r, const std::string& key, double fallback) {
  const double v = r.number(key, fallback);
  if (!(v >= 0.0 && std::isfinite(v)))
    r.fail(key, "= " + format_number(v) + " must be a finite number >= 0");
  return v;
}

double positive(YamlReader& r, const std::string& key, double fallback) {
  const double v = r.number(key, fallback);
  if (!(v > 0.0 && std::isfinite(v)))
    r.fail(key, "= " + format_number(v) + " must be a finite number > 0");
  return v;
}

double relative(YamlReader& r, const std::string& key, double fallback, double truncation) {
  const double v = non_negative(r, key, fallback);
  if (!(v * truncation < 1.0))
    r.fail(key, "= " + format_number(v) + " must stay below 1/truncation_sigma = " +
                    format_number(1.0 / truncation) + " so the parameter stays positive");
  return v;
}

// Per-component spreads; angles in degrees in the file.
State read_spreads(YamlReader reader, const State& fallback) {
  State x;
  x[state::kPx] = non_negative(reader, "px", fallback[state::kPx]);
  x[state::kPz] = non_negative(reader, "pz", fallback[state::kPz]);
  x[state::kVx] = non_negative(reader, "vx", fallback[state::kVx]);
  x[state::kVz] = non_negative(reader, "vz", fallback[state::kVz]);
  x[state::kTheta] = non_negative(reader, "theta_deg", fallback[state::kTheta] / kDeg) * kDeg;
  x[state::kQ] = non_negative(reader, "q_deg_s", fallback[state::kQ] / kDeg) * kDeg;
  reader.finish();
  return x;
}

Dispersions defaults_for(const Scenario& s) {
  Dispersions d;
  d.model = s.actuator ? DispersedModel::kActuator : DispersedModel::kFull;
  return d;
}

}  // namespace

Dispersions read_dispersions(YamlReader reader, const Scenario& s) {
  Dispersions d = defaults_for(s);
  const std::string model = reader.text("model", s.actuator ? "actuator" : "full");
  if (model == "full") d.model = DispersedModel::kFull;
  else if (model == "actuator") d.model = DispersedModel::kActuator;
  else reader.fail("model", "'" + model + "' is not one of full, actuator");
  if (d.model == DispersedModel::kActuator && !s.actuator)
    reader.fail("model", "'actuator' needs an actuator section in the scenario");
  d.truncation_sigma = positive(reader, "truncation_sigma", d.truncation_sigma);
  const double cut = d.truncation_sigma;
  d.thrust_scale = relative(reader, "thrust_scale", d.thrust_scale, cut);
  d.mass_scale = relative(reader, "mass_scale", d.mass_scale, cut);
  d.inertia_scale = relative(reader, "inertia_scale", d.inertia_scale, cut);
  d.lever_arm_scale = relative(reader, "lever_arm_scale", d.lever_arm_scale, cut);
  d.actuator_natural_frequency_scale = relative(reader, "actuator_natural_frequency_scale",
                                                d.actuator_natural_frequency_scale, cut);
  d.actuator_damping_scale =
      relative(reader, "actuator_damping_scale", d.actuator_damping_scale, cut);
  d.motor_thrust_scale = relative(reader, "motor_thrust_scale", d.motor_thrust_scale, cut);
  d.burn_time_stretch = relative(reader, "burn_time_stretch", d.burn_time_stretch, cut);
  d.ignition_delay = non_negative(reader, "ignition_delay_s", d.ignition_delay);
  if (auto x = reader.optional_section("initial_state"))
    d.initial_state = read_spreads(*x, d.initial_state);
  if (auto x = reader.optional_section("sensor_noise"))
    d.sensor_noise = read_spreads(*x, d.sensor_noise);
  d.misalignment = non_negative(reader, "misalignment_deg", d.misalignment / kDeg) * kDeg;
  if (reader.has("wind_force_n")) {
    const auto w = reader.numbers("wind_force_n", 2);
    for (double v : w)
      if (!(v >= 0.0 && std::isfinite(v)))
        reader.fail("wind_force_n", "spreads must be finite and >= 0, got " + format_number(v));
    d.wind_force = Eigen::Vector2d(w[0], w[1]);
  }
  d.delay_max = non_negative(reader, "delay_max_s", d.delay_max);
  if (!(d.delay_max <= 1.0)) reader.fail("delay_max_s", "= " + format_number(d.delay_max) + " must be <= 1 s");
  if (auto t = reader.optional_section("touchdown")) d.touchdown = read_touchdown_criteria(*t);
  reader.finish();
  return d;
}

TouchdownCriteria read_touchdown_criteria(YamlReader reader) {
  TouchdownCriteria c;
  c.position_error_max = positive(reader, "position_error_max_m", c.position_error_max);
  c.speed_max = positive(reader, "speed_max_m_s", c.speed_max);
  c.tilt_max = positive(reader, "tilt_max_deg", c.tilt_max / kDeg) * kDeg;
  reader.finish();
  return c;
}

Dispersions scenario_dispersions(const Scenario& s) {
  return s.dispersions ? *s.dispersions : defaults_for(s);
}

CampaignSetup scenario_campaign(const Scenario& s, const GainMatrix& gains) {
  CampaignSetup setup;
  setup.vehicle = s.vehicle;
  setup.law = scenario_law(s, gains);
  setup.reference = hover_reference(s.vehicle, s.setpoint);
  setup.actuator = s.actuator;
  setup.initial_state = s.initial_state;
  setup.options.step = s.step;
  setup.options.t_max = s.t_max;
  setup.options.stop_at_touchdown = s.stop_at_touchdown;
  setup.dispersions = scenario_dispersions(s);
  setup.target_px = s.setpoint[state::kPx];
  return setup;
}

}  // namespace unthrottled
