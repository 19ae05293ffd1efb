#include "unthrottled/guidance/guided_run.h"

#include <cmath>
#include <stdexcept>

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
                         int run) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  return fly_oracle_drawn(setup, plan, run, draw, &random);
}

OracleRun fly_oracle_drawn(const CampaignSetup& setup, const GuidancePlan& plan, int run,
                           const RunDraw& draw, RunRandom* random) {
  if (plan.problem.motor || setup.law.motor)
    throw std::invalid_argument("oracle: planning a solid-motor landing per run is not supported");
  PlanProblem problem = plan.problem;
  problem.vehicle = truth_vehicle(setup, draw);
  problem.initial_state = draw.initial_state;
  // Warm start from the nominal solution (a nearby problem): its iterate with the truth
  // initial state, and its multipliers.
  GuessTrajectory guess;
  guess.t = plan.initial.trajectory.t;
  guess.x = plan.initial.trajectory.x;
  guess.u = plan.initial.trajectory.u;
  if (!guess.x.empty()) guess.x.front() = problem.initial_state;
  if (plan.initial.z.size() > kStateDim) {
    guess.z = plan.initial.z;
    guess.z.head<kStateDim>() = problem.initial_state;
    guess.z_lower = plan.initial.z_lower;
    guess.z_upper = plan.initial.z_upper;
    guess.lambda = plan.initial.lambda;
  }
  const PlanResult result = solve_plan(problem, guess);
  OracleRun out;
  out.plan_status = result.status;
  out.plan_solved = result.status == PlanStatus::kSolved;
  CampaignSetup own = setup;
  if (out.plan_solved) {
    // The reference, its gains (make_tracking designs them for the reference's vehicle)
    // and the law's thrust, dT_min and mass are the truth vehicle's.
    own.tracking = plan.make_tracking(planned_reference(
        result.trajectory, problem.settings.samples_per_segment, problem.vehicle, nullptr));
    own.law.vehicle.thrust = problem.vehicle.thrust;
    own.law.vehicle.mass = problem.vehicle.mass;
    own.law.vehicle.inertia = problem.vehicle.inertia;
    own.law.vehicle.lever_arm = problem.vehicle.lever_arm;
    own.law.thrust_increment_min = std::nan("");
    own.law.thrust_increment_min = law_thrust_increment_min(own.law);
  }
  out.outcome = fly_drawn(own, run, draw, random);
  return out;
}

}  // namespace unthrottled
