#include "unthrottled/scenario/scenario_dispersions.h"

#include <string>
#include <utility>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

Dispersions defaults_for(const Scenario& s) {
  Dispersions d;
  d.model = s.actuator ? DispersedModel::kActuator : DispersedModel::kFull;
  return d;
}

}  // namespace

void check_dispersions(YamlReader& reader, const Scenario& s, Dispersions* d) {
  if (!reader.has("model")) d->model = defaults_for(s).model;
  if (d->model == DispersedModel::kActuator && !s.actuator)
    reader.fail("model", "'actuator' needs an actuator section in the scenario");
  // A relative spread stays below 1/truncation so the parameter stays positive at every draw.
  const std::pair<const char*, double> relative[] = {
      {"thrust_scale", d->thrust_scale},
      {"mass_scale", d->mass_scale},
      {"inertia_scale", d->inertia_scale},
      {"lever_arm_scale", d->lever_arm_scale},
      {"actuator_natural_frequency_scale", d->actuator_natural_frequency_scale},
      {"actuator_damping_scale", d->actuator_damping_scale},
      {"motor_thrust_scale", d->motor_thrust_scale},
      {"burn_time_stretch", d->burn_time_stretch}};
  for (const auto& [key, v] : relative)
    if (!(v * d->truncation_sigma < 1.0))
      reader.fail(key, "= " + format_number(v) + " must stay below 1/truncation_sigma = " +
                           format_number(1.0 / d->truncation_sigma) + " so the parameter stays positive");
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
