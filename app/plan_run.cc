#include "app/plan_run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/csv_table.h"
#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {
namespace {

// A previous plan's reference.csv as an initial guess (t must start at 0). A motor plan's
// file has a tau column (time since ignition), which gives its ignition time.
GuessTrajectory guess_from_file(const std::string& path) {
  const CsvTable table = read_csv(path);
  const char* names[] = {"t", "px", "pz", "vx", "vz", "theta", "q", "delta_bar", "dT"};
  std::vector<const std::vector<double>*> col;
  for (const char* name : names) col.push_back(&table.column(name));
  if (table.rows() < 2) throw CliError(path + ": needs at least two samples");
  GuessTrajectory g;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double t = (*col[0])[r];
    if (r == 0 && t != 0.0) throw CliError(path + ":" + std::to_string(table.lines[r]) + ": t must start at 0");
    if (r > 0 && !(t > g.t.back()))
      throw CliError(path + ":" + std::to_string(table.lines[r]) + ": t must increase");
    State x;
    for (int k = 0; k < kStateDim; ++k) x[k] = (*col[1 + k])[r];
    g.t.push_back(t);
    g.x.push_back(x);
    g.u.push_back(Input((*col[7])[r], (*col[8])[r]));
  }
  if (table.has("tau")) g.ignition_time = -table.column("tau").front();
  return g;
}

struct Sample {
  double t;
  State x;
  Input u;
};

// The motor lit at the plan's ignition time (flight time), or null without a motor.
std::shared_ptr<const Motor> planned_motor(const PlanRun& run) {
  if (!run.problem.motor) return nullptr;
  return std::make_shared<const Motor>(run.problem.motor->with_ignition_time(run.result.ignition_time()));
}

// samples_per_segment rows per segment on the powered phase; with a motor preceded by the
// coast from t = 0 at about the same spacing (ballistic states, zero inputs). The inputs
// are held to the plan's bounds for the nominal thrust at each sample (the motor's T(t)).
std::vector<Sample> reference_samples(const PlanRun& run) {
  const PlannedTrajectory& p = run.result.trajectory;
  const int rows = p.segments * run.problem.settings.samples_per_segment;
  const std::shared_ptr<const Motor> motor = planned_motor(run);
  auto sample = [&](double t) {
    const double thrust = motor ? motor->vehicle_at(run.problem.vehicle, t).thrust : run.problem.vehicle.thrust;
    return Sample{t, p.state_at(t), p.input_at(t, thrust)};
  };
  std::vector<Sample> out;
  if (p.ignition_time > 0.0) {
    const int coast_rows =
        static_cast<int>(std::ceil(p.ignition_time / (p.powered_duration() / rows)));
    for (int i = 0; i < coast_rows; ++i) out.push_back(sample(p.ignition_time * i / coast_rows));
  }
  for (int i = 0; i <= rows; ++i) {
    out.push_back(sample(p.ignition_time == 0.0 ? p.tf * i / rows
                                                : p.ignition_time + p.powered_duration() * i / rows));
  }
  return out;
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
      case InitialGuessKind::kFile: guess = guess_from_file(guess_file); break;
    }
  }
  SolverOptions solver;
  solver.verbose = verbose;
  run.result = solve_plan(run.problem, guess, solver);
  return run;
}

void require_solved(const Scenario& s, const PlanRun& run, const std::string& dir) {
  const PlanResult& r = run.result;
  if (r.status == PlanStatus::kSolved) return;
  // No reference may survive a failed solve, not even one from an earlier run.
  std::error_code ec;
  std::filesystem::remove(dir + "/reference.csv", ec);
  std::filesystem::remove(dir + "/plan.json", ec);
  char what[64];
  std::snprintf(what, sizeof what, "%.3g", r.max_violation);
  throw CliError("plan: " + s.name + ": Ipopt status " + r.ipopt_status + " after " +
                     std::to_string(r.iterations) + " iterations; most violated: " +
                     r.most_violated + " (by " + what + ")",
                 3);
}

std::string reference_csv(const PlanRun& run) {
  const std::shared_ptr<const Motor> motor = planned_motor(run);
  std::string out = "t,px,pz,vx,vz,theta,q,delta_bar,dT,A";
  out += motor ? ",tau,T,m\n" : "\n";
  for (const Sample& s : reference_samples(run)) {
    const Vehicle v = motor ? motor->vehicle_at(run.problem.vehicle, s.t) : run.problem.vehicle;
    out += number_text(s.t);
    for (int k = 0; k < kStateDim; ++k) out += "," + number_text(s.x[k]);
    out += "," + number_text(s.u[input::kDeltaBar]);
    out += "," + number_text(s.u[input::kThrustIncrement]);
    out += "," + number_text(v.thrust > 0.0 ? oscillation_amplitude(s.u[input::kThrustIncrement],
                                                                     v.thrust,
                                                                     run.problem.thrust_factor_model)
                                            : 0.0);
    if (motor) {
      out += "," + number_text(s.t - motor->ignition_time());
      out += "," + number_text(v.thrust);
      out += "," + number_text(v.mass);
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json plan_json(const Scenario& s, const PlanRun& run) {
  const PlanProblem& problem = run.problem;
  const PlanResult& r = run.result;
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["status"] = to_string(r.status);
  j["ipopt_status"] = r.ipopt_status;
  j["iterations"] = r.iterations;
  j["objective"] = r.objective;
  j["objective_kind"] = to_string(problem.settings.objective);
  j["tf"] = r.trajectory.tf;
  j["solve_time_ms"] = r.solve_time_ms;
  j["function_time_ms"] = r.function_time_ms;
  j["linear_solver_time_ms"] = r.linear_solver_time_ms;
  j["max_defect"] = r.max_defect;
  j["max_violation"] = r.max_violation;
  j["transcription"] = to_string(problem.settings.transcription);
  j["segments"] = problem.settings.segments;
  j["nodes"] = problem.settings.segments + 1;
  j["collocation_points"] = r.trajectory.t.size();
  j["variables"] = r.variables;
  j["constraints"] = r.constraints;
  j["initial_guess"] = to_string(run.guess);
  j["thrust_factor"] = problem.thrust_factor_model == ThrustFactorModel::kBessel ? "bessel" : "paper";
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

void write_plan(const std::string& dir, const Scenario& s, const PlanRun& run) {
  const std::string csv = reference_csv(run);
  const std::string summary = json_text(plan_json(s, run));
  make_directories(dir);
  write_file_atomic(dir + "/reference.csv", csv);
  write_file_atomic(dir + "/plan.json", summary);
}

ReferenceTrajectory planned_reference(const Scenario& s, const PlanRun& run) {
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  for (const Sample& sample : reference_samples(run)) {
    t.push_back(sample.t);
    x.push_back(sample.x);
    u.push_back(Input(sample.u[input::kDeltaBar], std::min(sample.u[input::kThrustIncrement], 0.0)));
  }
  return make_reference_trajectory(std::move(t), std::move(x), std::move(u), s.vehicle,
                                   planned_motor(run));
}

}  // namespace unthrottled
