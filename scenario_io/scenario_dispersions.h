// The `dispersions:` section of a scenario: the spreads of `unthrottled montecarlo` and its
// touchdown criteria, read into Dispersions (campaign/dispersions.h) by their key rows. Its
// keys, units, defaults (those of Dispersions and TouchdownCriteria) and bounds are described
// in the scenario key table (scenario_keys.h, printed as docs/scenarios.md).
#pragma once

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/monte_carlo.h"

namespace unthrottled {

struct Scenario;

/// The constraint of the relative spreads' rows: check_dispersions checks it for each of them.
inline constexpr const char* kBelowTruncation = "below 1/truncation_sigma";

/// The section's checks after read_keys read its keys into `d`: an absent model follows the
/// scenario's actuator section, the relative spreads stay below 1/truncation_sigma. Throws
/// InputError `FILE:LINE: dispersions.key: what` (exit 2).
void check_dispersions(YamlReader& reader, const Scenario& s, Dispersions* d);

/// The scenario's dispersions, or the defaults (model as above) when it has no section.
Dispersions scenario_dispersions(const Scenario& s);

/// The scenario's campaign: setpoint regulation by the oscillatory law with `gains` (the
/// hover LQR), the scenario's actuator, initial state, RK4 settings and dispersions, the
/// setpoint's px as the touchdown target.
CampaignSetup scenario_campaign(const Scenario& s, const GainMatrix& gains);

}  // namespace unthrottled
