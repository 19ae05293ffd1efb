#include "unthrottled/guidance/spatial_guided_run.h"

#include <stdexcept>

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/sim/simulate.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {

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

OracleRun fly_oracle_run(const CampaignSetup& setup, const GuidancePlan& plan, std::uint64_t seed, int run,
                         OracleKnowledge knows) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  return fly_oracle_drawn(setup, plan, run, draw, &random, knows);
}

State coast_flight(const State& x, double duration, const Vehicle& vehicle, double step) {
  struct Coast {
    using Vector = State;
    const Vehicle& vehicle;
    State derivative(double, const State& x) const {
      return rigid_body_dynamics<double, double>(x, 0.0, Eigen::Vector3d::UnitZ(), 0.0, vehicle,
                                                 constant_propulsion(vehicle));
    }
  };
  if (!(duration > 0.0)) return x;
  SimulationOptions o;
  o.step = step;
  o.t_max = duration;
  o.stop_at_touchdown = false;
  o.keep_trajectory = false;
  return simulate(Coast{vehicle}, 0.0, x, o).final_state;
}

PlannedTrajectory lit_later(PlannedTrajectory plan, double ignition_time, const Eigen::Vector3d& coast_acceleration) {
  for (double& t : plan.t) t += ignition_time;
  plan.tf += ignition_time;
  plan.ignition_time += ignition_time;
  plan.coast_acceleration = coast_acceleration;
  return plan;
}

namespace {

// The nominal plan's iterate as the guess of a problem from `first` (the state at the
// start of the powered phase), its roll taken near the nominal plan's first one, and its
// multipliers; with a motor its ignition entry (the last) set to `ignition_time`.
GuessTrajectory nominal_guess(const GuidancePlan& plan, const State& first, double ignition_time) {
  GuessTrajectory guess = warm_start_guess(plan.initial);
  if (!guess.x.empty()) guess.x.front() = first;
  if (plan.problem.motor) guess.ignition_time = ignition_time;
  if (guess.z.size() > kPlanStateDim) {
    const double roll_near = plan.initial.trajectory.plan_x.front()[plan_state::kRoll];
    guess.z.head<kPlanStateDim>() = plan_state_of(first, roll_near);
    if (plan.problem.motor) guess.z[guess.z.size() - 1] = ignition_time;
  }
  return guess;
}

// The truth problem solved from `guess`; where the plan's touchdown vz window leaves the
// truth no landing (a thrust deficit cannot be throttled up), the widened window, then the
// last resort (the guided re-plans' fallbacks), from `fallback_guess` (with a motor the
// planner's ignition guess, as the planar oracle: the window's solutions differ from the
// nominal one).
PlanResult solve_with_windows(PlanProblem* problem, const GuessTrajectory& guess,
                              const GuessTrajectory& fallback_guess, double speed_max) {
  PlanResult result = solve_plan(*problem, guess);
  if (result.status == PlanStatus::kSolved) return result;
  problem->settings = widened_touchdown_window(problem->settings, speed_max);
  result = solve_plan(*problem, fallback_guess);
  if (result.status == PlanStatus::kSolved) return result;
  problem->settings = last_resort_touchdown_window(problem->settings, speed_max);
  return solve_plan(*problem, fallback_guess);
}

// A solid motor's truth plan: the powered phase from the true state at its ignition (the
// coast flown from the drawn initial state), the ignition fixed there. The ignition is the
// drawn one after the commanded (after ignition), or the one the planner chooses on the
// coast it models (before the flight): exact where the drawn body rates lie along a
// principal axis (the plan is then the truth plan itself), else with their horizontal part
// dropped for the choice (spatial_motor_phase.h; about 1 deg/s of the default dispersions).
struct MotorTruthPlan {
  PlanProblem problem;  ///< the powered phase, ignition at its t = 0
  PlanResult result;    ///< in flight time, lit at `ignition_time`, with the coast before it
  double ignition_time = 0.0;
};

MotorTruthPlan motor_truth_plan(const CampaignSetup& setup, const GuidancePlan& plan, const RunDraw& draw,
                                OracleKnowledge knows) {
  const double speed_max = setup.dispersions.touchdown.speed_max;
  PlanProblem problem = plan.problem;
  problem.vehicle = truth_vehicle(setup, draw);
  problem.vehicle.thrust = plan.problem.vehicle.thrust;  // a motor problem's default reference only
  problem.motor = Motor(disperse(plan.problem.motor->curve(), draw.motor), 0.0, plan.problem.motor->scale_inertia());
  problem.initial_state = draw.initial_state;
  const Eigen::Vector3d a = coast_acceleration(problem.vehicle);
  MotorTruthPlan out;
  if (knows == OracleKnowledge::kBeforeFlight) {
    PlanProblem chooser = problem;
    const bool exact = coast_problem(chooser).empty();
    if (!exact) chooser.initial_state.segment<2>(state::kWx).setZero();
    const double nominal_ignition = plan.initial.trajectory.ignition_time;
    const GuessTrajectory guess =
        nominal_guess(plan, coast_state(chooser.initial_state, nominal_ignition, a), nominal_ignition);
    PlanResult chosen = solve_with_windows(&chooser, guess, ignition_guess(chooser), speed_max);
    out.ignition_time = chosen.status == PlanStatus::kSolved ? chosen.trajectory.ignition_time : nominal_ignition;
    if (exact) {
      out.problem = chooser;
      out.result = std::move(chosen);
      return out;
    }
    problem.settings = chooser.settings;  // the window the choice needed
  } else {
    out.ignition_time = setup.law.motor->ignition_time() + draw.motor.ignition_delay;
  }
  problem.initial_state = coast_flight(draw.initial_state, out.ignition_time, problem.vehicle, setup.options.step);
  problem.settings.ignition_time_min = problem.settings.ignition_time_max = 0.0;
  const GuessTrajectory guess = nominal_guess(plan, problem.initial_state, 0.0);
  PlanResult result = solve_with_windows(&problem, guess, ignition_guess(problem), speed_max);
  result.trajectory = lit_later(std::move(result.trajectory), out.ignition_time, a);
  out.problem = std::move(problem);
  out.result = std::move(result);
  return out;
}

}  // namespace

OracleRun fly_oracle_drawn(const CampaignSetup& setup, const GuidancePlan& plan, int run, const RunDraw& draw,
                           RunRandom* random, OracleKnowledge knows) {
  if (plan.problem.motor.has_value() != static_cast<bool>(setup.law.motor))
    throw std::invalid_argument("oracle: the plan and the law disagree on the motor");
  if (knows == OracleKnowledge::kAfterIgnition && !plan.problem.motor)
    throw std::invalid_argument("oracle after ignition: the plan has no motor");
  PlanProblem problem = plan.problem;
  PlanResult result;
  std::shared_ptr<const Motor> motor;
  if (plan.problem.motor) {
    MotorTruthPlan truth = motor_truth_plan(setup, plan, draw, knows);
    problem = std::move(truth.problem);
    result = std::move(truth.result);
    // Commanded so that it lights where the plan says: law and plant share the truth motor
    // lit there, so the flight draws no motor error on top.
    motor = std::make_shared<const Motor>(problem.motor->with_ignition_time(truth.ignition_time));
  } else {
    problem.vehicle = truth_vehicle(setup, draw);
    problem.initial_state = draw.initial_state;
    // Warm start from the nominal solution (a nearby problem): its iterate with the truth
    // initial state, its roll taken near the nominal plan's first one, and its multipliers.
    const GuessTrajectory guess = nominal_guess(plan, problem.initial_state, 0.0);
    result = solve_with_windows(&problem, guess, guess, setup.dispersions.touchdown.speed_max);
  }
  OracleRun out;
  out.plan_status = result.status;
  out.plan_solved = result.status == PlanStatus::kSolved;
  if (out.plan_solved && motor) out.ignition_time = motor->ignition_time();
  CampaignSetup own = setup;
  RunDraw flown = draw;
  if (out.plan_solved) {
    // The reference, its gains (make_tracking designs them for the reference's vehicle)
    // and the law's thrust (or motor), dT_min, mass, inertia and lever arm are the truth
    // vehicle's.
    own.tracking = plan.make_tracking(
        planned_reference(result.trajectory, problem.settings.samples_per_segment, problem.vehicle, motor));
    own.law = with_thrust(own.law, problem.vehicle.thrust);
    own.law.motor = motor;
    own.law.vehicle.mass = problem.vehicle.mass;
    own.law.vehicle.inertia = problem.vehicle.inertia;
    own.law.vehicle.lever_arm = problem.vehicle.lever_arm;
    if (motor) flown.motor = MotorDispersion{};
  }
  out.outcome = fly_drawn(own, run, flown, random);
  out.outcome.draw = draw;
  return out;
}

}  // namespace unthrottled::spatial
