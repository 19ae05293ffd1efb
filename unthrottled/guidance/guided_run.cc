#include "unthrottled/guidance/guided_run.h"

#include <cmath>

#include "unthrottled/guidance/planned_reference.h"
#include "unthrottled/planner/planner.h"

namespace unthrottled {

GuidedRun fly_guided_run(const CampaignSetup& setup, std::shared_ptr<const GuidancePlan> plan,
                         std::uint64_t seed, int run, std::vector<DispersedSample>* trace) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  InFlightGuidance guidance(std::move(plan), setup.law, setup.options.step);
  GuidedRun out;
  out.outcome = fly_drawn(setup, run, draw, &random, &guidance, trace);
  out.replans = guidance.replans();
  out.failures = guidance.failures();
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
                         int run) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  PlanProblem problem = plan.problem;
  problem.vehicle = truth_vehicle(setup, draw);
  problem.initial_state = draw.initial_state;
  // The nominal plan's samples as the guess (a nearby problem: warm in shape, cold in duals).
  GuessTrajectory guess;
  guess.t = plan.initial.trajectory.t;
  guess.x = plan.initial.trajectory.x;
  guess.u = plan.initial.trajectory.u;
  const PlanResult result = solve_plan(problem, guess);
  OracleRun out;
  out.plan_solved = result.status == PlanStatus::kSolved;
  CampaignSetup own = setup;
  if (out.plan_solved) {
    own.tracking = plan.make_tracking(planned_reference(
        result.trajectory, problem.settings.samples_per_segment, problem.vehicle, nullptr));
    own.law.vehicle.thrust = problem.vehicle.thrust;  // the law knows the truth thrust
    own.law.thrust_increment_min = std::nan("");
    own.law.thrust_increment_min = law_thrust_increment_min(own.law);
  }
  out.outcome = fly_drawn(own, run, draw, &random);
  return out;
}

}  // namespace unthrottled
