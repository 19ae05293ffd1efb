// What `floquet` and `controllability` print with --json for a spatial scenario: the planar
// writers' layout (analysis_json.h) with the spatial coordinates' names, the neutral roll
// pair and the extended spatial system's ranks.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/analysis/spatial_controllability.h"
#include "unthrottled/analysis/spatial_floquet.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// floquet_json of the result with orbit_point, peak_to_peak named by spatial state
/// component, the monodromy's chart coordinates, and the neutral multipliers.
nlohmann::ordered_json spatial_floquet_json(const spatial::FloquetResult& r);

/// `floquet --sweep --json`: floquet_sweep_json's summary and one spatial_floquet_json per nu.
nlohmann::ordered_json spatial_floquet_sweep_json(const Scenario& s, PlantModel model, int steps_per_period,
                                                  const std::vector<spatial::FloquetResult>& results);

/// The planar part of each result (what summarize_sweep and the sweep CSV read).
std::vector<FloquetResult> planar_parts(const std::vector<spatial::FloquetResult>& results);

/// `controllability --json` of a spatial scenario.
nlohmann::ordered_json spatial_controllability_json(const Scenario& s,
                                                    const spatial::ControllabilityReport& r);

}  // namespace unthrottled
