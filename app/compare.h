// Planned versus flown: aligns a flown trajectory.csv with a planned reference.csv by time
// and measures how far the flight strayed and how it touched down.
#pragma once

#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "app/csv_table.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

struct Comparison {
  std::array<double, kStateDim> rms{};      ///< per state over the common time span (SI)
  std::array<double, kStateDim> max_abs{};  ///< per state, max |flown - planned|
  double max_position_deviation_m = 0.0;    ///< max over time of the x-z distance
  double common_span_s = 0.0;               ///< length of the compared time span
  bool flown_touched_down = false;          ///< the flown file ends at pz = 0
  double planned_touchdown_t = 0.0, flown_end_t = 0.0;
  double touchdown_time_error_s = 0.0;      ///< flown end - planned final time
  double touchdown_position_error_m = 0.0;  ///< |px flown at touchdown - planned final px|
  double touchdown_vz_mps = 0.0;            ///< flown vz at its end
  double planned_touchdown_vz_mps = 0.0;
  double max_abs_theta_deg = 0.0;           ///< flown
  double max_abs_delta_deg = 0.0;           ///< flown gimbal angle (0 if the file has none)
};

/// Compares at the flown samples inside the planned time span; the planned states are
/// interpolated linearly between its (fine) samples. Throws CliError on missing columns.
Comparison compare_trajectories(const CsvTable& planned, const CsvTable& flown);

nlohmann::ordered_json comparison_json(const Comparison& c);

/// A short human-readable table.
std::string comparison_text(const Comparison& c);

}  // namespace unthrottled
