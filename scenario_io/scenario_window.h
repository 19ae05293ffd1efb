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

/// The grid's ranges after read_keys read the section: each [min, max] with floor < min <
/// max. Throws InputError `FILE:LINE: window.key: what` (exit 2).
void check_window_settings(YamlReader& reader, const WindowGrid& g);

}  // namespace unthrottled
