#include "unthrottled/guidance/guided_run.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/guidance/planned_reference.h"
#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/planner.h"

namespace unthrottled {

GuidedRun fly_guided_run(const CampaignSetup& setup, std::shared_ptr<const GuidancePlan> plan,
                         std::uint64_t seed, int run, std::vector<DispersedSample>* trace) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  InFlightGuidance guidance(std::move(plan), setup.law, setup.options.step,
                            setup.dispersions.touchdown.speed_max);
  GuidedRun out;
  out.outcome = fly_drawn(setup, run, draw, &random, &guidance, trace);
  out.replans = guidance.replans();
  out.failures = guidance.failures();
  if (guidance.ignition() && guidance.ignition()->fitted()) {
    out.ignition_time = guidance.ignition()->ignition_time();
    out.ignition_thrust_scale = guidance.ignition()->thrust_scale();
  }
  return out;
}

Vehicle truth_vehicle(const CampaignSetup& setup, const RunDraw& draw) {
  Vehicle v = setup.vehicle;
  v.thrust *= draw.thrust_scale;
  v.mass *= draw.mass_scale;
  v.inertia *= draw.inertia_scale;
  v.lever_arm *= draw.lever_arm_scale;
  v.force_x = draw.wind_force[0];
  v.force_z = draw.wind_force[1];
  return v;
}

OracleRun fly_oracle_run(const CampaignSetup& setup, const GuidancePlan& plan, std::uint64_t seed,
                         int run, OracleKnowledge knows) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  return fly_oracle_drawn(setup, plan, run, draw, &random, knows);
}

const char* to_string(RunLaw law) {
  switch (law) {
    case RunLaw::kOpenLoop: return "open_loop";
    case RunLaw::kGuided: return "guided";
    case RunLaw::kOracle: return "oracle";
    case RunLaw::kOracleAfterIgnition: return "oracle_after_ignition";
  }
  return "?";
}

std::optional<OracleKnowledge> oracle_knowledge(RunLaw law) {
  if (law == RunLaw::kOracle) return OracleKnowledge::kBeforeFlight;
  if (law == RunLaw::kOracleAfterIgnition) return OracleKnowledge::kAfterIgnition;
  return std::nullopt;
}

RunLaw oracle_law(OracleKnowledge knows) {
  return knows == OracleKnowledge::kBeforeFlight ? RunLaw::kOracle : RunLaw::kOracleAfterIgnition;
}

State coast_state(const State& x, double dt, const Vehicle& vehicle) {
  State out = ballistic_state(x, dt, vehicle.gravity);
  const double ax = vehicle.force_x / vehicle.mass, az = vehicle.force_z / vehicle.mass;
  out[state::kPx] += 0.5 * ax * dt * dt;
  out[state::kPz] += 0.5 * az * dt * dt;
  out[state::kVx] += ax * dt;
  out[state::kVz] += az * dt;
  return out;
}

OracleRun fly_oracle_drawn(const CampaignSetup& setup, const GuidancePlan& plan, int run,
                           const RunDraw& draw, RunRandom* random, OracleKnowledge knows) {
  if (static_cast<bool>(plan.problem.motor) != static_cast<bool>(setup.law.motor))
    throw std::invalid_argument("oracle: the plan and the law disagree on the motor");
  const bool after_ignition = knows == OracleKnowledge::kAfterIgnition;
  if (after_ignition && !plan.problem.motor)
    throw std::invalid_argument("oracle after ignition: the plan has no motor");
  PlanProblem problem = plan.problem;
  problem.vehicle = truth_vehicle(setup, draw);
  problem.initial_state = draw.initial_state;
  if (problem.motor) {
    // The truth curve (scaled and stretched as drawn); the planner chooses when it lights.
    // The vehicle's thrust is only the motor problem's reference for defaults: nominal.
    problem.vehicle.thrust = plan.problem.vehicle.thrust;
    problem.motor = Motor(disperse(plan.problem.motor->curve(), draw.motor), 0.0,
                          plan.problem.motor->scale_inertia());
  }
  double ignition_time = plan.initial.trajectory.ignition_time;
  if (after_ignition) {
    // Lit the drawn delay after the command. The planner's coast is ballistic (no force):
    // its initial state is the true state at t_a coasted back that way, so that its coast
    // ends in the true state at ignition, wind included.
    ignition_time = setup.law.motor->ignition_time() + draw.motor.ignition_delay;
    problem.settings.ignition_time_min = problem.settings.ignition_time_max = ignition_time;
    problem.initial_state =
        ballistic_state(coast_state(draw.initial_state, ignition_time, problem.vehicle),
                        -ignition_time, problem.vehicle.gravity);
  }
  // Warm start from the nominal solution (a nearby problem): its iterate with the truth
  // initial state (with a motor the first point is the coast's end at the guessed
  // ignition), and its multipliers.
  GuessTrajectory guess;
  guess.t = plan.initial.trajectory.t;
  guess.x = plan.initial.trajectory.x;
  guess.u = plan.initial.trajectory.u;
  guess.ignition_time = ignition_time;
  const State first = problem.motor ? ballistic_state(problem.initial_state, guess.ignition_time,
                                                      problem.vehicle.gravity)
                                    : problem.initial_state;
  if (!guess.x.empty()) guess.x.front() = first;
  if (plan.initial.z.size() > kStateDim) {
    guess.z = plan.initial.z;
    guess.z.head<kStateDim>() = first;
    if (after_ignition) guess.z[guess.z.size() - 1] = ignition_time;  // the iterate's last entry
    guess.z_lower = plan.initial.z_lower;
    guess.z_upper = plan.initial.z_upper;
    guess.lambda = plan.initial.lambda;
  }
  PlanResult result = solve_plan(problem, guess);
  if (result.status != PlanStatus::kSolved && problem.motor) {
    // A weak motor cannot be throttled up: where the plan's touchdown vz window leaves it
    // no landing, the widened window (motor_replan.h), from the planner's own cold guess
    // for a motor problem (the window's solutions differ from the nominal one).
    const double speed_max = setup.dispersions.touchdown.speed_max;
    problem.settings = widened_touchdown_window(problem.settings, speed_max);
    result = solve_plan(problem, ignition_guess(problem));
    if (result.status != PlanStatus::kSolved) {
      // The guided law's last fallback too: any touchdown the criteria accept, 2 % of
      // their speed bound left for tracking.
      problem.settings = last_resort_touchdown_window(problem.settings, speed_max);
      result = solve_plan(problem, ignition_guess(problem));
    }
  }
  OracleRun out;
  out.plan_status = result.status;
  out.plan_solved = result.status == PlanStatus::kSolved;
  if (out.plan_solved) out.ignition_time = result.trajectory.ignition_time;
  CampaignSetup own = setup;
  RunDraw flown = draw;
  if (out.plan_solved) {
    // The reference, its gains (make_tracking designs them for the reference's vehicle)
    // and the law's thrust, dT_min, mass and motor are the truth vehicle's.
    std::shared_ptr<const Motor> motor;
    if (problem.motor) {
      // Commanded at the plan's ignition minus the drawn delay (after ignition: at the
      // pre-flight plan's), the motor lights where the plan says: law and plant share the
      // truth motor lit there, so the flight draws no motor error on top.
      motor = std::make_shared<const Motor>(
          problem.motor->with_ignition_time(result.trajectory.ignition_time));
      flown.motor = MotorDispersion{};
    }
    own.tracking = plan.make_tracking(planned_reference(
        result.trajectory, problem.settings.samples_per_segment, problem.vehicle, motor));
    own.law.motor = motor;
    own.law.vehicle.thrust = problem.vehicle.thrust;
    own.law.vehicle.mass = problem.vehicle.mass;
    own.law.vehicle.inertia = problem.vehicle.inertia;
    own.law.vehicle.lever_arm = problem.vehicle.lever_arm;
    own.law.thrust_increment_min = std::nan("");
    own.law.thrust_increment_min = law_thrust_increment_min(own.law);
  }
  out.outcome = fly_drawn(own, run, flown, random);
  out.outcome.draw = draw;
  return out;
}

}  // namespace unthrottled
