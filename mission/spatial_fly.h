// Flying a spatial plan: the tracking law along the planned reference in each model of the
// scenario's tracking section, and planned versus flown in 3-D (compare.json of `fly` on a
// spatial scenario).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/mission/compare.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/mission/spatial_plan_run.h"
#include "unthrottled/scenario/csv_table.h"

namespace unthrottled {

/// Planned versus flown in 3-D: per component over the common time span (position,
/// velocity, tilt vector), the largest 3-D position deviation, and the touchdown.
struct SpatialComparison {
  static constexpr int kCompared = 8;  ///< px, py, pz, vx, vy, vz, sx, sy
  /// Components the comparison covers (a flight log may map only some); the figures made of
  /// the others are left out of the report (null in JSON).
  std::array<bool, kCompared> compared{true, true, true, true, true, true, true, true};
  std::optional<LogAlignment> log;  ///< set when the flown side is a flight log
  std::array<double, kCompared> rms{}, max_abs{};
  double max_position_deviation_m = 0.0;    ///< max over time of the 3-D distance
  bool flown_touched_down = false;
  double touchdown_time_error_s = 0.0;      ///< flown end - planned final time
  double touchdown_position_error_m = 0.0;  ///< horizontal distance from the planned final point
  double touchdown_vz_mps = 0.0;
  double touchdown_horizontal_speed_mps = 0.0;
  double touchdown_speed_mps = 0.0;         ///< flown |v| at its end
  double max_tilt_deg = 0.0;                ///< flown
  double max_gimbal_deg = 0.0;              ///< flown |delta|
};
inline constexpr const char* kSpatialComparedNames[SpatialComparison::kCompared] = {"px", "py", "pz", "vx",
                                                                                      "vy", "vz", "sx", "sy"};

/// The compared components of a state: p, v and the tilt vector (sim/attitude.h).
std::array<double, SpatialComparison::kCompared> compared_components(const spatial::State& x);

/// A spatial trajectory to compare: times, states, the gimbal's |delta| (flown; may be
/// empty) and whether it ends on the ground.
struct SpatialTrajectory {
  std::vector<double> t;
  std::vector<spatial::State> x;
  std::vector<double> gimbal;
  bool touched_down = false;
  std::string source;  ///< the file it was read from (names it in errors; may be empty)
};

/// The flight against the plan: the plan interpolated linearly at each flown sample within
/// the planned span.
SpatialComparison compare_spatial(const SpatialTrajectory& planned, const SpatialTrajectory& flown);
/// Its two halves, for a flown side that is not one file's samples (a flight log,
/// spatial_compare_log.h): the deviations of the components c->compared marks, and the
/// touchdown figures of a flight ending at (end_t, end) with its tilt and gimbal maxima over
/// `flown`'s samples.
void add_spatial_deviations(const SpatialTrajectory& planned, const SpatialTrajectory& flown, SpatialComparison* c);
void add_spatial_touchdown(const SpatialTrajectory& planned, double end_t, const spatial::State& end,
                           bool touched_down, const SpatialTrajectory& flown, SpatialComparison* c);
SpatialComparison compare_spatial(const SpatialPlannedSamples& planned, const spatial::FlightRecord& flown);

/// A spatial reference.csv or trajectory.csv (columns t and the 13 state names; a
/// trajectory's delta_1, delta_2 when present); InputError `FILE:LINE: what`. It touched down
/// when its last pz is 0.
SpatialTrajectory spatial_trajectory(const CsvTable& table);

/// A comparison as compare.json lists it (a flight log's: its alignment under "log", the
/// components not mapped under "not_compared").
nlohmann::ordered_json spatial_comparison_json(const SpatialComparison& c);
/// One line: the largest 3-D deviation and the touchdown ("n/a" for what was not compared).
std::string spatial_comparison_text(const SpatialComparison& c);

struct SpatialTrackedFlight {
  SpatialModelFlight flight;
  SpatialComparison comparison;
};

/// The scenario's tracking law along `reference`: constant hover gains or TVLQR from the
/// hover CARE solution (tracking.gains).
std::shared_ptr<const spatial::Tracking> spatial_tracking(const Scenario& s, spatial::ReferenceTrajectory reference);

/// The flights that follow `reference` with the scenario's tracking law (constant hover gains
/// or TVLQR from the hover CARE solution, computed once and shared), one per model.
std::vector<spatial::FlightSetup> spatial_tracking_setups(const Scenario& s, spatial::ReferenceTrajectory reference,
                                                          const std::vector<PlantModel>& models);

/// Flies the plan with every model of tracking.models and compares each flight with it.
std::vector<SpatialTrackedFlight> fly_spatial_plan(const Scenario& s, const SpatialPlanRun& run);

/// compare.json: scenario, plan, gains, compare {model: comparison}.
nlohmann::ordered_json spatial_fly_json(const Scenario& s, const SpatialPlanRun& run,
                                        const std::vector<SpatialTrackedFlight>& flights);

}  // namespace unthrottled
