// A flight log against a spatial plan (`compare REFERENCE LOG.csv --columns ...` on a
// spatial reference.csv): the log's columns mapped onto the spatial state's names (t, p, v,
// the attitude quaternion scalar first and body-to-inertial, the body rates) with a scale and
// an offset, put on the plan's clock (at touchdown, at ignition or by a given offset) and
// linearly interpolated at the plan's samples, then compared there in 3-D (spatial_fly.h's
// SpatialComparison). The parsing and the alignment are the planar log's
// (compare_log_detail.h).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "unthrottled/mission/compare_log.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/scenario/csv_table.h"

namespace unthrottled {

/// A log's time and states in SI units, the spatial state layout; `mapped` marks the states
/// --columns named (the others are the plan's where compared). The quaternion is mapped
/// whole (qw, qx, qy, qz) or not at all, and each row's is normalized.
struct SpatialFlightLog {
  std::string source;
  std::vector<int> lines;
  std::vector<double> t;
  std::vector<spatial::State> x;
  std::array<bool, spatial::kStateDim> mapped{};
};

/// Parses --columns against the spatial state names and reads the log; InputError naming
/// the log and the mapping or line (as flight_log), also for a quaternion mapped in part or
/// of norm 0 on a line.
SpatialFlightLog spatial_flight_log(const CsvTable& log, const std::string& columns);

/// The log compared with the plan, and the log at the compared plan samples (for the plot).
struct SpatialLogComparison {
  SpatialComparison comparison;
  SpatialTrajectory on_plan;  ///< t on the plan's clock, the log's states (unmapped: the plan's)
};

/// Aligns, resamples at the plan's samples and compares: p and v where mapped, the tilt
/// vector where the quaternion is; the touchdown at the log's first pz = 0 (else its end).
/// `planned_ignition_t` as compare_log's. Throws InputError naming the file and what is
/// missing.
SpatialLogComparison compare_spatial_log(const SpatialTrajectory& planned, std::optional<double> planned_ignition_t,
                                         const SpatialFlightLog& log, const LogAlignOption& align);

/// log_on_plan.csv: t, then each compared component's planned and logged value (`py_plan`,
/// `py_log`; sx, sy the tilt vector) at the compared samples.
std::string spatial_log_on_plan_csv(const SpatialTrajectory& planned, const SpatialLogComparison& c);

}  // namespace unthrottled
