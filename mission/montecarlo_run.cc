#include "unthrottled/mission/montecarlo_run.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/mission/number_text.h"
#include "unthrottled/mission/spatial_montecarlo_run.h"
#include "unthrottled/parallel/record.h"
#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

// The plan a guided solid-motor flight commands its ignition from: the scenario's planned
// for its motor with T(t) scaled by the guidance section's design_thrust_scale; where the
// plan's touchdown vz window leaves a weak design motor no landing, in the widened window
// (motor_replan.h), from the planner's cold guess, as the oracle plans a weak truth motor.
PlanRun design_plan(const Scenario& s, double speed_max) {
  Scenario d = s;
  d.motor = Motor(scale_thrust(s.motor->curve(), s.guidance->design_thrust_scale),
                  s.motor->ignition_time(), s.motor->scale_inertia());
  PlanRun run = plan_scenario(d);
  if (run.solved()) return run;
  run.problem.settings = widened_touchdown_window(run.problem.settings, speed_max);
  run.result = solve_plan(run.problem, ignition_guess(run.problem));
  return run;
}

RunRow run_row(const MonteCarloRun& r) {
  const RunOutcome& o = r.outcome;
  RunRow row;
  row.run = o.run;
  const auto draws = run_draw_values(o.draw);
  const auto outcome = run_outcome_values(o);
  row.draws.assign(draws.begin(), draws.end());
  row.stop_reason = o.flight.stop_reason;
  row.outcome.assign(outcome.begin(), outcome.end());
  row.success = o.success;
  row.position_error = o.position_error;
  row.speed = o.speed;
  row.max_tilt = o.flight.max_tilt;
  row.extra = r.extra;
  return row;
}

// Every bit of a row; the extras only for a guided or oracle law.
std::string run_record(const RunRow& row, RunLaw law) {
  parallel::RecordWriter w;
  w.i64(row.run);
  for (double v : row.draws) w.f64(v);
  w.i64(static_cast<std::int64_t>(row.stop_reason));
  for (double v : row.outcome) w.f64(v);
  w.boolean(row.success).f64(row.position_error).f64(row.speed).f64(row.max_tilt);
  if (law == RunLaw::kOpenLoop) return w.take();
  const RunExtra& e = row.extra;
  w.i64(e.replans).i64(e.failures).i64(static_cast<std::int64_t>(e.iterations.size()));
  for (int it : e.iterations) w.i64(it);
  for (double ms : e.solve_ms) w.f64(ms);
  return w.take();
}

}  // namespace

const RunColumns& run_columns(const MonteCarloJob& job) {
  static const RunColumns planar{
      std::vector<std::string>(std::begin(kRunDrawColumnNames), std::end(kRunDrawColumnNames)),
      std::vector<std::string>(std::begin(kRunOutcomeColumnNames), std::end(kRunOutcomeColumnNames))};
  return job.spatial ? spatial_run_columns() : planar;
}

RunRow fly_montecarlo_row(const MonteCarloJob& job, std::uint64_t seed, int run) {
  if (job.spatial) return fly_spatial_montecarlo_row(job, seed, run);
  return run_row(fly_montecarlo_run(job, seed, run));
}

std::string request_problem(const MonteCarloRequest& r) {
  if (r.runs < 1 || r.runs > 10000000) return "runs: must be in [1, 1e7], got " + std::to_string(r.runs);
  return "";
}

parallel::ItemJob montecarlo_items(const MonteCarloJob& job,
                                   const MonteCarloRequest& request) {
  parallel::ItemJob items;
  items.name = "montecarlo";
  items.items = request.runs;
  items.identity = {{"seed", std::to_string(request.seed)}};
  if (job.law != RunLaw::kOpenLoop) items.identity.emplace_back("law", to_string(job.law));
  const std::uint64_t seed = request.seed;
  items.run = [&job, seed](std::int64_t index) {
    return run_record(fly_montecarlo_row(job, seed, static_cast<int>(index)), job.law);
  };
  return items;
}

RunRow read_run_record(std::string_view record, const MonteCarloJob& job) {
  const RunLaw law = job.law;
  const RunColumns& columns = run_columns(job);
  parallel::RecordReader r(record);
  RunRow row;
  row.run = static_cast<int>(r.i64());
  row.draws.resize(columns.draws.size());
  for (double& v : row.draws) v = r.f64();
  row.stop_reason = static_cast<StopReason>(r.i64());
  row.outcome.resize(columns.outcome.size());
  for (double& v : row.outcome) v = r.f64();
  row.success = r.boolean();
  row.position_error = r.f64();
  row.speed = r.f64();
  row.max_tilt = r.f64();
  if (law == RunLaw::kOpenLoop) return row;
  RunExtra& e = row.extra;
  e.replans = static_cast<int>(r.i64());
  e.failures = static_cast<int>(r.i64());
  const std::int64_t solves = r.i64();
  for (std::int64_t i = 0; i < solves; ++i) e.iterations.push_back(static_cast<int>(r.i64()));
  for (std::int64_t i = 0; i < solves; ++i) e.solve_ms.push_back(r.f64());
  return row;
}

std::string runs_csv_header(const MonteCarloJob& job) {
  const RunLaw law = job.law;
  const RunColumns& columns = run_columns(job);
  std::string h = "run,";
  for (const std::string& name : columns.draws) h += name + ",";
  h += "stop_reason,";
  for (const std::string& name : columns.outcome) h += name + ",";
  h += "success";
  if (law == RunLaw::kGuided) h += ",replans,replan_failures";
  if (oracle_knowledge(law)) h += ",oracle_plan_solved";
  return h + "\n";
}

std::string runs_csv_row(const RunRow& row, RunLaw law) {
  std::string csv = std::to_string(row.run) + ",";
  for (double v : row.draws) csv += number_text(v) + ",";
  csv += std::string(to_string(row.stop_reason)) + ",";
  for (double v : row.outcome) csv += number_text(v) + ",";
  csv += row.success ? "1" : "0";
  if (law == RunLaw::kGuided)
    csv += "," + std::to_string(row.extra.replans) + "," + std::to_string(row.extra.failures);
  if (oracle_knowledge(law)) csv += row.extra.failures == 0 ? ",1" : ",0";
  return csv + "\n";
}

void MonteCarloTotals::add(const RunRow& row, RunLaw law) {
  tally.add(row.stop_reason, row.position_error, row.speed, row.max_tilt, row.success);
  if (law == RunLaw::kOpenLoop) return;
  extra.replans += row.extra.replans;
  extra.failures += row.extra.failures;
  extra.runs_with_failures += row.extra.failures > 0;
  for (int it : row.extra.iterations) extra.iterations.push_back(it);
  for (double ms : row.extra.solve_ms) extra.solve_ms.push_back(ms);
}

nlohmann::ordered_json replans_summary_json(const RunExtra& extra, int applied) {
  const std::vector<double> iterations(extra.iterations.begin(), extra.iterations.end());
  const std::vector<double>& ms = extra.solve_ms;
  nlohmann::ordered_json j;
  j["replans"] = extra.replans;
  j["replan_failures"] = extra.failures;
  j["applied"] = applied;
  j["iterations"] = {{"p50", optional_number(percentile(iterations, 50))},
                     {"p95", optional_number(percentile(iterations, 95))},
                     {"max", optional_number(iterations.empty() ? NAN : *std::max_element(iterations.begin(), iterations.end()))}};
  j["solve_ms"] = {{"p50", optional_number(percentile(ms, 50))},
                   {"p95", optional_number(percentile(ms, 95))},
                   {"p99", optional_number(percentile(ms, 99))}};
  return j;
}

nlohmann::ordered_json replan_timing_json(const ExtraTally& extra) {
  const std::vector<double>& ms = extra.solve_ms;
  nlohmann::ordered_json t;
  t["replans"] = extra.replans;
  t["solve_ms"] = {{"p50", optional_number(percentile(ms, 50.0))},
                   {"p95", optional_number(percentile(ms, 95.0))},
                   {"p99", optional_number(percentile(ms, 99.0))},
                   {"max", optional_number(ms.empty() ? NAN : *std::max_element(ms.begin(), ms.end()))}};
  return t;
}

const char* const kRunDrawColumnNames[kRunDrawColumns] = {
    "thrust_scale", "mass_scale", "inertia_scale", "lever_arm_scale", "px0", "pz0", "vx0", "vz0",
    "theta0_deg", "q0_deg_s", "actuator_wn_rad_s", "actuator_damping", "misalignment_deg",
    "wind_x_n", "wind_z_n", "delay_s", "motor_thrust_scale", "burn_time_stretch",
    "ignition_delay_s"};
const char* const kRunOutcomeColumnNames[kRunOutcomeColumns] = {
    "stop_time_s", "px", "pz", "vx", "vz", "theta_deg", "position_error_m", "speed_m_s",
    "tilt_deg", "max_tilt_deg"};

std::array<double, kRunDrawColumns> run_draw_values(const RunDraw& d) {
  std::array<double, kRunDrawColumns> v{};
  int k = 0;
  v[k++] = d.thrust_scale;
  v[k++] = d.mass_scale;
  v[k++] = d.inertia_scale;
  v[k++] = d.lever_arm_scale;
  for (int i = 0; i < kStateDim; ++i)
    v[k++] = i >= state::kTheta ? d.initial_state[i] * kRadToDeg : d.initial_state[i];
  v[k++] = d.actuator_natural_frequency;
  v[k++] = d.actuator_damping;
  v[k++] = d.misalignment * kRadToDeg;
  v[k++] = d.wind_force[0];
  v[k++] = d.wind_force[1];
  v[k++] = d.delay;
  v[k++] = d.motor.thrust_scale;
  v[k++] = d.motor.burn_time_stretch;
  v[k++] = d.motor.ignition_delay;
  return v;
}

std::array<double, kRunOutcomeColumns> run_outcome_values(const RunOutcome& o) {
  std::array<double, kRunOutcomeColumns> v{};
  const State& x = o.flight.final_state;
  int k = 0;
  v[k++] = o.flight.stop_time;
  for (int i = 0; i < state::kQ; ++i) v[k++] = i == state::kTheta ? x[i] * kRadToDeg : x[i];
  v[k++] = o.position_error;
  v[k++] = o.speed;
  v[k++] = o.tilt * kRadToDeg;
  v[k++] = o.flight.max_tilt * kRadToDeg;
  return v;
}

nlohmann::ordered_json optional_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

MonteCarloJob montecarlo_job(const Scenario& s, std::optional<OracleKnowledge> oracle,
                             bool no_guidance) {
  MonteCarloJob job;
  if (oracle && !s.planner) throw InputError("--oracle: " + s.file + " has no planner section");
  const bool after_ignition = oracle == OracleKnowledge::kAfterIgnition;
  if (after_ignition && !s.motor)
    throw InputError("--oracle-after-ignition: " + s.file +
                     " has no motor section (only a solid motor lights after the command)");
  if (s.spatial) return spatial_montecarlo_job(s, oracle, no_guidance);
  const LqrResult hover = scenario_lqr(s);
  job.setup = scenario_campaign(s, gain_matrix(hover));
  if (!s.planner) return job;
  // The flights that command their ignition from the guidance section's design motor: the
  // guided ones and the oracle that keeps the commanded ignition.
  const bool guided = !oracle && s.guidance && !no_guidance;
  const bool design = (guided || after_ignition) && s.motor && s.guidance &&
                      s.guidance->design_thrust_scale != 1.0;
  job.plan = design ? design_plan(s, job.setup.dispersions.touchdown.speed_max) : plan_scenario(s);
  if (!job.plan->solved()) return job;
  const PlanRun& plan = *job.plan;
  job.setup.tracking = scenario_tracking(s, hover, planned_reference(s, plan));
  if (s.motor) job.setup.law.motor = job.setup.tracking->reference.motor;  // lit at the plan's ignition
  PlanProblem problem = plan.problem;
  if (design) {
    // The law's motor, and the one the estimator and the re-plans scale, is the nominal one,
    // commanded at the design plan's ignition.
    job.setup.law.motor =
        std::make_shared<const Motor>(s.motor->with_ignition_time(plan.result.ignition_time()));
    problem.motor =
        Motor(s.motor->curve(), problem.motor->ignition_time(), problem.motor->scale_inertia());
    problem.settings.touchdown_vz_min = s.planner->touchdown_vz_min;  // the plan's window
  }
  job.setup.target_px = s.planner->target_px;
  if (oracle || guided) {
    Scenario with_guidance = s;
    if (!with_guidance.guidance) with_guidance.guidance.emplace();
    job.guidance = scenario_guidance_plan(with_guidance, hover, problem, plan.result);
    job.law = oracle ? oracle_law(*oracle) : RunLaw::kGuided;
  }
  return job;
}

MonteCarloRun fly_montecarlo_run(const MonteCarloJob& job, std::uint64_t seed, int run) {
  MonteCarloRun r;
  if (job.law == RunLaw::kGuided) {
    const GuidedRun g = fly_guided_run(job.setup, job.guidance, seed, run);
    r.outcome = g.outcome;
    r.extra = replan_extra(g.replans, g.failures);
  } else if (const std::optional<OracleKnowledge> knows = oracle_knowledge(job.law)) {
    const OracleRun oracle = fly_oracle_run(job.setup, *job.guidance, seed, run, *knows);
    r.outcome = oracle.outcome;
    r.extra.failures = oracle.plan_solved ? 0 : 1;
  } else {
    r.outcome = fly_run(job.setup, seed, run);
  }
  return r;
}

nlohmann::ordered_json montecarlo_summary_json(const Scenario& s, const MonteCarloJob& job,
                                               std::uint64_t seed, const CampaignSummary& c,
                                               const ExtraTally& extra) {
  const RunLaw law = job.law;
  const bool planned = static_cast<bool>(s.planner);
  const DispersedModel model = job.spatial ? job.spatial->dispersions.model : job.setup.dispersions.model;
  const TouchdownCriteria& touchdown =
      job.spatial ? job.spatial->dispersions.touchdown : job.setup.dispersions.touchdown;
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["runs"] = c.runs;
  j["seed"] = seed;
  j["model"] = model == DispersedModel::kActuator ? "actuator" : "full";
  j["reference"] = planned ? "planned" : "setpoint";
  if (job.spatial) j["target_m"] = {job.spatial->target[0], job.spatial->target[1]};
  else j["target_px_m"] = job.setup.target_px;
  j["criteria"] = {{"position_error_max_m", touchdown.position_error_max},
                   {"speed_max_m_s", touchdown.speed_max},
                   {"tilt_max_deg", touchdown.tilt_max * kRadToDeg}};
  j["success_rate"] = c.success_rate;
  j["successes"] = c.successes;
  j["touchdowns"] = c.touchdowns;
  j["diverged"] = c.diverged;
  j["no_touchdown"] = c.runs - c.touchdowns - c.diverged;
  const char* names[3] = {"p50", "p95", "p99"};
  const double levels[3] = {50.0, 95.0, 99.0};
  nlohmann::ordered_json pos, speed;
  for (int i = 0; i < 3; ++i) {
    pos[names[i]] = optional_number(c.position_error_p[i]);
    speed[names[i]] = optional_number(c.speed_p[i]);
  }
  j["touchdown_position_error_m"] = pos;
  j["touchdown_speed_m_s"] = speed;
  j["max_tilt_deg"] = c.max_tilt * kRadToDeg;
  j["max_tilt_p99_deg"] = optional_number(c.max_tilt_p99 * kRadToDeg);
  if (law != RunLaw::kOpenLoop) j["law"] = to_string(law);
  if (law == RunLaw::kGuided) {
    const GuidanceSettings& g = *s.guidance;
    nlohmann::ordered_json gj;
    gj["rate_hz"] = g.rate_hz;
    gj["latency_s"] = g.latency;
    gj["segments"] = g.segments;
    gj["replans"] = extra.replans;
    gj["replan_failures"] = extra.failures;
    gj["runs_with_failures"] = extra.runs_with_failures;
    nlohmann::ordered_json it;
    for (int i = 0; i < 3; ++i) it[names[i]] = optional_number(percentile(extra.iterations, levels[i]));
    gj["iterations"] = it;
    j["guidance"] = gj;
  }
  if (oracle_knowledge(law)) {
    j["oracle_plans_failed"] = extra.failures;
  }
  return j;
}

}  // namespace unthrottled
