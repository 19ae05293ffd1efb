#include "unthrottled/mission/plan_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "unthrottled/guidance/planned_reference.h"
#include "unthrottled/scenario/reference_file.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {
namespace {

using Sample = ReferenceSample;

// The motor lit at the plan's ignition time (flight time), or null without a motor.
std::shared_ptr<const Motor> planned_motor(const PlanRun& run) {
  if (!run.problem.motor) return nullptr;
  return std::make_shared<const Motor>(run.problem.motor->with_ignition_time(run.result.ignition_time()));
}

std::vector<Sample> reference_samples(const PlanRun& run) {
  return unthrottled::reference_samples(run.result.trajectory,
                                        run.problem.settings.samples_per_segment,
                                        run.problem.vehicle, planned_motor(run).get());
}

}  // namespace

PlanRun plan_scenario(const Scenario& s, const std::string& warm_start, bool verbose) {
  PlanRun run;
  run.problem = scenario_plan_problem(s);
  run.guess = run.problem.settings.initial_guess;
  std::string guess_file = run.problem.settings.initial_guess_file;
  if (!warm_start.empty()) {
    run.guess = InitialGuessKind::kFile;
    guess_file = warm_start;
  }
  GuessTrajectory guess;
  if (run.problem.motor && run.guess != InitialGuessKind::kFile) {
    guess = ignition_guess(run.problem);  // the LQR flight and the straight line know no coast
  } else {
    switch (run.guess) {
      case InitialGuessKind::kLqrFlight: guess = scenario_lqr_guess(s); break;
      case InitialGuessKind::kStraightLine: guess = straight_line_guess(run.problem); break;
      case InitialGuessKind::kFile: guess = load_guess(guess_file); break;
    }
  }
  SolverOptions solver;
  solver.verbose = verbose;
  run.result = solve_plan(run.problem, guess, solver);
  return run;
}

std::string plan_failure(const Scenario& s, const PlanRun& run) { return plan_failure(s, run.result); }

std::string plan_failure(const Scenario& s, const PlanSummary& r) {
  char what[64];
  std::snprintf(what, sizeof what, "%.3g", r.max_violation);
  // The solver whose result this is: the interior point stops only at the caller's
  // iteration limit (any other failure of it goes on to Ipopt).
  const SolveAttempt& last = r.final_attempt();
  const std::string stopped = last.solver == NlpSolver::kInteriorPoint
                                  ? "the interior point stopped (" + last.message + ")"
                                  : "Ipopt status " + last.message;
  return "plan: " + s.name + ": " + stopped + " after " + std::to_string(r.iterations) +
         " iterations; most violated: " + r.most_violated + " (by " + what + ")";
}

std::string attempts_text(const PlanSummary& summary) {
  std::string text;
  for (const SolveAttempt& a : summary.attempts) {
    if (!text.empty()) text += "; ";
    text += std::string(to_string(a.solver)) + "/" + to_string(a.linear_solver) + ": " + a.message;
  }
  return text;
}

nlohmann::ordered_json attempts_json(const PlanSummary& summary) {
  nlohmann::ordered_json attempts = nlohmann::ordered_json::array();
  for (const SolveAttempt& a : summary.attempts) {
    nlohmann::ordered_json j;
    j["solver"] = to_string(a.solver);
    j["linear_solver"] = to_string(a.linear_solver);
    j["status"] = to_string(a.status);
    j["message"] = a.message;
    j["iterations"] = a.iterations;
    j["solve_time_ms"] = a.solve_time_ms;
    attempts.push_back(std::move(j));
  }
  return attempts;
}

PlannedSamples planned_samples(const PlanRun& run) {
  const std::shared_ptr<const Motor> motor = planned_motor(run);
  PlannedSamples out;
  out.motor = motor != nullptr;
  for (const Sample& s : reference_samples(run)) {
    const Vehicle v = motor ? motor->vehicle_at(run.problem.vehicle, s.t) : run.problem.vehicle;
    out.t.push_back(s.t);
    out.x.push_back(s.x);
    out.u.push_back(s.u);
    out.amplitude.push_back(v.thrust > 0.0 ? oscillation_amplitude(s.u[input::kThrustIncrement],
                                                                   v.thrust,
                                                                   run.problem.thrust_factor_model)
                                           : 0.0);
    if (motor) {
      out.tau.push_back(s.t - motor->ignition_time());
      out.thrust.push_back(v.thrust);
      out.mass.push_back(v.mass);
    }
  }
  return out;
}

nlohmann::ordered_json plan_summary_json(const Scenario& s, const PlanSummary& r, const PlannerSettings& settings,
                                         ThrustFactorModel model, InitialGuessKind guess, double tf,
                                         std::size_t points) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["status"] = to_string(r.status);
  j["attempts"] = attempts_json(r);
  j["iterations"] = r.iterations;
  j["objective"] = r.objective;
  j["objective_kind"] = to_string(settings.objective);
  j["tf"] = tf;
  j["solve_time_ms"] = r.solve_time_ms;
  j["function_time_ms"] = r.function_time_ms;
  j["linear_solver_time_ms"] = r.linear_solver_time_ms;
  j["max_defect"] = r.max_defect;
  j["max_violation"] = r.max_violation;
  j["transcription"] = to_string(settings.transcription);
  j["segments"] = settings.segments;
  j["nodes"] = settings.segments + 1;
  j["collocation_points"] = points;
  j["variables"] = r.variables;
  j["constraints"] = r.constraints;
  j["initial_guess"] = to_string(guess);
  j["thrust_factor"] = model.shape == ThrustFactorShape::kBessel ? "bessel" : "paper";
  j["thrust_factor_amplitude_gain"] = model.amplitude_gain;
  return j;
}

nlohmann::ordered_json plan_json(const Scenario& s, const PlanRun& run) {
  const PlanProblem& problem = run.problem;
  const PlanResult& r = run.result;
  nlohmann::ordered_json j = plan_summary_json(s, r, problem.settings, problem.thrust_factor_model, run.guess,
                                               r.trajectory.tf, r.trajectory.t.size());
  nlohmann::ordered_json final_state;
  for (int k = 0; k < kStateDim; ++k) final_state[kStateNames[k]] = r.trajectory.x.back()[k];
  j["final_state"] = final_state;
  if (problem.motor) {
    const State& ignition = r.trajectory.x.front();
    j["motor"] = problem.motor->curve().name;
    j["ignition_time"] = r.ignition_time();
    j["powered_duration"] = r.trajectory.powered_duration();
    j["touchdown_time"] = r.trajectory.tf;
    j["burnout_time"] = r.ignition_time() + problem.motor->burn_time();
    j["ignition_altitude"] = ignition[state::kPz];
    j["ignition_speed"] = std::hypot(ignition[state::kVx], ignition[state::kVz]);
    nlohmann::ordered_json ignition_state;
    for (int k = 0; k < kStateDim; ++k) ignition_state[kStateNames[k]] = ignition[k];
    j["ignition_state"] = ignition_state;
    j["touchdown_thrust"] = r.trajectory.thrust.back();
    j["touchdown_mass"] = r.trajectory.mass.back();
  }
  return j;
}

ReferenceTrajectory planned_reference(const Scenario& s, const PlanRun& run) {
  return unthrottled::planned_reference(run.result.trajectory,
                                        run.problem.settings.samples_per_segment, s.vehicle,
                                        planned_motor(run));
}

}  // namespace unthrottled
