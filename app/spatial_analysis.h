// `floquet` and `controllability` on a spatial scenario (docs/model.md, section 10): the
// multipliers of the spatial hover orbit with the roll pair neutral, one frequency or a
// sweep on the planar sweep's item runner, records, CSV and table; and the ranks of the
// extended spatial system.
#pragma once

#include <string>

#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

struct SpatialFloquetRequest {
  std::string scenario_file;  ///< for the sweep job's identity
  double nu_hz = 0.0;         ///< > 0: replaces the scenario's
  std::string model = "full";
  bool json = false;
  std::string sweep;  ///< LO:HI:STEP, empty: one frequency
  std::string out;    ///< the sweep CSV
  int threads = 0;
};

/// Runs `floquet` on the spatial scenario s (options already validated by the caller).
void run_spatial_floquet(Scenario s, const SpatialFloquetRequest& request);

/// Runs `controllability` on the spatial scenario s.
void run_spatial_controllability(const Scenario& s, bool json);

}  // namespace unthrottled
