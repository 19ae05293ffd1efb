// The pieces of a flight-log comparison (compare_log.h) that do not depend on the model:
// --columns parsed against a list of state names, the log's time checked, and the log put
// on the plan's clock from its pz and vz series. The planar and the spatial comparisons
// (spatial_compare_log.h) share them.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "unthrottled/mission/compare.h"
#include "unthrottled/mission/compare_log.h"
#include "unthrottled/scenario/csv_table.h"

namespace unthrottled {

/// The state names --columns may map (LogColumn::state indexes them) and their list for
/// messages ("t, px, ...").
struct LogStateNames {
  std::span<const char* const> names;
  const char* list;
};

/// A plan's or a log's time with its pz and vz at each sample (what alignment reads), and
/// whether the log maps them.
struct LogSeries {
  std::string source;
  const std::vector<double>* t = nullptr;
  std::vector<double> pz, vz;
  bool has_pz = true, has_vz = true;
};

namespace compare_log_detail {

/// --columns against `states` (see parse_log_columns).
std::vector<LogColumn> parse_columns(const std::string& spec, const CsvTable& log, const LogStateNames& states);

/// InputError for an empty or one-sample log, or times `t` (the log's, mapped) that do not
/// increase, naming the line and the time column.
void check_log_times(const CsvTable& log, const std::vector<double>& t, const std::vector<LogColumn>& mapping);

/// The first time pz comes down to 0 from above (linear between samples); none if never.
std::optional<double> touchdown_time(const LogSeries& s);

/// The offset (log time - plan time) and the events it was found from (compare_log's
/// alignment rules); InputError naming the file and what is missing.
LogAlignment alignment(const LogSeries& planned, std::optional<double> planned_ignition_t,
                       const LogSeries& log, const LogAlignOption& option);

}  // namespace compare_log_detail
}  // namespace unthrottled
