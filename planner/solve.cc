// The planner's one solve path: the policy of attempts and Planner::solve, which runs it.
#include <algorithm>
#include <chrono>
#include <utility>

#include "unthrottled/planner/interior_point_detail.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/solvers_detail.h"

namespace unthrottled {

bool SolverOptions::configures_ipopt() const {
  return !output_file.empty() || !string_options.empty() || !numeric_options.empty() ||
         !integer_options.empty() || kkt_pivot_floor > 0.0;
}

std::vector<SolverChoice> attempt_policy(const PlannerSettings& settings,
                                         const SolverOptions& options, bool warm_start) {
  std::vector<SolverChoice> policy;
  const NlpSolver first = warm_start ? options.warm_start_solver : settings.nlp_solver;
  if (first == NlpSolver::kInteriorPoint &&
      settings.linear_solver == LinearSolver::kLdl && !settings.limited_memory_hessian &&
      !options.configures_ipopt())
    policy.push_back({NlpSolver::kInteriorPoint, LinearSolver::kLdl});
  policy.push_back({NlpSolver::kIpopt, settings.linear_solver});
  if (options.mumps_fallback && settings.linear_solver == LinearSolver::kLdl)
    policy.push_back({NlpSolver::kIpopt, LinearSolver::kMumps});
  return policy;
}

bool next_attempt_may_help(const SolveAttempt& attempt) {
  if (attempt.converged || attempt.status == PlanStatus::kIterationLimit) return false;
  return attempt.solver == NlpSolver::kInteriorPoint || attempt.iterations > 0;
}

Planner::Planner(SolverOptions options)
    : options_(std::move(options)),
      ipopt_(std::make_unique<planner_detail::IpoptSolver>()),
      own_workspace_(std::make_unique<planner_detail::PlannerWorkspace>()),
      workspace_(own_workspace_.get()) {}
Planner::Planner(SolverOptions options, planner_detail::PlannerWorkspace* workspace)
    : options_(std::move(options)),
      ipopt_(std::make_unique<planner_detail::IpoptSolver>()),
      workspace_(workspace) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

int Planner::reused_solves() const { return ipopt_->reused_solves(); }

PlanResult Planner::solve(const PlanProblem& problem, const GuessTrajectory& guess) {
  const planner_detail::NlpInstance instance(problem, guess, &workspace_->schedules);
  return solve_instance(instance, problem.settings);
}

PlanResult Planner::solve_instance(const planner_detail::NlpInstance& instance,
                                   const PlannerSettings& settings) {
  const std::vector<SolverChoice> policy = attempt_policy(settings, options_, instance.has_duals());
  PlanResult result;
  std::vector<SolveAttempt> attempts;
  for (const SolverChoice& choice : policy) {
    result = choice.solver == NlpSolver::kInteriorPoint
                 ? planner_detail::solve_with_interior_point(instance, settings,
                                                             options_.verbose,
                                                             workspace_->interior_point_kkt)
                 : ipopt_->solve(instance, settings, options_, choice.linear_solver,
                                 workspace_->ipopt_kkt);
    attempts.push_back(result.final_attempt());
    if (!next_attempt_may_help(attempts.back())) break;
  }
  // The plan is the last attempt's; its summary counts the work of all of them.
  result.attempts = std::move(attempts);
  result.iterations = 0;
  result.solve_time_ms = result.function_time_ms = result.linear_solver_time_ms = 0.0;
  for (const SolveAttempt& a : result.attempts) {
    result.iterations += a.iterations;
    result.solve_time_ms += a.solve_time_ms;
    result.function_time_ms += a.function_time_ms;
    result.linear_solver_time_ms += a.linear_solver_time_ms;
  }
  return result;
}

PlanResult solve_plan(const PlanProblem& problem, const GuessTrajectory& guess,
                      const SolverOptions& options) {
  // Per thread because no caller owns solve_plan's Planner: without it each cold solve of a
  // pattern solved before costs ~9 % more instructions (bench_planner HS60Cold, callgrind).
  thread_local planner_detail::PlannerWorkspace workspace;
  return Planner(options, &workspace).solve(problem, guess);
}

namespace planner_detail {
namespace {
// The interior point's iteration limit: a start it has not solved by then goes to Ipopt,
// which ends with the status it has alone (bench planner_robustness; docs/results.md).
constexpr int kInteriorPointIterations = 150;
using Clock = std::chrono::steady_clock;
}  // namespace

void describe_iterate(const CollocationNlp& collocation, PlanResult* result) {
  result->trajectory = collocation.trajectory(result->z.data());
  result->max_defect = collocation.max_defect(result->z.data());
  result->max_violation = collocation.max_violation(result->z.data(), &result->most_violated);
  collocation.to_plan_layout(result);
}

PlanResult solve_with_interior_point(const NlpInstance& instance, const PlannerSettings& settings,
                                     bool verbose, kkt::LdlAnalyses& analyses) {
  const CollocationNlp& collocation = instance.nlp();
  InteriorPointOptions o;
  o.tolerance = settings.tolerance;
  o.max_iterations = std::min(settings.max_iterations, kInteriorPointIterations);
  o.verbose = verbose;
  if (instance.has_duals())
    o.warm_start = InteriorPointWarmStart{&instance.guess->z_lower, &instance.guess->z_upper,
                                          &instance.guess->lambda, instance.warm_start_mu()};
  const Clock::time_point start = Clock::now();
  const InteriorPointResult ip = solve_interior_point(collocation, instance.start, o, &analyses);
  PlanResult result;
  SolveAttempt& attempt = result.attempts.emplace_back();
  attempt.solver = NlpSolver::kInteriorPoint;
  attempt.linear_solver = LinearSolver::kLdl;
  attempt.message = to_string(ip.status);
  attempt.converged = ip.status == InteriorPointStatus::kConverged;
  attempt.iterations = ip.iterations;
  attempt.solve_time_ms = 1e3 * std::chrono::duration<double>(Clock::now() - start).count();
  attempt.function_time_ms = 1e3 * ip.callback_seconds;
  attempt.linear_solver_time_ms = 1e3 * ip.kkt_seconds;
  // The caller's own iteration limit ends the solve; the interior point's cap passes it on.
  const bool at_callers_limit = ip.status == InteriorPointStatus::kIterationLimit &&
                                o.max_iterations == settings.max_iterations;
  if (!attempt.converged && !at_callers_limit) return result;
  result.status = attempt.status = attempt.converged ? PlanStatus::kSolved : PlanStatus::kIterationLimit;
  result.objective = ip.objective;
  result.variables = collocation.variables();
  result.constraints = collocation.constraints();
  result.z = ip.z;
  result.z_lower = ip.z_lower;
  result.z_upper = ip.z_upper;
  result.lambda = ip.lambda;
  describe_iterate(collocation, &result);
  return result;
}

}  // namespace planner_detail
}  // namespace unthrottled
