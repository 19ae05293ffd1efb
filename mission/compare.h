// Planned versus flown: aligns a flown trajectory with a planned reference by time and
// measures how far the flight strayed and how it touched down (`compare`, compare.json).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/controller/flight.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

/// How a flight log was put on the plan's clock (compare_log.h): plan time = log time -
/// time_offset_s.
struct LogAlignment {
  std::string file;
  std::string align;             ///< "ignition", "touchdown" or "given"
  double time_offset_s = 0.0;    ///< log time of an instant minus its plan time
  double planned_event_t = 0.0;  ///< ignition or touchdown on the plan's clock (given: 0)
  double log_event_t = 0.0;      ///< the same event on the log's clock (given: the offset)
  std::size_t log_samples = 0;   ///< rows of the log
  std::size_t compared_samples = 0;  ///< plan samples inside the aligned log's span
};

struct Comparison {
  /// States the comparison covers (a flight log may map only some); the others' figures,
  /// and those derived from them, are left out of the report.
  std::array<bool, kStateDim> compared{true, true, true, true, true, true};
  std::optional<LogAlignment> log;  ///< set when the flown side is a flight log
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

/// State k of `s` at `time`, linear between samples, held beyond its ends.
double sample_at(const TrajectorySamples& s, int k, double time);

/// Columns t, the states and, when present, delta of a reference.csv or trajectory.csv;
/// throws InputError on a missing column.
TrajectorySamples trajectory_samples(const CsvTable& table);
TrajectorySamples trajectory_samples(const PlannedSamples& planned);
TrajectorySamples trajectory_samples(const FlightRecord& flight);

/// Compares at the flown samples inside the planned time span; the planned states are
/// interpolated linearly between its (fine) samples. Throws InputError for fewer than 2
/// samples, flown times that do not increase, or no flown sample in the planned span.
Comparison compare_trajectories(const TrajectorySamples& planned, const TrajectorySamples& flown);

/// The two halves of compare_trajectories, for a flown side that is not one file's samples
/// (a flight log, compare_log.h). Deviations of the states c->compared marks, at the flown
/// samples inside the planned span; throws InputError as compare_trajectories does.
void add_deviations(const TrajectorySamples& planned, const TrajectorySamples& flown, Comparison* c);
/// Touchdown figures of a flight ending at (end_t, end), its attitude and gimbal maxima over
/// `flown`'s samples.
void add_touchdown(const TrajectorySamples& planned, double end_t, const State& end,
                   const TrajectorySamples& flown, Comparison* c);

nlohmann::ordered_json comparison_json(const Comparison& c);
/// A flight log's alignment as compare.json's "log" lists it.
nlohmann::ordered_json log_alignment_json(const LogAlignment& a);

/// A short human-readable table.
std::string comparison_text(const Comparison& c);

}  // namespace unthrottled
