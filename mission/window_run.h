// The `window` job (the landing window of a solid-motor scenario) as a library call: the
// laws (the oscillatory one and a plain TVC law whose plan holds dT = 0, flying their plans
// open loop; optionally the oscillatory law guided in flight by the scenario's guidance
// section, and the oracles planning each cell for its truth motor, known before the flight
// or from its ignition on), the setup every cell shares, the cells as parallel::run_items
// items, window.csv and window.json. The open-loop cells are campaign/landing_window.h's
// fly_window_cell, the others guidance/guided_window.h's. The CLI and the Python module only
// parse their arguments into WindowLaws, run the items and report.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/guidance/guided_window.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/mission/window_tables.h"
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// One law of the planar window (window_tables.h).
using LawWindow = LawWindowOf<PlanRun, WindowLaw, WindowCell>;

/// The scenario's window section or the defaults; InputError without a motor section.
WindowSettings window_settings(const Scenario& s);

/// The scenario as the plain TVC law plans it: no thrust modulation (dT = 0).
Scenario plain_tvc_scenario(const Scenario& s);

/// The law and tracking for one solved plan: the nominal motor lit at the plan's ignition.
WindowLaw window_law(const Scenario& s, const PlanRun& run, bool thrust_modulation);

/// What every cell shares: the loaded vehicle, the initial state, the step, the criteria.
WindowSetup window_setup(const Scenario& s, const WindowSettings& settings);

/// What the guided and oracle cells share: the scenario's campaign setup with every spread
/// zero and the window's criteria (window_campaign_setup), tracking the pre-flight plan,
/// and the guidance plan (the scenario's guidance section; its defaults for the oracle
/// alone). The guided law and the after-ignition oracle command the ignition of the plan
/// for the design motor (guidance.design_thrust_scale; the scenario's plan at 1): their
/// setup, plan and pre-flight plan are the `commanded_` ones. InputError when `guided` and
/// the scenario has no guidance section.
struct GuidedWindowSetup {
  CampaignSetup setup;
  std::shared_ptr<const GuidancePlan> plan;
  PlanRun pre_flight;
  CampaignSetup commanded_setup;
  std::shared_ptr<const GuidancePlan> commanded_plan;
  PlanRun commanded_pre_flight;
};
GuidedWindowSetup guided_window_setup(const Scenario& s, const WindowSettings& settings,
                                      bool guided);

/// The laws a window flies besides the oscillatory and the plain TVC one.
struct WindowLaws {
  bool guided = false;                 ///< re-planning in flight (the guidance section)
  bool oracle = false;                 ///< each cell planned before the flight for its motor
  bool oracle_after_ignition = false;  ///< the same from the motor's ignition on
};

/// A window campaign ready to fly: its settings, every law with its plan (oscillatory,
/// plain, then guided and the oracles asked for, in that order), and the setups its cells
/// share. `unsolved` names the law whose plan failed (0 or 1; then the later laws are not
/// planned and the job cannot fly), -1 when all solved.
struct WindowJob {
  WindowSettings settings;
  Scenario plain;  ///< the plain TVC law's scenario (plain_tvc_scenario)
  std::vector<LawWindow> laws;
  std::optional<GuidedWindowSetup> guided;
  WindowSetup setup;
  int unsolved = -1;
  bool ready() const { return unsolved < 0; }
};

/// Plans the laws of `s`'s window (`verbose`: the planner's iteration logs). InputError
/// without a motor section, or `guided` without a guidance section.
WindowJob window_job(const Scenario& s, const WindowLaws& which, bool verbose = false);

/// The cells of every law in turn as items for parallel::run_items (item = law * cells +
/// cell), each record every bit of the cell's WindowCell. The identity names the laws when
/// there are more than two; a caller that resumes from files adds theirs.
parallel::ItemJob window_items(const WindowJob& job);

/// The records of window_items into each law's cells and area.
void collect_window_cells(const parallel::Records& records, WindowJob* job);

/// The final-state columns of a planar window.csv row.
inline constexpr const char* kPlanarWindowStateColumns = "px,vx,vz,theta";
std::array<double, 4> planar_window_state_columns(const State& x);

/// window.csv: a row per law and cell (final px, vx, vz, theta and the judged figures).
std::string window_csv(const std::vector<LawWindow>& laws);

/// window.json: grid, criteria, per law its plan's ignition and touchdown, landed cells and
/// area; the area ratio oscillatory / plain (null when the plain law lands nowhere); with a
/// guided law its landed cells over the oscillatory law's and over each oracle's.
nlohmann::ordered_json window_json(const Scenario& s, const WindowSettings& settings,
                                   const std::vector<LawWindow>& laws);

}  // namespace unthrottled
