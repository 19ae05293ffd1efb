// Solving the landing problem (plan_problem.h, transcription.h): the solver options, the
// policy of attempts and the Planner that runs it (solve.cc), and the initial guesses that
// do not need the controller (straight line; previous plans).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/planner/spatial_plan.h"

namespace unthrottled {

namespace planner_detail {
class IpoptSolver;       // solvers_detail.h
struct PlannerWorkspace;
struct NlpInstance;      // nlp_instance_detail.h
}

/// How the solvers run, beside the problem's settings. Output goes to the terminal only when
/// verbose (the interior point's iteration log, Ipopt's at print_level 5; else nothing and no
/// banner). Ipopt options (output_file, which additionally receives file_print_level output,
/// and the extra options) and kkt_pivot_floor configure Ipopt: with any of them set, cold
/// starts are solved by Ipopt whatever settings.nlp_solver says (attempt_policy()).
struct SolverOptions {
  bool verbose = false;
  std::string output_file;
  int file_print_level = 5;
  std::vector<std::pair<std::string, std::string>> string_options;  ///< extra Ipopt options
  std::vector<std::pair<std::string, double>> numeric_options;
  std::vector<std::pair<std::string, int>> integer_options;
  /// A failed Ipopt solve on ldl (not at the iteration limit) is solved again by Ipopt on
  /// MUMPS from the same guess (attempt_policy()).
  bool mumps_fallback = true;
  /// ldl's static pivot floor during Ipopt's solve (kkt::Ma27Context; 0: none).
  /// With a floor the LDL^T reports the inertia of the unregularized KKT matrices as a
  /// pivoting solver does, and Ipopt keeps its default regularization options.
  double kkt_pivot_floor = 0.0;
  /// Called with every KKT matrix ldl factors for Ipopt (ldl_report.h); configures nothing.
  KktObserver kkt_observer;
  /// Who solves a warm start (a guess with multipliers) first: Ipopt (the default), or the
  /// interior point from the guess's multipliers, Ipopt where it fails (attempt_policy()).
  NlpSolver warm_start_solver = NlpSolver::kIpopt;

  /// Whether any option above is Ipopt's own (then only Ipopt honours it).
  bool configures_ipopt() const;
};

/// One solver on one KKT factorization.
struct SolverChoice {
  NlpSolver solver = NlpSolver::kIpopt;
  LinearSolver linear_solver = LinearSolver::kLdl;
  bool operator==(const SolverChoice&) const = default;
};

/// The solvers a plan tries, in order, each from the same guess; the next runs only where
/// the one before failed in a way it may mend (next_attempt_may_help()):
///  1. the interior point on ldl, when settings.nlp_solver (for a cold start) or
///     options.warm_start_solver (for a warm start: multipliers in the guess) is
///     kInteriorPoint, the linear solver ldl, the Hessian exact and no Ipopt option set:
///     what the interior point does not do is Ipopt's;
///  2. Ipopt on settings.linear_solver;
///  3. Ipopt on MUMPS after Ipopt on ldl, if options.mumps_fallback.
std::vector<SolverChoice> attempt_policy(const PlannerSettings& settings,
                                         const SolverOptions& options, bool warm_start);

/// Whether the next attempt of the policy runs after this one: not after a converged
/// solve or the caller's own iteration limit; after the interior point's failures (Ipopt
/// regularizes and restores where it cannot); after an Ipopt failure on ldl only if Ipopt
/// got as far as an iterate (an unpivoted LDL^T can misjudge the inertia near a solution and
/// stall Ipopt where MUMPS converges; it cannot cause a start Ipopt could not evaluate).
bool next_attempt_may_help(const SolveAttempt& attempt);

/// Solves the problem from `guess` (GuessTrajectory samples, or its raw iterate and
/// multipliers for a warm start) by the attempts of attempt_policy(); the result is the last
/// attempt's, its summary lists every attempt: a Planner for this solve alone, with this
/// thread's memo of pattern analyses (the plan is the same without). Infeasibility,
/// iteration limits and solver failures are reported in PlanResult::status, never thrown.
/// Throws std::invalid_argument for a problem the transcription cannot build (see
/// Transcription) or an empty guess.
PlanResult solve_plan(const PlanProblem& problem, const GuessTrajectory& guess,
                      const SolverOptions& options = {});

/// Solves problems one after another (the re-plans of guidance, campaigns over one
/// scenario), keeping between solves of the same structure an Ipopt application for cold
/// starts and one for warm starts (with multipliers: a monotone barrier parameter from the
/// start's complementarity, ipopt_solver.cc), each with its options, its NLP spaces, its
/// algorithm objects and the KKT analysis (Ipopt's ReOptimizeTNLP with
/// warm_start_same_structure). The same structure: the same linear
/// solver, Hessian choice, Jacobian and Hessian sparsity, the same fixed, bounded and free
/// variables, equality and inequality rows, and no NLP scaling at either start (Ipopt's
/// gradient-based scaling is identity when no gradient at the start exceeds 100; it is
/// computed once per application, so only identity scaling can be carried over). Any other
/// problem gets a new application. Each result is the one solve_plan() gives for the same
/// problem and guess: every iterate of Ipopt depends only on the problem, the guess and the
/// options. Not thread-safe: one thread at a time solves on a Planner (any thread: its
/// options, caches and counters are its own: test PlannerConcurrency).
class Planner {
 public:
  explicit Planner(SolverOptions options = {});
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  /// As solve_plan(problem, guess, options).
  PlanResult solve(const PlanProblem& problem, const GuessTrajectory& guess);
  /// The spatial lander's problem (spatial_plan.h, spatial_transcription.h) by the same
  /// attempts on the same solvers.
  spatial::PlanResult solve(const spatial::PlanProblem& problem, const spatial::GuessTrajectory& guess);
  /// Solves that reused a kept application (for tests and benchmarks).
  int reused_solves() const;

 private:
  friend PlanResult solve_plan(const PlanProblem&, const GuessTrajectory&, const SolverOptions&);
  /// A Planner whose pattern analyses are `workspace`'s (solve_plan's).
  Planner(SolverOptions options, planner_detail::PlannerWorkspace* workspace);
  /// The attempts of attempt_policy() on one instance; the summary totals over them.
  PlanResult solve_instance(const planner_detail::NlpInstance& instance, const PlannerSettings& settings);

  SolverOptions options_;
  std::unique_ptr<planner_detail::IpoptSolver> ipopt_;
  std::unique_ptr<planner_detail::PlannerWorkspace> own_workspace_;  ///< null: not its own
  planner_detail::PlannerWorkspace* workspace_;
};

/// As solve_plan for the spatial lander.
spatial::PlanResult solve_plan(const spatial::PlanProblem& problem, const spatial::GuessTrajectory& guess,
                               const SolverOptions& options = {});

/// x linear in time from x(0) to the touchdown target (position), constant velocity,
/// hover inputs; duration settings.tf_guess, or the middle of [tf_min, tf_max] if 0.
/// Constant-thrust problems; a motor problem starts from ignition_guess (motor_phase.h).
GuessTrajectory straight_line_guess(const PlanProblem& problem);

/// A previous result as a warm start: its samples and its raw iterate and multipliers
/// (used as such when the layout matches, i.e. same transcription and N).
GuessTrajectory warm_start_guess(const PlanResult& previous);

}  // namespace unthrottled
