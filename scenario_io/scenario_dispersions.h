// The `dispersions:` section of a scenario: the spreads of `unthrottled montecarlo` and its
// touchdown criteria, read into Dispersions (campaign/dispersions.h). Its keys, units,
// defaults (those of Dispersions and TouchdownCriteria) and bounds are described in the
// scenario key table (scenario_keys.h, printed as docs/scenarios.md).
#pragma once

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/monte_carlo.h"

namespace unthrottled {

struct Scenario;

/// Reads the section; `s` must already hold the actuator section if any. Throws InputError
/// `FILE:LINE: dispersions.key: what` (exit 2).
Dispersions read_dispersions(YamlReader reader, const Scenario& s);

/// A `touchdown: {position_error_max_m, speed_max_m_s, tilt_max_deg}` mapping (each > 0,
/// defaults those of TouchdownCriteria).
TouchdownCriteria read_touchdown_criteria(YamlReader reader);

/// The scenario's dispersions, or the defaults (model as above) when it has no section.
Dispersions scenario_dispersions(const Scenario& s);

/// The scenario's campaign: setpoint regulation by the oscillatory law with `gains` (the
/// hover LQR), the scenario's actuator, initial state, RK4 settings and dispersions, the
/// setpoint's px as the touchdown target.
CampaignSetup scenario_campaign(const Scenario& s, const GainMatrix& gains);

}  // namespace unthrottled
