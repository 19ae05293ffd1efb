// With ipopt_nlp_detail.h the only file that knows Ipopt: the kept Ipopt applications of
// IpoptSolver (solvers_detail.h) and their options.
#include <HSLLoader.h>
#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "unthrottled/planner/ipopt_nlp_detail.h"
#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/nlp_settings_detail.h"
#include "unthrottled/planner/solvers_detail.h"

namespace unthrottled::planner_detail {
namespace {

using ipopt_detail::Clock;
using ipopt_detail::LandingNlp;

// Ipopt's MA27 interface calls MA27 through its HSL loader; give the loader the entry points
// of planner/kkt (AMD + sparse LDL^T) instead of letting it look for a libhsl.so.
void use_kkt_ldl_as_ma27() {
  static std::once_flag once;
  std::call_once(once, [] {
    LSL_setMA27(unthrottled_ma27ad, unthrottled_ma27bd, unthrottled_ma27cd, unthrottled_ma27id);
  });
}

// Whether the caller's options touch the NLP scaling (then no application is reused: the
// identity test above is that of the default scaling).
bool sets_scaling(const SolverOptions& options) {
  auto scaling = [](const std::string& name) { return name.rfind("nlp_scaling", 0) == 0; };
  for (const auto& o : options.string_options) if (scaling(o.first)) return true;
  for (const auto& o : options.numeric_options) if (scaling(o.first)) return true;
  for (const auto& o : options.integer_options) if (scaling(o.first)) return true;
  return false;
}

using planner_detail::kColdStartMu;

// An Ipopt application with the options that do not change between solves: for cold starts
// the adaptive barrier parameter (Ipopt's quality-function oracle chooses mu at every
// iteration), for warm starts the monotone one from NlpInstance::warm_start_mu(). A start
// near the central path needs no search for mu (the oracle's section search costs
// instructions and saves no iteration: docs/results.md, callgrind of guided campaigns).
Ipopt::SmartPtr<Ipopt::IpoptApplication> new_application(const SolverOptions& options,
                                                          LinearSolver linear_solver,
                                                          bool limited_memory, bool warm_start) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(true);
  Ipopt::OptionsList& o = *app->Options();
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", options.verbose ? 5 : 0);
  if (!options.output_file.empty()) {
    o.SetStringValue("output_file", options.output_file);
    o.SetIntegerValue("file_print_level", options.file_print_level);
  }
  o.SetNumericValue("constr_viol_tol", planner_detail::kConstraintViolationTolerance);
  o.SetNumericValue("bound_relax_factor", planner_detail::kBoundRelaxFactor);
  o.SetStringValue("mu_strategy", warm_start ? "monotone" : "adaptive");
  if (limited_memory) o.SetStringValue("hessian_approximation", "limited-memory");
  if (linear_solver == LinearSolver::kLdl) {
    use_kkt_ldl_as_ma27();
    o.SetStringValue("linear_solver", "ma27");
    o.SetStringValue("linear_system_scaling", "none");  // MC19 would need the HSL itself
  }
  if (linear_solver == LinearSolver::kLdl && options.kkt_pivot_floor <= 0.0) {
    // Without a pivot floor the LDL^T does not pivot: a row with a zero diagonal that AMD orders before all of its
    // neighbours (defect rows, Hessian-free states) is a zero pivot, reported as singular,
    // and Ipopt refactorizes with a regularization delta_x. Any tiny one removes these
    // structural zeros; Ipopt's first try, 1e-4, damps the steps for several iterations of a
    // warm start (bench_planner's warm re-solves; docs/results.md). A permanent delta_c
    // (perturb_always_cd) would avoid most zero pivots but moves the solution of flat problems.
    o.SetNumericValue("first_hessian_perturbation", planner_detail::kFirstHessianPerturbation);
    // Ipopt's least-squares estimate of the constraint multipliers (which planner/kkt
    // factors in CAMD's order) is kept only up to this max-norm, else Ipopt starts from zero:
    // on the nominal landings a larger estimate lengthens the path (bench_planner iterations,
    // planner_robustness statuses; docs/results.md).
    o.SetNumericValue("constr_mult_init_max", planner_detail::kMultiplierStartMax);
  }
  if (linear_solver == LinearSolver::kMumps) o.SetStringValue("linear_solver", "mumps");
  return app;
}

// The options of one solve. Each is set on every solve, so a kept application carries none
// over from the previous one.
void set_solve_options(Ipopt::OptionsList& o, const PlannerSettings& s, bool warm_start,
                       double mu_init, bool same_structure, const SolverOptions& options) {
  o.SetStringValue("warm_start_same_structure", same_structure ? "yes" : "no");
  o.SetIntegerValue("max_iter", s.max_iterations);
  o.SetNumericValue("tol", s.tolerance);
  o.SetStringValue("warm_start_init_point", warm_start ? "yes" : "no");
  // A warm start stays where it is: variables, the slacks of the inequality rows and the
  // multipliers are moved at most 1e-9 inside their bounds (Ipopt's slack push of 1e-3 moves
  // a converged plan's active rows off their bounds and costs an iteration: bench_planner's
  // warm re-solve, docs/results.md).
  o.SetNumericValue("warm_start_bound_push", 1e-9);
  o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
  o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
  o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  o.SetNumericValue("mu_init", mu_init);
  for (const auto& [name, value] : options.string_options) o.SetStringValue(name, value);
  for (const auto& [name, value] : options.numeric_options) o.SetNumericValue(name, value);
  for (const auto& [name, value] : options.integer_options) o.SetIntegerValue(name, value);
}

// An application with its NLP, and the structure it was built for (reusable only if
// `unscaled`: its scaling, fixed at its first solve, was the identity).
struct KeptApplication {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<LandingNlp> nlp;
  NlpStructure structure;
  bool unscaled = false;
  bool reusable = false;  ///< its last solve got as far as an iterate
  bool warm_start = false;  ///< the starts it solves from (new_application)
};

}  // namespace

struct IpoptSolver::Applications {
  std::vector<KeptApplication> kept;  ///< at most one per linear solver and start
};

IpoptSolver::IpoptSolver() : applications_(std::make_unique<Applications>()) {}
IpoptSolver::~IpoptSolver() = default;

PlanResult IpoptSolver::solve(const NlpInstance& instance, const PlannerSettings& s,
                              const SolverOptions& options, LinearSolver linear_solver,
                              kkt::Ma27Analyses& analyses) {
  // Debian's sequential MUMPS (libmumps-seq) keeps global state and is not thread-safe:
  // solves on several threads (guided campaigns) take MUMPS one at a time.
  static std::mutex mumps_mutex;
  std::unique_lock<std::mutex> mumps_lock(mumps_mutex, std::defer_lock);
  if (linear_solver == LinearSolver::kMumps) mumps_lock.lock();
  const CollocationNlp& collocation = instance.nlp();
  PlanResult result;
  SolveAttempt& attempt = result.attempts.emplace_back();
  attempt.solver = NlpSolver::kIpopt;
  attempt.linear_solver = linear_solver;
  result.variables = collocation.variables();
  result.constraints = collocation.constraints();
  NlpStructure structure = instance.structure(linear_solver, s.limited_memory_hessian);
  const bool unscaled = !sets_scaling(options) && instance.unscaled_at_start(structure);
  const bool warm_start = instance.has_duals();
  std::vector<KeptApplication>& applications = applications_->kept;
  auto kept = std::find_if(applications.begin(), applications.end(), [&](const KeptApplication& k) {
    return k.structure.linear_solver == linear_solver && k.warm_start == warm_start;
  });
  const bool reuse = kept != applications.end() && kept->reusable && kept->unscaled && unscaled &&
                     kept->structure == structure;
  if (!reuse) {
    if (kept == applications.end()) kept = applications.insert(applications.end(), KeptApplication{});
    *kept = KeptApplication{};
    kept->app = new_application(options, linear_solver, s.limited_memory_hessian, warm_start);
    kept->warm_start = warm_start;
    kept->nlp = new LandingNlp;
    kept->structure = std::move(structure);
    kept->unscaled = unscaled;
    if (kept->app->Initialize() != Ipopt::Solve_Succeeded) {
      applications.erase(kept);
      attempt.message = "INVALID_OPTION";
      return result;
    }
  }
  const double mu_init = warm_start ? instance.warm_start_mu() : kColdStartMu;
  set_solve_options(*kept->app->Options(), s, warm_start, mu_init, reuse, options);
  // Not reusable until this solve returns with an iterate (a callback's exception, which
  // Ipopt rethrows, leaves the application as it was mid-solve); the NLP never keeps a
  // pointer to this solve's instance beyond it.
  kept->reusable = false;
  struct Detach {
    LandingNlp* nlp;
    ~Detach() { nlp->set_instance(nullptr, nullptr); }
  } detach{Ipopt::GetRawPtr(kept->nlp)};
  kept->nlp->set_instance(&instance, &result);
  const kkt::Ma27Scope ldl_context(
      {&analyses, linear_solver == LinearSolver::kLdl ? options.kkt_pivot_floor : 0.0,
       &options.kkt_observer, &attempt.kkt});
  const Clock::time_point start = Clock::now();
  const Ipopt::ApplicationReturnStatus status =
      reuse ? kept->app->ReOptimizeTNLP(kept->nlp) : kept->app->OptimizeTNLP(kept->nlp);
  attempt.solve_time_ms = 1e3 * std::chrono::duration<double>(Clock::now() - start).count();
  attempt.function_time_ms = 1e3 * kept->nlp->callback_seconds();
  if (reuse) ++reused_;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = kept->app->Statistics(); Ipopt::IsValid(stats))
    attempt.iterations = stats->IterationCount();
  if (Ipopt::SmartPtr<Ipopt::IpoptData> data = kept->app->IpoptDataObject(); Ipopt::IsValid(data)) {
    Ipopt::TimingStatistics& timing = data->TimingStats();
    // The primal-dual (KKT) system solves: MUMPS factorizations, inertia corrections and
    // back solves (Ipopt 3.11 books MUMPS's numeric factorization under this task only).
    attempt.linear_solver_time_ms = 1e3 * timing.PDSystemSolverTotal().TotalWallclockTime();
  }
  kept->reusable = result.z.size() == collocation.variables();
  if (!kept->reusable) {
    // Ipopt stopped before it had an iterate (e.g. an invalid number at the start).
    if (attempt.message.empty())
      attempt.message = "application status " + std::to_string(static_cast<int>(status));
    result.status = PlanStatus::kFailed;
    result.z = instance.start;
  }
  attempt.status = result.status;
  describe_iterate(collocation, &result);
  return result;
}

}  // namespace unthrottled::planner_detail
