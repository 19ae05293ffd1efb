#include "unthrottled/mission/spatial_montecarlo_run.h"

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/guidance/spatial_guided_run.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/mission/spatial_guided_fly.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

namespace st = spatial::state;

// tilt_x, tilt_y and roll of the attitude (swing-twist), degrees.
void push_attitude(const spatial::State& x, std::vector<double>* v) {
  const spatial::Error r = spatial::reduced_coordinates(x);
  v->push_back(r[spatial::error::kTiltX] * kRadToDeg);
  v->push_back(r[spatial::error::kTiltY] * kRadToDeg);
  v->push_back(r[spatial::error::kRoll] * kRadToDeg);
}

}  // namespace

const RunColumns& spatial_run_columns() {
  static const RunColumns columns{
      {"thrust_scale", "mass_scale", "inertia_scale", "roll_inertia_scale", "lever_arm_scale",
       "px0", "py0", "pz0", "vx0", "vy0", "vz0", "tilt_x0_deg", "tilt_y0_deg", "roll0_deg",
       "wx0_deg_s", "wy0_deg_s", "wz0_deg_s", "actuator_wn_rad_s", "actuator_damping",
       "misalignment_1_deg", "misalignment_2_deg", "wind_x_n", "wind_y_n", "wind_z_n",
       "roll_torque_n_m", "delay_s", "motor_thrust_scale", "burn_time_stretch", "ignition_delay_s"},
      {"stop_time_s", "px", "py", "pz", "vx", "vy", "vz", "tilt_x_deg", "tilt_y_deg", "roll_deg",
       "position_error_m", "speed_m_s", "tilt_deg", "max_tilt_deg"}};
  return columns;
}

RunRow spatial_run_row(const spatial::RunOutcome& o) {
  const spatial::RunDraw& d = o.draw;
  RunRow row;
  row.run = o.run;
  std::vector<double>& v = row.draws;
  v = {d.thrust_scale, d.mass_scale, d.inertia_scale, d.roll_inertia_scale, d.lever_arm_scale};
  for (int i = 0; i < 6; ++i) v.push_back(d.initial_state[st::kPx + i]);
  push_attitude(d.initial_state, &v);
  for (int i = 0; i < 3; ++i) v.push_back(d.initial_state[st::kWx + i] * kRadToDeg);
  v.insert(v.end(), {d.actuator_natural_frequency, d.actuator_damping,
                     d.misalignment[0] * kRadToDeg, d.misalignment[1] * kRadToDeg,
                     d.wind_force[0], d.wind_force[1], d.wind_force[2], d.roll_torque, d.delay,
                     d.motor.thrust_scale, d.motor.burn_time_stretch, d.motor.ignition_delay});
  row.stop_reason = o.flight.stop_reason;
  const spatial::State& x = o.flight.final_state;
  std::vector<double>& w = row.outcome;
  w.push_back(o.flight.stop_time);
  for (int i = 0; i < 6; ++i) w.push_back(x[st::kPx + i]);
  push_attitude(x, &w);
  w.insert(w.end(), {o.position_error, o.speed, o.tilt * kRadToDeg, o.flight.max_tilt * kRadToDeg});
  row.success = o.success;
  row.position_error = o.position_error;
  row.speed = o.speed;
  row.max_tilt = o.flight.max_tilt;
  return row;
}

SpatialPlanRun spatial_design_plan(const Scenario& s, double speed_max) {
  Scenario d = s;
  d.motor = Motor(scale_thrust(s.motor->curve(), s.guidance->design_thrust_scale), s.motor->ignition_time(),
                  s.motor->scale_inertia());
  SpatialPlanRun run = plan_spatial_scenario(d);
  if (run.solved()) return run;
  run.problem.settings = widened_touchdown_window(run.problem.settings, speed_max);
  run.result = solve_plan(run.problem, spatial::ignition_guess(run.problem));
  return run;
}

spatial::CampaignSetup spatial_tracking_campaign(const Scenario& s, const SpatialPlanRun& plan) {
  spatial::CampaignSetup setup = scenario_spatial_campaign(s);
  setup.integral = nullptr;  // the tracking law follows the plan; integral action regulates
  setup.tracking = spatial_tracking(s, spatial_planned_reference(s, plan));
  // The scenario's motor lit at the planned ignition (a design motor's plan: the nominal
  // motor commanded there); dispersed per run.
  if (s.motor)
    setup.law.motor = std::make_shared<const Motor>(s.motor->with_ignition_time(plan.result.trajectory.ignition_time));
  setup.target = {plan.problem.settings.target_px, plan.problem.settings.target_py};
  return setup;
}

MonteCarloJob spatial_montecarlo_job(const Scenario& s, std::optional<OracleKnowledge> oracle, bool no_guidance) {
  MonteCarloJob job;
  job.spatial = scenario_spatial_campaign(s);
  if (!s.planner) return job;
  // The flights that command their ignition from the guidance section's design motor: the
  // guided ones and the oracle that keeps the commanded ignition (as the planar job).
  const bool guided = !oracle && s.guidance && !no_guidance;
  const bool design = (guided || oracle == OracleKnowledge::kAfterIgnition) && s.motor && s.guidance &&
                      s.guidance->design_thrust_scale != 1.0;
  job.spatial_plan = design ? spatial_design_plan(s, job.spatial->dispersions.touchdown.speed_max)
                            : plan_spatial_scenario(s);
  const SpatialPlanRun& plan = *job.spatial_plan;
  if (!plan.solved()) return job;
  job.spatial = spatial_tracking_campaign(s, plan);
  if (oracle || guided) {
    job.spatial_guidance = spatial_guidance_plan(s, plan);
    job.law = oracle ? oracle_law(*oracle) : RunLaw::kGuided;
  }
  return job;
}

RunRow fly_spatial_montecarlo_row(const MonteCarloJob& job, std::uint64_t seed, int run) {
  const spatial::CampaignSetup& setup = *job.spatial;
  if (job.law == RunLaw::kGuided) {
    const spatial::GuidedRun g = spatial::fly_guided_run(setup, job.spatial_guidance, seed, run);
    RunRow row = spatial_run_row(g.outcome);
    row.extra = replan_extra(g.replans, g.failures);
    return row;
  }
  if (const std::optional<OracleKnowledge> knows = oracle_knowledge(job.law)) {
    const spatial::OracleRun o = spatial::fly_oracle_run(setup, *job.spatial_guidance, seed, run, *knows);
    RunRow row = spatial_run_row(o.outcome);
    row.extra.failures = o.plan_solved ? 0 : 1;
    return row;
  }
  return spatial_run_row(spatial::fly_run(setup, seed, run));
}

}  // namespace unthrottled
