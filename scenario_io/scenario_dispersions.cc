#include "unthrottled/scenario/scenario_dispersions.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {


// A relative spread: >= 0 (the key table) and below 1/truncation so the parameter stays
// positive at every draw.
double relative(YamlReader& r, const std::string& key, double truncation) {
  const double v = r.number(key);
  if (!(v * truncation < 1.0))
    r.fail(key, "= " + format_number(v) + " must stay below 1/truncation_sigma = " +
                    format_number(1.0 / truncation) + " so the parameter stays positive");
  return v;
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
  else throw std::logic_error("dispersions.model: unhandled word " + model);
  if (d.model == DispersedModel::kActuator && !s.actuator)
    reader.fail("model", "'actuator' needs an actuator section in the scenario");
  d.truncation_sigma = reader.number("truncation_sigma");
  const double cut = d.truncation_sigma;
  d.thrust_scale = relative(reader, "thrust_scale", cut);
  d.mass_scale = relative(reader, "mass_scale", cut);
  d.inertia_scale = relative(reader, "inertia_scale", cut);
  d.lever_arm_scale = relative(reader, "lever_arm_scale", cut);
  d.actuator_natural_frequency_scale = relative(reader, "actuator_natural_frequency_scale", cut);
  d.actuator_damping_scale = relative(reader, "actuator_damping_scale", cut);
  d.motor_thrust_scale = relative(reader, "motor_thrust_scale", cut);
  d.burn_time_stretch = relative(reader, "burn_time_stretch", cut);
  d.ignition_delay = reader.number("ignition_delay_s");
  if (auto x = reader.optional_section("initial_state")) d.initial_state = read_state_keys(*x);
  if (auto x = reader.optional_section("sensor_noise")) d.sensor_noise = read_state_keys(*x);
  d.misalignment = reader.number("misalignment_deg") * kDeg;
  const auto w = reader.numbers("wind_force_n");
  d.wind_force = Eigen::Vector2d(w[0], w[1]);
  d.delay_max = reader.number("delay_max_s");
  if (auto t = reader.optional_section("touchdown")) d.touchdown = read_touchdown_criteria(*t);
  reader.finish();
  return d;
}

TouchdownCriteria read_touchdown_criteria(YamlReader reader) {
  TouchdownCriteria c;
  c.position_error_max = reader.number("position_error_max_m");
  c.speed_max = reader.number("speed_max_m_s");
  c.tilt_max = reader.number("tilt_max_deg") * kDeg;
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
  setup.sampling = s.controller.sampling;
  return setup;
}

}  // namespace unthrottled
