// The `window:` section of a scenario: the grid of ignition-time and thrust-scale errors
// `unthrottled window` flies, and the touchdown criteria a cell is judged by. Its keys,
// defaults (those of WindowGrid and TouchdownCriteria) and bounds are described in the
// scenario key table (scenario_keys.h, printed as docs/scenarios.md).
#pragma once

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/landing_window.h"

namespace unthrottled {

struct WindowSettings {
  WindowGrid grid;
  TouchdownCriteria criteria;
};

/// Reads the section; throws InputError `FILE:LINE: window.key: what` (exit 2).
WindowSettings read_window_settings(YamlReader reader);

}  // namespace unthrottled
