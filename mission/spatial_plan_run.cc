#include "unthrottled/mission/spatial_plan_run.h"

#include <cmath>

#include "unthrottled/guidance/spatial_guidance.h"
#include "unthrottled/mission/number_text.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled {

SpatialPlanRun plan_spatial_scenario(const Scenario& s, bool verbose) {
  SpatialPlanRun run;
  run.problem = scenario_spatial_plan_problem(s);
  run.guess = run.problem.settings.initial_guess;
  spatial::GuessTrajectory guess;
  switch (run.guess) {
    case InitialGuessKind::kLqrFlight:  // a motor plan starts from the ignition guess, as planar
      guess = run.problem.motor ? spatial::ignition_guess(run.problem) : scenario_spatial_lqr_guess(s);
      break;
    case InitialGuessKind::kStraightLine: guess = spatial::straight_line_guess(run.problem); break;
    case InitialGuessKind::kFile: throw InputError(s.file + ": planner.initial_guess: file is not available for a spatial plan");
  }
  SolverOptions solver;
  solver.verbose = verbose;
  run.result = solve_plan(run.problem, guess, solver);
  return run;
}

SpatialPlannedSamples spatial_planned_samples(const SpatialPlanRun& run) {
  const spatial::PlannedTrajectory& p = run.result.trajectory;
  const std::shared_ptr<const Motor> motor = spatial::planned_motor(run.problem, p);
  SpatialPlannedSamples out;
  out.motor = motor != nullptr;
  for (double t : p.sample_times(run.problem.settings.samples_per_segment)) {
    // The nominal T(t) (the motor's between the points), 0 on a motor's coast: no oscillation there.
    const spatial::Vehicle v = motor ? spatial::vehicle_at(*motor, run.problem.vehicle, t) : run.problem.vehicle;
    const spatial::Input u = motor ? p.input_at(t, v.thrust) : p.input_at(t);
    const double thrust = motor ? v.thrust : p.thrust_at(t);
    out.t.push_back(t);
    out.plan_x.push_back(p.plan_state_at(t));
    out.x.push_back(spatial::spatial_state_of(out.plan_x.back()));
    out.u.push_back(u);
    out.amplitude.push_back(
        thrust > 0.0 ? oscillation_amplitude(u[spatial::input::kThrustIncrement], thrust, p.thrust_factor_model) : 0.0);
    if (motor) {
      out.tau.push_back(t - motor->ignition_time());
      out.thrust.push_back(v.thrust);
      out.mass.push_back(v.mass);
    }
  }
  return out;
}

std::string spatial_reference_csv(const SpatialPlanRun& run) {
  const SpatialPlannedSamples p = spatial_planned_samples(run);
  std::string out = "t";
  for (const char* name : spatial::kStateNames) out += std::string(",") + name;
  out += ",sx,sy,roll,delta_bar_1,delta_bar_2,dT,A";
  out += p.motor ? ",tau,T,m\n" : "\n";
  namespace ps = spatial::plan_state;
  for (std::size_t i = 0; i < p.t.size(); ++i) {
    out += number_text(p.t[i]);
    for (int k = 0; k < spatial::kStateDim; ++k) out += "," + number_text(p.x[i][k]);
    for (int k : {ps::kSx, ps::kSy, ps::kRoll}) out += "," + number_text(p.plan_x[i][k]);
    for (int k = 0; k < 3; ++k) out += "," + number_text(p.u[i][k]);
    out += "," + number_text(p.amplitude[i]);
    if (p.motor) out += "," + number_text(p.tau[i]) + "," + number_text(p.thrust[i]) + "," + number_text(p.mass[i]);
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json spatial_plan_json(const Scenario& s, const SpatialPlanRun& run) {
  const spatial::PlanResult& r = run.result;
  const spatial::PlannedTrajectory& p = r.trajectory;
  nlohmann::ordered_json j = plan_summary_json(s, r, run.problem.settings, run.problem.factor_model(), run.guess,
                                               p.tf, p.t.size());
  j["model"] = "spatial";
  j["oscillation"] = to_string(run.problem.oscillation);
  nlohmann::ordered_json final_state;
  for (int k = 0; k < spatial::kStateDim; ++k) final_state[spatial::kStateNames[k]] = p.x.back()[k];
  j["final_state"] = final_state;
  const spatial::PlanState& f = p.plan_x.back();
  namespace ps = spatial::plan_state;
  j["touchdown_distance"] = std::hypot(f[ps::kPx] - run.problem.settings.target_px,
                                       f[ps::kPy] - run.problem.settings.target_py);
  j["touchdown_tilt"] = std::hypot(f[ps::kSx], f[ps::kSy]);
  j["roll_change"] = f[ps::kRoll] - p.plan_x.front()[ps::kRoll];
  if (run.problem.motor) {  // as the planar plan.json's motor fields
    const spatial::State& ignition = p.x.front();
    j["motor"] = run.problem.motor->curve().name;
    j["ignition_time"] = p.ignition_time;
    j["powered_duration"] = p.powered_duration();
    j["touchdown_time"] = p.tf;
    j["burnout_time"] = p.ignition_time + run.problem.motor->burn_time();
    j["ignition_altitude"] = ignition[spatial::state::kPz];
    j["ignition_speed"] = ignition.segment<3>(spatial::state::kVx).norm();
    j["touchdown_thrust"] = p.point_thrust.back();
    j["touchdown_mass"] = p.point_mass.back();
  }
  return j;
}

spatial::ReferenceTrajectory spatial_planned_reference(const Scenario& s, const SpatialPlanRun& run) {
  return spatial::planned_reference(run.result.trajectory, run.problem.settings.samples_per_segment, s.spatial->vehicle,
                                    spatial::planned_motor(run.problem, run.result.trajectory));
}

}  // namespace unthrottled
