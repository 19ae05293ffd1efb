// The `guidance:` section of a scenario: in-flight re-planning with estimation
// (guidance/guidance_settings.h). Its keys, units, defaults (those of GuidanceSettings and
// EstimatorSettings) and bounds are described in the scenario key table (scenario_keys.h,
// printed as docs/scenarios.md). Needs a planner section with constant thrust (no motor).
#pragma once

#include "unthrottled/guidance/guidance_settings.h"
#include "unthrottled/scenario/yaml_reader.h"

namespace unthrottled {

/// Reads the section; throws InputError `FILE:LINE: guidance.key: bound` (exit 2).
GuidanceSettings read_guidance_settings(YamlReader reader);

}  // namespace unthrottled
