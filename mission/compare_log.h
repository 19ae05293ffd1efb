// A flight log against a plan (`compare REFERENCE LOG.csv --columns ... --align ...`): the
// log's columns mapped onto the state names with a scale and an offset, the log put on the
// plan's clock (at ignition, at touchdown or by a given offset), the log linearly
// interpolated at the plan's samples and compared there (compare.h's Comparison).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "unthrottled/mission/compare.h"
#include "unthrottled/scenario/csv_table.h"

namespace unthrottled {

/// One `NAME=COLUMN[*SCALE][+OFFSET|-OFFSET]` of --columns: value = column * scale + offset.
struct LogColumn {
  int state = -1;  ///< index into State; -1 for the time t
  std::string column;
  double scale = 1.0, offset = 0.0;
};

/// A log's time and states in SI units, the plan's state layout; `mapped` marks the states
/// --columns named (the others are 0 and not compared).
struct FlightLog {
  TrajectorySamples samples;
  std::array<bool, kStateDim> mapped{};
};

/// Parses --columns (comma-separated mappings, t required, each state at most once) against
/// the log's header. A COLUMN is the longest header name the mapping starts with, so column
/// names may hold '*', '+' and '-'. Throws InputError naming the log file and the mapping:
/// a malformed mapping, an unknown state name, a column the log lacks.
std::vector<LogColumn> parse_log_columns(const std::string& spec, const CsvTable& log);

/// The mapped log; throws InputError for an empty log or times that do not increase
/// (naming the line).
FlightLog flight_log(const CsvTable& log, const std::string& columns);

enum class LogAlign { kIgnition, kTouchdown, kGiven };

struct LogAlignOption {
  LogAlign mode = LogAlign::kTouchdown;
  double offset_s = 0.0;  ///< kGiven: log time minus plan time
};

/// "ignition", "touchdown" or a number of seconds; throws InputError naming --align.
LogAlignOption parse_log_align(const std::string& text);

/// The planned ignition time of a motor plan's reference.csv (t - tau), none without tau.
std::optional<double> planned_ignition_time(const CsvTable& reference);

/// The log compared with the plan, and the log at the compared plan samples (for the plot).
struct LogComparison {
  Comparison comparison;
  TrajectorySamples on_plan;  ///< t on the plan's clock, the log's mapped states
};

/// Aligns, resamples at the plan's samples and compares. Touchdown in the log: the first
/// time pz reaches 0 (linear between samples), else the log's end. Ignition: the first
/// time the vertical acceleration dvz/dt crosses the midpoint between its coast value and
/// its peak, the same detector on the plan and on the log (so its lag cancels).
/// `planned_ignition_t`: the reference's ignition (planned_ignition_time); --align ignition
/// needs it. Throws InputError naming the file and what is missing.
LogComparison compare_log(const TrajectorySamples& planned, std::optional<double> planned_ignition_t,
                          const FlightLog& log, const LogAlignOption& align);

/// log_on_plan.csv: t, then each compared state's planned and logged value (`pz_plan`,
/// `pz_log`) at the compared samples.
std::string log_on_plan_csv(const TrajectorySamples& planned, const LogComparison& c);

}  // namespace unthrottled
