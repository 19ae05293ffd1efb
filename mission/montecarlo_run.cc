#include "unthrottled/mission/montecarlo_run.h"

#include <cmath>
#include <numbers>

#include "unthrottled/guidance/motor_replan.h"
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

}  // namespace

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
  const LqrResult hover = scenario_lqr(s);
  job.setup = scenario_campaign(s, gain_matrix(hover));
  if (oracle && !s.planner) throw InputError("--oracle: " + s.file + " has no planner section");
  const bool after_ignition = oracle == OracleKnowledge::kAfterIgnition;
  if (after_ignition && !s.motor)
    throw InputError("--oracle-after-ignition: " + s.file +
                     " has no motor section (only a solid motor lights after the command)");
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
    r.extra.replans = static_cast<int>(g.replans.size());
    r.extra.failures = g.failures;
    for (const ReplanRecord& p : g.replans) {
      r.extra.iterations.push_back(p.iterations);
      r.extra.solve_ms.push_back(p.solve_ms);
    }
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
  const Dispersions& d = job.setup.dispersions;
  const RunLaw law = job.law;
  const bool planned = static_cast<bool>(s.planner);
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["runs"] = c.runs;
  j["seed"] = seed;
  j["model"] = d.model == DispersedModel::kActuator ? "actuator" : "full";
  j["reference"] = planned ? "planned" : "setpoint";
  j["target_px_m"] = job.setup.target_px;
  j["criteria"] = {{"position_error_max_m", d.touchdown.position_error_max},
                   {"speed_max_m_s", d.touchdown.speed_max},
                   {"tilt_max_deg", d.touchdown.tilt_max * kRadToDeg}};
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
