#include "unthrottled/mission/window_run.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {

WindowSettings window_settings(const Scenario& s) {
  if (!s.motor)
    throw InputError(s.file + ": window needs a motor section: it maps ignition-time and thrust "
                              "errors of a solid motor");
  return s.window ? *s.window : WindowSettings{};
}

Scenario plain_tvc_scenario(const Scenario& s) {
  Scenario plain = s;
  if (plain.planner) plain.planner->thrust_modulation = false;  // else plan_scenario refuses it
  return plain;
}

WindowLaw window_law(const Scenario& s, const PlanRun& run, bool thrust_modulation) {
  const LqrResult hover = scenario_lqr(s);
  WindowLaw w;
  w.tracking = scenario_tracking(s, hover, planned_reference(s, run));
  w.law = scenario_law(s, gain_matrix(hover));
  w.law.motor = w.tracking->reference.motor;
  w.law.thrust_modulation = thrust_modulation;
  return w;
}

WindowSetup window_setup(const Scenario& s, const WindowSettings& settings) {
  WindowSetup setup;
  setup.vehicle = s.vehicle;
  setup.initial_state = s.initial_state;
  setup.options.step = s.step;
  setup.options.t_max = s.t_max;
  setup.criteria = settings.criteria;
  setup.target_px = s.planner->target_px;
  return setup;
}

GuidedWindowSetup guided_window_setup(const Scenario& s, const WindowSettings& settings,
                                      bool guided) {
  if (guided && !s.guidance)
    throw InputError(s.file + ": window --guided needs a guidance section (the in-flight "
                              "re-planning the guided law flies)");
  // The oracle's job builds the guidance plan with the section's settings, or its defaults.
  MonteCarloJob job = montecarlo_job(s, OracleKnowledge::kBeforeFlight, false);
  if (!job.ready()) throw std::logic_error("guided window: the pre-flight plan did not solve");
  GuidedWindowSetup out;
  out.setup = window_campaign_setup(job.setup, settings.criteria);
  out.plan = job.guidance;
  out.pre_flight = std::move(*job.plan);
  if (s.guidance && s.guidance->design_thrust_scale != 1.0) {
    MonteCarloJob commanded = montecarlo_job(s, OracleKnowledge::kAfterIgnition, false);
    if (!commanded.ready()) throw std::logic_error("guided window: the design plan did not solve");
    out.commanded_setup = window_campaign_setup(commanded.setup, settings.criteria);
    out.commanded_plan = commanded.guidance;
    out.commanded_pre_flight = std::move(*commanded.plan);
  } else {
    out.commanded_setup = out.setup;
    out.commanded_plan = out.plan;
    out.commanded_pre_flight = out.pre_flight;
  }
  return out;
}

nlohmann::ordered_json window_json(const Scenario& s, const WindowSettings& w,
                                   const std::vector<LawWindow>& laws) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["motor"] = s.motor->curve().name;
  const WindowGrid& g = w.grid;
  j["grid"] = {{"ignition_error_s", {g.ignition_error_min, g.ignition_error_max}},
               {"ignition_points", g.ignition_points},
               {"thrust_scale", {g.thrust_scale_min, g.thrust_scale_max}},
               {"thrust_points", g.thrust_points},
               {"cell_area_s", g.cell_area()}};
  j["touchdown"] = {{"position_error_max_m", w.criteria.position_error_max},
                    {"speed_max_m_s", w.criteria.speed_max},
                    {"tilt_max_deg", w.criteria.tilt_max * kRadToDeg}};
  for (const LawWindow& l : laws) {
    const PlannedTrajectory& p = l.plan.result.trajectory;
    j["laws"][l.name] = {{"plan_ignition_time_s", p.ignition_time},
                         {"plan_touchdown_time_s", p.t.back()},
                         {"plan_objective", l.plan.result.objective},
                         {"landed_cells", l.area.landed},
                         {"cells", g.cells()},
                         {"area_s", l.area.area}};
  }
  const double plain = laws[1].area.area, osc = laws[0].area.area;
  if (plain > 0.0) j["area_ratio"] = osc / plain;
  else j["area_ratio"] = nullptr;  // the plain law lands nowhere on the grid
  const LawWindow* guided = nullptr;
  const LawWindow* oracle = nullptr;
  const LawWindow* after_ignition = nullptr;
  for (const LawWindow& l : laws) {
    if (l.guidance == RunLaw::kGuided) guided = &l;
    if (l.guidance == RunLaw::kOracle) oracle = &l;
    if (l.guidance == RunLaw::kOracleAfterIgnition) after_ignition = &l;
  }
  auto ratio = [](int a, int b) {
    return b > 0 ? nlohmann::ordered_json(static_cast<double>(a) / b) : nlohmann::ordered_json(nullptr);
  };
  if (guided) {
    j["guided_cells_ratio"]["oscillatory"] = ratio(guided->area.landed, laws[0].area.landed);
    if (oracle) j["guided_cells_ratio"]["oracle"] = ratio(guided->area.landed, oracle->area.landed);
    if (after_ignition)
      j["guided_cells_ratio"]["oracle_after_ignition"] =
          ratio(guided->area.landed, after_ignition->area.landed);
  }
  return j;
}

}  // namespace unthrottled
