// `plan`: a direct-collocation landing trajectory on the averaged dynamics, solved with
// Ipopt (issue 4). Writes DIR/reference.csv (the transcription's own interpolant, sampled
// finely, for the tracker) and DIR/plan.json; a failed solve exits 3 and writes nothing.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/errors.h"
#include "app/output.h"
#include "app/scenario.h"
#include "app/scenario_planner.h"
#include "planner/planner.h"
#include "sim/thrust_factor.h"

namespace unthrottled {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string out;
  std::string warm_start;
  bool json = false;
  bool verbose = false;
};

// Reads a reference.csv written by `plan` (columns t,px,pz,vx,vz,theta,q,delta_bar,dT,...).
GuessTrajectory guess_from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CliError(path + ": cannot open initial-guess file");
  std::string line;
  std::getline(in, line);
  if (line.rfind("t,px,pz,vx,vz,theta,q,delta_bar,dT", 0) != 0)
    throw CliError(path + ":1: expected the header of a plan's reference.csv (t,px,pz,...)");
  GuessTrajectory g;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::stringstream row(line);
    std::string cell;
    double values[9];
    for (double& v : values) {
      if (!std::getline(row, cell, ',')) throw CliError(path + ":" + std::to_string(number) + ": too few columns");
      try {
        v = std::stod(cell);
      } catch (const std::exception&) {
        throw CliError(path + ":" + std::to_string(number) + ": '" + cell + "' is not a number");
      }
    }
    if (!g.t.empty() && !(values[0] > g.t.back()))
      throw CliError(path + ":" + std::to_string(number) + ": t must increase");
    g.t.push_back(values[0]);
    g.x.push_back(Eigen::Map<const State>(values + 1));
    g.u.push_back(Input(values[7], values[8]));
  }
  if (g.t.size() < 2) throw CliError(path + ": needs at least two samples");
  if (g.t.front() != 0.0) throw CliError(path + ":2: t must start at 0");
  return g;
}

std::string reference_csv(const PlanProblem& problem, const PlanResult& r) {
  const PlannedTrajectory& p = r.trajectory;
  const int rows = p.segments * problem.settings.samples_per_segment;
  std::string out = "t,px,pz,vx,vz,theta,q,delta_bar,dT,A\n";
  for (int i = 0; i <= rows; ++i) {
    const double t = p.tf * i / rows;
    const State x = p.state_at(t);
    const Input u = p.input_at(t);
    out += number_text(t);
    for (int k = 0; k < kStateDim; ++k) out += "," + number_text(x[k]);
    out += "," + number_text(u[input::kDeltaBar]);
    out += "," + number_text(u[input::kThrustIncrement]);
    out += "," + number_text(oscillation_amplitude(u[input::kThrustIncrement],
                                                   problem.vehicle.thrust,
                                                   problem.thrust_factor_model));
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json plan_json(const Scenario& s, const PlanProblem& problem, const PlanResult& r,
                                 const char* guess) {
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
  j["initial_guess"] = guess;
  j["thrust_factor"] = problem.thrust_factor_model == ThrustFactorModel::kBessel ? "bessel" : "paper";
  nlohmann::ordered_json final_state;
  for (int k = 0; k < kStateDim; ++k) final_state[kStateNames[k]] = r.trajectory.x.back()[k];
  j["final_state"] = final_state;
  return j;
}

void run_plan(const PlanOptions& o) {
  const Scenario s = load_scenario(o.scenario);
  const PlanProblem problem = scenario_plan_problem(s);
  InitialGuessKind kind = problem.settings.initial_guess;
  std::string guess_file = problem.settings.initial_guess_file;
  if (!o.warm_start.empty()) {
    kind = InitialGuessKind::kFile;
    guess_file = o.warm_start;
  }
  GuessTrajectory guess;
  switch (kind) {
    case InitialGuessKind::kLqrFlight: guess = scenario_lqr_guess(s); break;
    case InitialGuessKind::kStraightLine: guess = straight_line_guess(problem); break;
    case InitialGuessKind::kFile: guess = guess_from_file(guess_file); break;
  }
  SolverOptions solver;
  solver.verbose = o.verbose;
  const PlanResult r = solve_plan(problem, guess, solver);
  const std::string dir = o.out.empty() ? "out/" + s.name + "/plan" : o.out;
  if (r.status != PlanStatus::kSolved) {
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
  const std::string csv = reference_csv(problem, r);
  const nlohmann::ordered_json summary = plan_json(s, problem, r, to_string(kind));
  make_directories(dir);
  write_file_atomic(dir + "/reference.csv", csv);
  write_file_atomic(dir + "/plan.json", json_text(summary));
  if (o.json) {
    std::cout << json_text(summary);
  } else {
    const State& x = r.trajectory.x.back();
    std::printf("%s: %s (%s) in %d iterations, %.1f ms; tf = %.4f s, objective = %.6g, "
                "max defect = %.2e; touchdown px = %+.4f m, vz = %+.4f m/s -> %s\n",
                s.name.c_str(), to_string(r.status), r.ipopt_status.c_str(), r.iterations,
                r.solve_time_ms, r.trajectory.tf, r.objective, r.max_defect, x[state::kPx],
                x[state::kVz], dir.c_str());
  }
}

const CommandRegistration kPlan(50, [](CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Optimal landing trajectory (direct collocation + Ipopt); writes reference.csv and plan.json");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file with a planner: section")->required();
  cmd->add_option("--out", o->out, "Output directory (default out/<scenario>/plan)");
  cmd->add_option("--warm-start", o->warm_start,
                  "Start from a previous plan's reference.csv (overrides planner.initial_guess)");
  cmd->add_flag("--json", o->json, "Print plan.json to stdout instead of a summary line");
  cmd->add_flag("--verbose", o->verbose, "Show Ipopt's iteration log");
  cmd->callback([o] { run_plan(*o); });
});

}  // namespace
}  // namespace unthrottled
