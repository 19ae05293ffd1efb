// The `window` job on a spatial scenario with a motor: the oscillatory law and the plain
// TVC law (its plan holds dT = 0) planned by the spatial planner and flown open loop with
// the full spatial model over the window grid (campaign/spatial_landing_window.h), their
// cells parallel::run_items items, window.csv and window.json through the planar window's
// tables (window_tables.h). The guided law and the oracles are not available yet for a
// spatial scenario: spatial_window_job refuses them, and a cell whose law is not open loop
// is where their per-cell flight (guidance/guided_window.h's planar counterpart) goes.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

#include "unthrottled/campaign/spatial_landing_window.h"
#include "unthrottled/mission/spatial_plan_run.h"
#include "unthrottled/mission/window_run.h"
#include "unthrottled/mission/window_tables.h"

namespace unthrottled {

/// One law of the spatial window.
using SpatialLawWindow = LawWindowOf<SpatialPlanRun, spatial::WindowLaw, spatial::WindowCell>;

/// InputError naming the flags of `which` (the guided law, the oracles) a spatial scenario
/// cannot fly yet; nothing when `which` asks for none of them.
void require_spatial_window_laws(const Scenario& s, const WindowLaws& which);

/// The law and tracking for one solved spatial plan: the scenario's tracking gains along it,
/// the nominal motor lit at the plan's ignition.
spatial::WindowLaw spatial_window_law(const Scenario& s, const SpatialPlanRun& run, bool thrust_modulation);

/// What every spatial cell shares: the loaded vehicle, the initial state, the step, the
/// criteria and the planner's target (target_px, target_py) the position error is taken to.
spatial::WindowSetup spatial_window_setup(const Scenario& s, const WindowSettings& settings);

/// A spatial window ready to fly: the laws (oscillatory, plain) with their plans and what
/// their cells share; `unsolved` as WindowJob's.
struct SpatialWindowJob {
  WindowSettings settings;
  Scenario plain;  ///< the plain TVC law's scenario (plain_tvc_scenario)
  std::vector<SpatialLawWindow> laws;
  spatial::WindowSetup setup;
  int unsolved = -1;
  bool ready() const { return unsolved < 0; }
};

/// Plans the laws of the spatial scenario `s`'s window. InputError without a motor section,
/// without a spatial section, or for the laws of `which` (require_spatial_window_laws).
SpatialWindowJob spatial_window_job(const Scenario& s, const WindowLaws& which, bool verbose = false);

/// The cells of every law in turn (window_item_job), each record every bit of the cell.
parallel::ItemJob window_items(const SpatialWindowJob& job);

/// The records of window_items into each law's cells and area.
void collect_window_cells(const parallel::Records& records, SpatialWindowJob* job);

/// The final-state columns of a spatial window.csv row: position, velocity and the tilt
/// vector (sim/attitude.h's reduced coordinates; pz is 0 at touchdown).
inline constexpr const char* kSpatialWindowStateColumns = "px,py,vx,vy,vz,sx,sy";
std::array<double, 7> spatial_window_state_columns(const spatial::State& x);

/// window.csv: a row per law and cell (kSpatialWindowStateColumns between the shared columns).
std::string window_csv(const std::vector<SpatialLawWindow>& laws);

/// window.json: the planar window's fields with "model": "spatial".
nlohmann::ordered_json window_json(const Scenario& s, const WindowSettings& settings,
                                   const std::vector<SpatialLawWindow>& laws);

}  // namespace unthrottled
