#include "unthrottled/guidance/spatial_guided_run.h"

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/planner/planner.h"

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
  return out;
}

OracleRun fly_oracle_run(const CampaignSetup& setup, const GuidancePlan& plan, std::uint64_t seed, int run) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  return fly_oracle_drawn(setup, plan, run, draw, &random);
}

OracleRun fly_oracle_drawn(const CampaignSetup& setup, const GuidancePlan& plan, int run, const RunDraw& draw,
                           RunRandom* random) {
  PlanProblem problem = plan.problem;
  problem.vehicle = truth_vehicle(setup, draw);
  problem.initial_state = draw.initial_state;
  // Warm start from the nominal solution (a nearby problem): its iterate with the truth
  // initial state, its roll taken near the nominal plan's first one, and its multipliers.
  GuessTrajectory guess = warm_start_guess(plan.initial);
  if (!guess.x.empty()) guess.x.front() = problem.initial_state;
  if (guess.z.size() > kPlanStateDim) {
    const double roll_near = plan.initial.trajectory.plan_x.front()[plan_state::kRoll];
    guess.z.head<kPlanStateDim>() = plan_state_of(problem.initial_state, roll_near);
  }
  PlanResult result = solve_plan(problem, guess);
  const double speed_max = setup.dispersions.touchdown.speed_max;
  if (result.status != PlanStatus::kSolved) {
    // A thrust deficit cannot be throttled up: the widened window, then the last resort
    // (the guided re-plans' fallbacks), from the same guess.
    problem.settings = widened_touchdown_window(problem.settings, speed_max);
    result = solve_plan(problem, guess);
    if (result.status != PlanStatus::kSolved) {
      problem.settings = last_resort_touchdown_window(problem.settings, speed_max);
      result = solve_plan(problem, guess);
    }
  }
  OracleRun out;
  out.plan_status = result.status;
  out.plan_solved = result.status == PlanStatus::kSolved;
  CampaignSetup own = setup;
  if (out.plan_solved) {
    // The reference, its gains (make_tracking designs them for the reference's vehicle)
    // and the law's thrust, dT_min, mass, inertia and lever arm are the truth vehicle's.
    own.tracking = plan.make_tracking(
        planned_reference(result.trajectory, problem.settings.samples_per_segment, problem.vehicle, nullptr));
    own.law = with_thrust(own.law, problem.vehicle.thrust);
    own.law.vehicle.mass = problem.vehicle.mass;
    own.law.vehicle.inertia = problem.vehicle.inertia;
    own.law.vehicle.lever_arm = problem.vehicle.lever_arm;
  }
  out.outcome = fly_drawn(own, run, draw, random);
  return out;
}

}  // namespace unthrottled::spatial
