#include "unthrottled/mission/spatial_guided_fly.h"

#include <cmath>
#include <filesystem>

#include "unthrottled/campaign/random.h"
#include "unthrottled/guidance/spatial_guided_run.h"
#include "unthrottled/mission/number_text.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/mission/spatial_montecarlo_run.h"
#include "unthrottled/parallel/atomic_file.h"
#include "unthrottled/sim/units.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {

std::shared_ptr<const spatial::GuidancePlan> spatial_guidance_plan(const Scenario& s, const SpatialPlanRun& run) {
  if (!run.solved()) throw InputError(s.file + ": guidance: the pre-flight spatial plan did not solve");
  auto plan = std::make_shared<spatial::GuidancePlan>();
  plan->settings = s.guidance.value_or(GuidanceSettings{});
  plan->problem = run.problem;
  plan->initial = run.result;
  if (s.motor) {
    // A design motor's plan (spatial_design_plan): the estimator and the re-plans scale the
    // nominal motor, in the scenario's touchdown window.
    plan->problem.motor = Motor(s.motor->curve(), run.problem.motor->ignition_time(), s.motor->scale_inertia());
    plan->problem.settings.touchdown_vz_min = s.planner->touchdown_vz_min;
  }
  // The hover LQR and the scenario are copied into the closure: one CARE solve per flight.
  plan->make_tracking = [s](spatial::ReferenceTrajectory reference) {
    return spatial_tracking(s, std::move(reference));
  };
  return plan;
}

spatial::DispersedClosedLoop spatial_guided_loop(const Scenario& s, const spatial::GuidancePlan& plan,
                                                 const spatial::Vehicle& truth,
                                                 std::shared_ptr<const spatial::Tracking> initial) {
  const spatial::FlightSetup setup = scenario_spatial_flight(s, PlantModel::kFull);
  spatial::DispersedClosedLoop loop;
  loop.plant = truth;
  loop.law = setup.law;
  loop.reference = setup.reference;
  loop.tracking = initial ? std::move(initial) : spatial::initial_tracking(plan);
  // With a motor: law and (nominal) plant lit at the plan's ignition.
  loop.law.motor = spatial::planned_motor(plan.problem, plan.initial.trajectory);
  loop.plant_motor = loop.law.motor;
  loop.control_period = setup.options.step;
  return loop;
}

SpatialGuidedFlight fly_spatial_guided(const Scenario& s, std::shared_ptr<const spatial::GuidancePlan> plan,
                                       const spatial::Vehicle& truth, bool guided,
                                       std::optional<double> touchdown_speed_max,
                                       std::shared_ptr<const spatial::Tracking> initial) {
  const spatial::FlightSetup setup = scenario_spatial_flight(s, PlantModel::kFull);
  const spatial::DispersedClosedLoop loop = spatial_guided_loop(s, *plan, truth, std::move(initial));
  RunRandom random(0, 0);  // no sensor noise: nothing is drawn
  SpatialGuidedFlight out;
  std::optional<spatial::InFlightGuidance> guidance;
  if (guided) guidance.emplace(plan, loop.law, setup.options.step, touchdown_speed_max);
  out.flight = spatial::fly_dispersed(loop, setup.initial_state, setup.options, spatial::SensorNoise{}, 0, &random,
                                      guidance ? &*guidance : nullptr);
  if (guidance) {
    out.replans = guidance->replans();
    out.estimate = guidance->estimate();
  }
  namespace st = spatial::state;
  const PlannerSettings& ps = plan->problem.settings;
  out.position_error = std::hypot(out.flight.final_state[st::kPx] - ps.target_px,
                                  out.flight.final_state[st::kPy] - ps.target_py);
  out.speed = out.flight.final_state.segment<3>(st::kVx).norm();
  return out;
}

nlohmann::ordered_json spatial_guided_json(const Scenario& s, const SpatialPlanRun& run,
                                           std::shared_ptr<const spatial::Tracking> initial) {
  std::optional<double> speed_max;
  if (s.dispersions) speed_max = s.dispersions->touchdown.speed_max;
  const SpatialGuidedFlight g =
      fly_spatial_guided(s, spatial_guidance_plan(s, run), s.spatial->vehicle, true, speed_max, std::move(initial));
  nlohmann::ordered_json j;
  j["truth"] = "nominal";
  j["stop_reason"] = to_string(g.flight.stop_reason);
  j["stop_time_s"] = g.flight.stop_time;
  j["touchdown_position_error_m"] = g.position_error;
  j["touchdown_speed_mps"] = g.speed;
  nlohmann::ordered_json replans = nlohmann::ordered_json::array();
  for (const spatial::ReplanRecord& r : g.replans)
    replans.push_back({{"t", r.t}, {"status", to_string(r.status)}, {"applied", r.applied},
                       {"warm_iterate", r.warm_iterate}, {"widened", r.widened},
                       {"iterations", r.iterations}, {"horizon_s", r.horizon}});
  j["replans"] = replans;
  j["estimate"] = {{"thrust_scale", g.estimate.thrust_scale},
                   {"force_n", {g.estimate.force[0], g.estimate.force[1], g.estimate.force[2]}}};
  return j;
}

std::string spatial_replans_csv(const std::vector<spatial::ReplanRecord>& replans) {
  std::string out =
      "t,t_active,status,applied,warm_iterate,widened,iterations,solve_ms,horizon_s,touchdown_time_s,"
      "thrust_scale,thrust_scale_sigma,force_x_n,force_y_n,force_z_n\n";
  for (const spatial::ReplanRecord& r : replans) {
    out += number_text(r.t) + "," + number_text(r.t_active) + "," + to_string(r.status) + "," +
           (r.applied ? "1" : "0") + "," + (r.warm_iterate ? "1" : "0") + "," + (r.widened ? "1" : "0") + "," +
           std::to_string(r.iterations) + "," + number_text(r.solve_ms) + "," + number_text(r.horizon) + "," +
           number_text(r.touchdown_time) + "," + number_text(r.estimate.thrust_scale) + "," +
           number_text(r.estimate.thrust_scale_sigma);
    for (int i = 0; i < 3; ++i) out += "," + number_text(r.estimate.force[i]);
    out += "\n";
  }
  return out;
}

std::string spatial_dispersed_trajectory_csv(const std::vector<spatial::DispersedSample>& trace,
                                             const spatial::DispersedClosedLoop& loop) {
  std::string out = "t";
  for (const char* name : spatial::kStateNames) out += std::string(",") + name;
  out += ",delta_bar_1,delta_bar_2,A,delta_1,delta_2,roll_torque\n";
  for (const spatial::DispersedSample& d : trace) {
    out += number_text(d.t);
    for (int k = 0; k < spatial::kStateDim; ++k) out += "," + number_text(d.x[k]);
    const spatial::Gimbal delta = loop.commanded_gimbal(spatial::oscillation_phase(loop.law, d.t), d.command);
    for (double v : {d.command.delta_bar[0], d.command.delta_bar[1], d.command.amplitude, delta[0], delta[1],
                     d.command.roll_torque})
      out += "," + number_text(v);
    out += "\n";
  }
  return out;
}

namespace {

nlohmann::ordered_json outcome_json(const spatial::RunOutcome& o) {
  return {{"stop_reason", to_string(o.flight.stop_reason)}, {"stop_time_s", o.flight.stop_time},
          {"position_error_m", o.position_error}, {"speed_m_s", o.speed},
          {"tilt_deg", o.tilt * kRadToDeg}, {"success", o.success}};
}

SpatialTrajectory traced(const std::vector<spatial::DispersedSample>& trace, const spatial::DispersedFlight& flight,
                         const spatial::DispersedClosedLoop& loop) {
  SpatialTrajectory out;
  for (const spatial::DispersedSample& d : trace) {
    out.t.push_back(d.t);
    out.x.push_back(d.x);
    out.gimbal.push_back(loop.commanded_gimbal(spatial::oscillation_phase(loop.law, d.t), d.command).norm());
  }
  out.touched_down = flight.stop_reason == StopReason::kTouchdown;
  return out;
}

}  // namespace

nlohmann::ordered_json fly_spatial_dispersed_guided(const Scenario& s, const SpatialPlanRun& plan, int run,
                                                    std::uint64_t seed, const std::string& dir) {
  const spatial::CampaignSetup setup = spatial_tracking_campaign(s, plan);
  spatial::CampaignSetup guided_setup = setup;
  std::shared_ptr<const spatial::GuidancePlan> guidance = spatial_guidance_plan(s, plan);
  if (s.motor && s.guidance->design_thrust_scale != 1.0) {
    // The guided flight commands the ignition of the design motor's plan (the campaign's
    // job plans it so); the open-loop one flies `plan`.
    const MonteCarloJob job = spatial_montecarlo_job(s, std::nullopt, false);
    if (!job.spatial_plan || !job.spatial_plan->solved())
      throw InputError(s.file + ": guidance: the design motor's plan did not solve");
    guided_setup = *job.spatial;
    guidance = job.spatial_guidance;
  }
  std::vector<spatial::DispersedSample> guided_trace, open_trace;
  const spatial::GuidedRun guided = spatial::fly_guided_run(guided_setup, guidance, seed, run, &guided_trace);
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const spatial::RunDraw draw = spatial::draw_run(setup, &random);
  const spatial::RunOutcome open = spatial::fly_drawn(setup, run, draw, &random, nullptr, &open_trace);
  const spatial::DispersedClosedLoop loop = spatial::dispersed_loop(setup, draw);
  std::filesystem::create_directories(dir);
  parallel::write_file_atomic(dir + "/trajectory.csv", spatial_dispersed_trajectory_csv(guided_trace, loop));
  parallel::write_file_atomic(dir + "/open_loop_trajectory.csv", spatial_dispersed_trajectory_csv(open_trace, loop));
  parallel::write_file_atomic(dir + "/replans.csv", spatial_replans_csv(guided.replans));
  int applied = 0;
  for (const spatial::ReplanRecord& r : guided.replans) applied += r.applied;
  const SpatialPlannedSamples planned = spatial_planned_samples(plan);
  nlohmann::ordered_json j;
  j["truth"] = "dispersed";
  j["run"] = run;
  j["seed"] = seed;
  j["guided"] = outcome_json(guided.outcome);
  j["open_loop"] = outcome_json(open);
  j["replans"] = replans_summary_json(replan_extra(guided.replans, guided.failures), applied);
  if (s.motor)
    j["ignition"] = {{"planned_s", guided_setup.law.motor->ignition_time()},
                     {"estimated_s", guided.ignition_time ? nlohmann::ordered_json(*guided.ignition_time) : nullptr},
                     {"thrust_scale",
                      guided.ignition_thrust_scale ? nlohmann::ordered_json(*guided.ignition_thrust_scale) : nullptr}};
  j["compare"] = spatial_comparison_json(compare_spatial(SpatialTrajectory{planned.t, planned.x, {}, true},
                                                         traced(guided_trace, guided.outcome.flight, loop)));
  return j;
}

}  // namespace unthrottled
