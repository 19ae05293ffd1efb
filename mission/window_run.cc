#include "unthrottled/mission/window_run.h"

#include <cmath>
#include <sstream>
#include <tuple>
#include <stdexcept>
#include <utility>

#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/mission/number_text.h"
#include "unthrottled/parallel/record.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

// A cell's outcome as a record (every bit of the doubles), and back.
std::string cell_record(const WindowCell& c) {
  parallel::RecordWriter w;
  w.i64(static_cast<std::int64_t>(c.stop_reason)).f64(c.stop_time);
  for (int i = 0; i < kStateDim; ++i) w.f64(c.final_state[i]);
  w.f64(c.position_error).f64(c.speed).f64(c.tilt).boolean(c.landed);
  return w.take();
}

WindowCell read_cell(std::string_view record, const WindowGrid& grid, int cell) {
  parallel::RecordReader r(record);
  WindowCell c;
  c.cell = cell;
  c.ignition_error = grid.ignition_error(cell);
  c.thrust_scale = grid.thrust_scale(cell);
  c.stop_reason = static_cast<StopReason>(r.i64());
  c.stop_time = r.f64();
  for (int i = 0; i < kStateDim; ++i) c.final_state[i] = r.f64();
  c.position_error = r.f64();
  c.speed = r.f64();
  c.tilt = r.f64();
  c.landed = r.boolean();
  return c;
}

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
  const int cells = job.settings.grid.cells();
  parallel::ItemJob items;
  items.name = "window";
  items.items = static_cast<std::int64_t>(job.laws.size()) * cells;
  if (job.guided) items.identity.emplace_back("laws", law_names(job));
  items.run = [&job, cells](std::int64_t item) {
    const LawWindow& l = job.laws[static_cast<std::size_t>(item / cells)];
    const int cell = static_cast<int>(item % cells);
    if (l.guidance == RunLaw::kOpenLoop)
      return cell_record(fly_window_cell(job.setup, l.law, job.settings.grid, cell));
    // The guided law and the after-ignition oracle command the design plan's ignition.
    const GuidedWindowSetup& g = *job.guided;
    const bool commanded = l.guidance != RunLaw::kOracle;
    return cell_record(fly_guided_window_cell(commanded ? g.commanded_setup : g.setup,
                                              commanded ? g.commanded_plan : g.plan, l.guidance,
                                              job.settings.grid, cell));
  };
  return items;
}

void collect_window_cells(const parallel::Records& records, WindowJob* job) {
  const WindowGrid& grid = job->settings.grid;
  const int cells = grid.cells();
  for (LawWindow& l : job->laws) {
    l.cells.clear();
    l.cells.reserve(cells);
  }
  records.for_each([&](std::int64_t item, std::string_view record) {
    const int law = static_cast<int>(item / cells), cell = static_cast<int>(item % cells);
    job->laws[law].cells.push_back(read_cell(record, grid, cell));
  });
  for (LawWindow& l : job->laws) l.area = window_area(grid, l.cells);
}

std::string window_csv(const std::vector<LawWindow>& laws) {
  std::ostringstream out;
  out << "law,ignition_error_s,thrust_scale,landed,stop,t_stop,px,vx,vz,theta,position_error,"
         "speed,tilt\n";
  for (const LawWindow& l : laws)
    for (const WindowCell& c : l.cells) {
      const State& x = c.final_state;
      out << l.name << ',' << number_text(c.ignition_error) << ',' << number_text(c.thrust_scale)
          << ',' << (c.landed ? 1 : 0) << ',' << to_string(c.stop_reason) << ','
          << number_text(c.stop_time) << ',' << number_text(x[state::kPx]) << ','
          << number_text(x[state::kVx]) << ',' << number_text(x[state::kVz]) << ','
          << number_text(x[state::kTheta]) << ',' << number_text(c.position_error) << ','
          << number_text(c.speed) << ',' << number_text(c.tilt) << '\n';
    }
  return out.str();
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
