// Planned versus flown: aligns a flown trajectory with a planned reference by time and
// measures how far the flight strayed and how it touched down (`compare`, compare.json).
#pragma once

#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include <vector>

#include "unthrottled/controller/flight.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/csv_table.h"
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
  double touchdown_speed_mps = 0.0;         ///< flown |(vx, vz)| at its end
  double planned_touchdown_vz_mps = 0.0;
  double max_abs_theta_deg = 0.0;           ///< flown
  double max_abs_delta_deg = 0.0;           ///< flown gimbal angle (0 if the file has none)
};

/// A trajectory to compare: times, states and (flown only, may be empty) gimbal angles.
/// `source` and `lines` (file line of each sample; empty: sample numbers) name samples in
/// errors.
struct TrajectorySamples {
  std::string source;
  std::vector<double> t;
  std::vector<State> x;
  std::vector<double> delta;
  std::vector<int> lines;
};

/// Columns t, the states and, when present, delta of a reference.csv or trajectory.csv;
/// throws InputError on a missing column.
TrajectorySamples trajectory_samples(const CsvTable& table);
TrajectorySamples trajectory_samples(const PlannedSamples& planned);
TrajectorySamples trajectory_samples(const FlightRecord& flight);

/// Compares at the flown samples inside the planned time span; the planned states are
/// interpolated linearly between its (fine) samples. Throws InputError for fewer than 2
/// samples, flown times that do not increase, or no flown sample in the planned span.
Comparison compare_trajectories(const TrajectorySamples& planned, const TrajectorySamples& flown);

nlohmann::ordered_json comparison_json(const Comparison& c);

/// A short human-readable table.
std::string comparison_text(const Comparison& c);

}  // namespace unthrottled
