#include "unthrottled/planner/planner.h"

#include "unthrottled/sim/dynamics.h"

namespace unthrottled {

const char* to_string(TranscriptionMethod method) {
  return method == TranscriptionMethod::kHermiteSimpson ? "hermite_simpson" : "trapezoidal";
}

double objective_time_weight(const PlannerSettings& s) {
  switch (s.objective) {
    case PlanObjective::kMinTime: return 1.0;
    case PlanObjective::kMinEffort: return 0.0;
    case PlanObjective::kWeightedSum: return s.time_weight;
    case PlanObjective::kCentered: return 0.0;
  }
  return 1.0;
}

double objective_effort_weight(const PlannerSettings& s) {
  switch (s.objective) {
    case PlanObjective::kMinTime: return s.regularization;
    case PlanObjective::kMinEffort: return 1.0;
    case PlanObjective::kWeightedSum: return s.effort_weight;
    case PlanObjective::kCentered: return 1.0;
  }
  return 0.0;
}

const char* to_string(PlanObjective objective) {
  switch (objective) {
    case PlanObjective::kMinTime: return "min_time";
    case PlanObjective::kMinEffort: return "min_effort";
    case PlanObjective::kWeightedSum: return "weighted_sum";
    case PlanObjective::kCentered: return "centered";
  }
  return "?";
}

const char* to_string(InitialGuessKind kind) {
  switch (kind) {
    case InitialGuessKind::kLqrFlight: return "lqr";
    case InitialGuessKind::kStraightLine: return "straight_line";
    case InitialGuessKind::kFile: return "file";
  }
  return "?";
}

const char* to_string(NlpSolver solver) {
  return solver == NlpSolver::kInteriorPoint ? "interior_point" : "ipopt";
}

const char* to_string(LinearSolver linear_solver) {
  return linear_solver == LinearSolver::kLdl ? "ldl" : "mumps";
}

std::optional<NlpSolver> nlp_solver_named(std::string_view word) {
  for (NlpSolver s : {NlpSolver::kInteriorPoint, NlpSolver::kIpopt})
    if (word == to_string(s)) return s;
  return std::nullopt;
}

std::optional<LinearSolver> linear_solver_named(std::string_view word) {
  for (LinearSolver s : {LinearSolver::kLdl, LinearSolver::kMumps})
    if (word == to_string(s)) return s;
  return std::nullopt;
}

const SolveAttempt& PlanSummary::final_attempt() const {
  static const SolveAttempt none;
  return attempts.empty() ? none : attempts.back();
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kIterationLimit: return "iteration_limit";
    case PlanStatus::kFailed: return "failed";
  }
  return "?";
}

GuessTrajectory straight_line_guess(const PlanProblem& problem) {
  const PlannerSettings& s = problem.settings;
  const double tf = s.tf_guess > 0.0 ? s.tf_guess : 0.5 * (s.tf_min + s.tf_max);
  const State& x0 = problem.initial_state;
  State x1 = State::Zero();
  x1[state::kPx] = s.target_px;
  x1[state::kPz] = 0.0;
  State x = State::Zero();
  x[state::kVx] = (x1[state::kPx] - x0[state::kPx]) / tf;
  x[state::kVz] = (x1[state::kPz] - x0[state::kPz]) / tf;
  GuessTrajectory g;
  const int samples = 21;
  for (int i = 0; i < samples; ++i) {
    const double f = i / (samples - 1.0);
    x[state::kPx] = x0[state::kPx] + f * (x1[state::kPx] - x0[state::kPx]);
    x[state::kPz] = x0[state::kPz] + f * (x1[state::kPz] - x0[state::kPz]);
    g.t.push_back(f * tf);
    g.x.push_back(x);
    g.u.push_back(hover_input(problem.vehicle));
  }
  return g;
}

GuessTrajectory warm_start_guess(const PlanResult& previous) {
  GuessTrajectory g;
  g.t = previous.trajectory.t;
  g.ignition_time = previous.trajectory.ignition_time;
  g.x = previous.trajectory.x;
  g.u = previous.trajectory.u;
  g.z = previous.z;
  g.z_lower = previous.z_lower;
  g.z_upper = previous.z_upper;
  g.lambda = previous.lambda;
  return g;
}

}  // namespace unthrottled
