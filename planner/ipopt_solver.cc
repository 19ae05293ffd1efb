// With ipopt_nlp.h the only file that knows Ipopt: the Planner's kept Ipopt applications and
// their options, and solve_plan().
#include <HSLLoader.h>
#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpUtils.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "unthrottled/planner/interior_point_detail.h"
#include "unthrottled/planner/ipopt_nlp.h"
#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/nlp_settings_detail.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"

// Ipopt 3.11 times each of its tasks (dozens per iteration) with CpuTime() and SysTime(),
// two getrusage system calls each, a share of a warm re-solve worth removing (strace -c of
// `plan`; docs/results.md). It has no option to switch this off (3.12's timing_statistics),
// and libipopt calls both through its PLT, so these definitions replace its own. The planner
// reports wall times only (PDSystemSolverTotal's wall clock, WallclockTime() is untouched);
// Ipopt's CPU time (its max_cpu_time limit, the CPU columns of print_timing_statistics)
// becomes the monotonic wall clock and its system time zero.
namespace Ipopt {
Number CpuTime() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
Number SysTime() { return 0.0; }
}  // namespace Ipopt

namespace unthrottled {
namespace {

using namespace ipopt_detail;  // NOLINT: the NLP of ipopt_nlp.h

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

// A warm start's barrier parameter starts at this multiple of the mean complementarity of
// its bound multipliers (NlpInstance::start_complementarity): the guided campaigns land as
// with the adaptive barrier (docs/results.md, `montecarlo` of the *_guided scenarios).
constexpr double kWarmStartMuFactor = 10.0;
using planner_detail::kColdStartMu;
using planner_detail::kMuMin;

// An Ipopt application with the options that do not change between solves: for cold starts
// the adaptive barrier parameter (Ipopt's quality-function oracle chooses mu at every
// iteration), for warm starts the monotone one from initial_mu. A start near the central
// path needs no search for mu (the oracle's section search costs instructions and saves no
// iteration: docs/results.md, callgrind of guided campaigns).
Ipopt::SmartPtr<Ipopt::IpoptApplication> new_application(const SolverOptions& options,
                                                          const std::string& linear_solver,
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
  if (linear_solver == "ldl") {
    use_kkt_ldl_as_ma27();
    o.SetStringValue("linear_solver", "ma27");
    o.SetStringValue("linear_system_scaling", "none");  // MC19 would need the HSL itself
  }
  if (linear_solver == "ldl" && options.kkt_pivot_floor <= 0.0) {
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
  if (linear_solver != "ldl") o.SetStringValue("linear_solver", "mumps");
  return app;
}

// The barrier parameter a solve starts from: a cold start's Ipopt default, a warm start's
// kWarmStartMuFactor x its complementarity (within [kMuMin, kColdStartMu]; a guess whose
// multipliers give no finite complementarity starts as a cold start would).
double initial_mu(const NlpInstance& instance, bool warm_start) {
  if (!warm_start) return kColdStartMu;
  const double mu = kWarmStartMuFactor * instance.start_complementarity();
  return std::isfinite(mu) ? std::clamp(mu, kMuMin, kColdStartMu) : kColdStartMu;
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

// What a result says of its final iterate z: the trajectory, the largest defect and
// violation, and everything in the plan layout.
void describe_iterate(const CollocationNlp& collocation, PlanResult* result) {
  result->trajectory = collocation.trajectory(result->z.data());
  result->max_defect = collocation.max_defect(result->z.data());
  result->max_violation = collocation.max_violation(result->z.data(), &result->most_violated);
  collocation.to_plan_layout(result);
}

// The interior point's iteration limit: a start it has not solved by then goes to Ipopt.
// Most starts Ipopt solves converge within it, and a failed attempt is cheap beside the Ipopt
// solve after it (planner_robustness min-time draws; docs/results.md).
constexpr int kInteriorPointIterations = 150;
// PlanResult::ipopt_status of a plan the interior point solved without Ipopt.
constexpr const char* kInteriorPointConverged = "INTERIOR_POINT_CONVERGED";
constexpr const char* kInteriorPointIterationLimit = "INTERIOR_POINT_MAXITER_EXCEEDED";

// The cold start of settings.nlp_solver "interior_point" (planner/interior_point_detail.h):
// the planner's own interior point on the same NLP, start and tolerances; nullopt for a warm
// start (Ipopt's). A converged solve is kSolved, one stopped by settings.max_iterations
// kIterationLimit; any other result is kFailed and carries the attempt's
// interior_point_status, iterations and times, for the Ipopt solve that follows.
std::optional<PlanResult> interior_point_solve(const PlanProblem& problem, const GuessTrajectory& guess,
                                               bool verbose) {
  const NlpInstance instance(problem, guess);
  if (instance.has_duals()) return std::nullopt;
  const CollocationNlp& collocation = instance.nlp();
  planner_detail::InteriorPointOptions o;
  o.tolerance = problem.settings.tolerance;
  o.max_iterations = std::min(problem.settings.max_iterations, kInteriorPointIterations);
  o.verbose = verbose;
  const Clock::time_point start = Clock::now();
  const planner_detail::InteriorPointResult ip = planner_detail::solve_interior_point(collocation, instance.start, o);
  PlanResult result;
  result.interior_point_status = planner_detail::to_string(ip.status);
  result.iterations = ip.iterations;
  result.solve_time_ms = 1e3 * std::chrono::duration<double>(Clock::now() - start).count();
  result.function_time_ms = 1e3 * ip.callback_seconds;
  result.linear_solver_time_ms = 1e3 * ip.kkt_seconds;
  const bool converged = ip.status == planner_detail::InteriorPointStatus::kConverged;
  // The caller's own iteration limit ends the solve; the interior point's cap passes it on.
  const bool at_callers_limit = ip.status == planner_detail::InteriorPointStatus::kIterationLimit &&
                                o.max_iterations == problem.settings.max_iterations;
  if (!converged && !at_callers_limit) return result;
  result.status = converged ? PlanStatus::kSolved : PlanStatus::kIterationLimit;
  result.ipopt_status = converged ? kInteriorPointConverged : kInteriorPointIterationLimit;
  result.nlp_solver = "interior_point";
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

}  // namespace

struct Planner::Kept {
  std::vector<KeptApplication> applications;  ///< at most one per linear solver and start
  int reused = 0;

  PlanResult solve(const PlanProblem& problem, const GuessTrajectory& guess,
                   const SolverOptions& options, const std::string& linear_solver);
};

PlanResult Planner::Kept::solve(const PlanProblem& problem, const GuessTrajectory& guess,
                                const SolverOptions& options, const std::string& linear_solver) {
  // Debian's sequential MUMPS (libmumps-seq) keeps global state and is not thread-safe:
  // solves on several threads (guided campaigns) take MUMPS one at a time.
  static std::mutex mumps_mutex;
  std::unique_lock<std::mutex> mumps_lock(mumps_mutex, std::defer_lock);
  if (linear_solver == "mumps") mumps_lock.lock();
  const NlpInstance instance(problem, guess);
  const CollocationNlp& collocation = instance.nlp();
  PlanResult result;
  result.variables = collocation.variables();
  result.constraints = collocation.constraints();
  const PlannerSettings& s = problem.settings;
  NlpStructure structure = instance.structure(linear_solver, s.limited_memory_hessian);
  const bool unscaled = !sets_scaling(options) && instance.unscaled_at_start(structure);
  const bool warm_start = instance.has_duals();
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
      result.ipopt_status = "INVALID_OPTION";
      return result;
    }
  }
  set_solve_options(*kept->app->Options(), s, warm_start, initial_mu(instance, warm_start), reuse,
                    options);
  // Not reusable until this solve returns with an iterate (a callback's exception, which
  // Ipopt rethrows, leaves the application as it was mid-solve); the NLP never keeps a
  // pointer to this solve's instance beyond it.
  kept->reusable = false;
  struct Detach {
    LandingNlp* nlp;
    ~Detach() { nlp->set_instance(nullptr, nullptr); }
  } detach{Ipopt::GetRawPtr(kept->nlp)};
  kept->nlp->set_instance(&instance, &result);
  struct PivotFloor {  // this solve's, on this thread, for MA27BD
    double previous = kkt::static_pivot_floor();
    explicit PivotFloor(double floor) { kkt::set_static_pivot_floor(floor); }
    ~PivotFloor() { kkt::set_static_pivot_floor(previous); }
  } pivot_floor{linear_solver == "ldl" ? options.kkt_pivot_floor : 0.0};
  const Clock::time_point start = Clock::now();
  const Ipopt::ApplicationReturnStatus status =
      reuse ? kept->app->ReOptimizeTNLP(kept->nlp) : kept->app->OptimizeTNLP(kept->nlp);
  result.solve_time_ms = 1e3 * std::chrono::duration<double>(Clock::now() - start).count();
  result.function_time_ms = 1e3 * kept->nlp->callback_seconds();
  if (reuse) ++reused;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = kept->app->Statistics(); Ipopt::IsValid(stats))
    result.iterations = stats->IterationCount();
  if (Ipopt::SmartPtr<Ipopt::IpoptData> data = kept->app->IpoptDataObject(); Ipopt::IsValid(data)) {
    Ipopt::TimingStatistics& timing = data->TimingStats();
    // The primal-dual (KKT) system solves: MUMPS factorizations, inertia corrections and
    // back solves (Ipopt 3.11 books MUMPS's numeric factorization under this task only).
    result.linear_solver_time_ms = 1e3 * timing.PDSystemSolverTotal().TotalWallclockTime();
  }
  kept->reusable = result.z.size() == collocation.variables();
  if (!kept->reusable) {
    // Ipopt stopped before it had an iterate (e.g. an invalid number at the start).
    if (result.ipopt_status.empty())
      result.ipopt_status = "application status " + std::to_string(static_cast<int>(status));
    result.status = PlanStatus::kFailed;
    result.z = instance.start;
  }
  describe_iterate(collocation, &result);
  return result;
}

Planner::Planner(SolverOptions options)
    : options_(std::move(options)), kept_(std::make_unique<Kept>()) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

int Planner::reused_solves() const { return kept_->reused; }

PlanResult Planner::solve(const PlanProblem& problem, const GuessTrajectory& guess) {
  const std::string& linear_solver = problem.settings.linear_solver;
  // The interior point solves cold starts with the exact Hessian; what it does not solve,
  // Ipopt solves from the same guess, and the result reports both runs' iterations and times.
  const std::string& nlp_solver = problem.settings.nlp_solver;
  if ((nlp_solver != "ipopt" && nlp_solver != "interior_point") ||
      (linear_solver != "ldl" && linear_solver != "mumps")) {
    PlanResult invalid;
    invalid.ipopt_status = "INVALID_OPTION";
    return invalid;
  }
  // What only Ipopt does: MUMPS, L-BFGS, its options and its KKT pivot floor.
  const bool ipopt_only = linear_solver != "ldl" || problem.settings.limited_memory_hessian ||
                          !options_.output_file.empty() || !options_.string_options.empty() ||
                          !options_.numeric_options.empty() || !options_.integer_options.empty() ||
                          options_.kkt_pivot_floor > 0.0;
  std::optional<PlanResult> own;
  if (nlp_solver == "interior_point" && !ipopt_only) own = interior_point_solve(problem, guess, options_.verbose);
  if (own && own->status != PlanStatus::kFailed) return *std::move(own);
  PlanResult r = solve_with_ipopt(problem, guess, linear_solver);
  if (own) {
    r.interior_point_status = own->interior_point_status;
    r.iterations += own->iterations;
    r.solve_time_ms += own->solve_time_ms;
    r.function_time_ms += own->function_time_ms;
    r.linear_solver_time_ms += own->linear_solver_time_ms;
  }
  return r;
}

PlanResult Planner::solve_with_ipopt(const PlanProblem& problem, const GuessTrajectory& guess,
                                     const std::string& linear_solver) {
  PlanResult r = kept_->solve(problem, guess, options_, linear_solver);
  // Statuses the linear solver cannot have caused: success, options, the caller's own
  // bounds on the work, and a start Ipopt could not even evaluate.
  const bool ldl_may_be_at_fault =
      options_.mumps_fallback && linear_solver == "ldl" && r.iterations > 0 && r.ipopt_status != "SUCCESS" &&
      r.status != PlanStatus::kIterationLimit && r.ipopt_status != "INVALID_OPTION";
  if (!ldl_may_be_at_fault) return r;
  // Without pivoting the LDL^T can misjudge the inertia near a solution, and Ipopt then
  // regularizes until it stalls at an acceptable point where MUMPS converges with no
  // regularization. Then MUMPS solves the problem again from the same guess; the times and
  // iterations of both runs are reported.
  ++kkt::ma27_counters().mumps_fallbacks;
  PlanResult m = kept_->solve(problem, guess, options_, "mumps");
  m.iterations += r.iterations;
  m.solve_time_ms += r.solve_time_ms;
  m.function_time_ms += r.function_time_ms;
  m.linear_solver_time_ms += r.linear_solver_time_ms;
  return m;
}

PlanResult solve_plan(const PlanProblem& problem, const GuessTrajectory& guess,
                      const SolverOptions& options) {
  return Planner(options).solve(problem, guess);
}

}  // namespace unthrottled
