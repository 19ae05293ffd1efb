// The parts of the `window` job (the landing window of a solid-motor scenario) that are not
// the work distribution: the two laws (the oscillatory one and a plain TVC law whose plan
// holds dT = 0), the setup every cell shares, and window.json. The cells themselves are
// campaign/landing_window.h's fly_window_cell.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// One law of the window: its plan, its law with tracking, its cells and their area.
struct LawWindow {
  const char* name = "";
  PlanRun plan;
  WindowLaw law;
  std::vector<WindowCell> cells;
  WindowArea area;
};

/// The scenario's window section or the defaults; InputError without a motor section.
WindowSettings window_settings(const Scenario& s);

/// The scenario as the plain TVC law plans it: no thrust modulation (dT = 0).
Scenario plain_tvc_scenario(const Scenario& s);

/// The law and tracking for one solved plan: the nominal motor lit at the plan's ignition.
WindowLaw window_law(const Scenario& s, const PlanRun& run, bool thrust_modulation);

/// What every cell shares: the loaded vehicle, the initial state, the step, the criteria.
WindowSetup window_setup(const Scenario& s, const WindowSettings& settings);

/// window.json: grid, criteria, per law its plan's ignition and touchdown, landed cells and
/// area; the area ratio oscillatory / plain (null when the plain law lands nowhere).
nlohmann::ordered_json window_json(const Scenario& s, const WindowSettings& settings,
                                   const std::vector<LawWindow>& laws);

}  // namespace unthrottled
