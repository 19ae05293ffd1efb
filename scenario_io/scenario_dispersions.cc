#include "unthrottled/scenario/scenario_dispersions.h"

#include <string>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

Dispersions defaults_for(const Scenario& s) {
  Dispersions d;
  d.model = s.actuator ? DispersedModel::kActuator : DispersedModel::kFull;
  return d;
}

// The keys of `reader`'s section whose rows state kBelowTruncation: each relative spread
// stays below 1/truncation so the parameter stays positive at every draw.
void check_relative_spreads(YamlReader& reader, double truncation) {
  for (const ScenarioKey& k : scenario_keys()) {
    if (k.section != reader.prefix() || k.constraint != kBelowTruncation) continue;
    const double v = reader.number(k.name);
    if (!(v * truncation < 1.0))
      reader.fail(k.name, "= " + format_number(v) + " must stay below 1/truncation_sigma = " +
                              format_number(1.0 / truncation) + " so the parameter stays positive");
  }
}

}  // namespace

void check_dispersions(YamlReader& reader, const Scenario& s, Dispersions* d) {
  if (!reader.has("model")) d->model = defaults_for(s).model;
  if (d->model == DispersedModel::kActuator && !s.actuator)
    reader.fail("model", "'actuator' needs an actuator section in the scenario");
  check_relative_spreads(reader, d->truncation_sigma);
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
