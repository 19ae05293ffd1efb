// The `window:` section of a scenario: the grid of ignition-time and thrust-scale
// errors `unthrottled window` flies, and the touchdown criteria a cell is judged by.
//   ignition_error_s: [min, max]   s, truth ignition minus planned (min < max)
//   ignition_points: n             >= 2
//   thrust_scale: [min, max]       truth / nominal thrust (0 < min < max)
//   thrust_points: n               >= 2
//   touchdown: {position_error_max_m, speed_max_m_s, tilt_max_deg}  (> 0)
// Every key is optional (defaults in WindowGrid and TouchdownCriteria).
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
