#include "unthrottled/mission/window_run.h"

#include <tuple>
#include <stdexcept>
#include <utility>

#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

std::string law_names(const WindowJob& job) {
  std::string names;
  for (const LawWindow& l : job.laws) names += (names.empty() ? "" : ",") + std::string(l.name);
  return names;
}

}  // namespace

WindowJob window_job(const Scenario& s, const WindowLaws& which, bool verbose) {
  WindowJob job;
  job.settings = window_settings(s);
  job.plain = plain_tvc_scenario(s);
  const Scenario* scenarios[2] = {&s, &job.plain};
  const char* names[2] = {"oscillatory", "plain"};
  for (int i = 0; i < 2; ++i) {
    LawWindow& l = job.laws.emplace_back();
    l.name = names[i];
    l.plan = plan_scenario(*scenarios[i], "", verbose);
    if (!l.plan.solved()) {
      job.unsolved = i;
      return job;
    }
    l.law = window_law(*scenarios[i], l.plan, i == 0);
  }
  if (which.guided || which.oracle || which.oracle_after_ignition)
    job.guided = guided_window_setup(s, job.settings, which.guided);
  for (const auto& [wanted, name, how] :
       {std::tuple{which.guided, "guided", RunLaw::kGuided},
        std::tuple{which.oracle, "oracle", RunLaw::kOracle},
        std::tuple{which.oracle_after_ignition, "oracle_after_ignition",
                   RunLaw::kOracleAfterIgnition}}) {
    if (!wanted) continue;
    LawWindow& l = job.laws.emplace_back();
    l.name = name;
    l.plan = how == RunLaw::kOracle ? job.guided->pre_flight : job.guided->commanded_pre_flight;
    l.law = job.laws[0].law;
    l.guidance = how;
  }
  job.setup = window_setup(s, job.settings);
  return job;
}

parallel::ItemJob window_items(const WindowJob& job) {
  return window_item_job(static_cast<int>(job.laws.size()), job.settings.grid.cells(),
                         job.guided ? law_names(job) : "", [&job](int law, int cell) {
    const LawWindow& l = job.laws[static_cast<std::size_t>(law)];
    if (l.guidance == RunLaw::kOpenLoop)
      return window_cell_record(fly_window_cell(job.setup, l.law, job.settings.grid, cell));
    // The guided law and the after-ignition oracle command the design plan's ignition.
    const GuidedWindowSetup& g = *job.guided;
    const bool commanded = l.guidance != RunLaw::kOracle;
    return window_cell_record(fly_guided_window_cell(commanded ? g.commanded_setup : g.setup,
                                                     commanded ? g.commanded_plan : g.plan, l.guidance,
                                                     job.settings.grid, cell));
  });
}

void collect_window_cells(const parallel::Records& records, WindowJob* job) {
  collect_window_laws(records, job->settings.grid, &job->laws);
}

std::array<double, 4> planar_window_state_columns(const State& x) {
  return {x[state::kPx], x[state::kVx], x[state::kVz], x[state::kTheta]};
}

std::string window_csv(const std::vector<LawWindow>& laws) {
  return window_csv_rows(laws, kPlanarWindowStateColumns, planar_window_state_columns);
}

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
  return window_json(s, w, window_law_figures(laws));
}

}  // namespace unthrottled
