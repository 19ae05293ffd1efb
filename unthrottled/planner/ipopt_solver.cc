// The only file that knows Ipopt: the Transcription as an Ipopt::TNLP, and solve_plan().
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

#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"

namespace unthrottled {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using Clock = std::chrono::steady_clock;

const char* solver_return_name(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS: return "SUCCESS";
    case Ipopt::MAXITER_EXCEEDED: return "MAXITER_EXCEEDED";
    case Ipopt::CPUTIME_EXCEEDED: return "CPUTIME_EXCEEDED";
    case Ipopt::STOP_AT_TINY_STEP: return "STOP_AT_TINY_STEP";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "STOP_AT_ACCEPTABLE_POINT";
    case Ipopt::LOCAL_INFEASIBILITY: return "LOCAL_INFEASIBILITY";
    case Ipopt::USER_REQUESTED_STOP: return "USER_REQUESTED_STOP";
    case Ipopt::FEASIBLE_POINT_FOUND: return "FEASIBLE_POINT_FOUND";
    case Ipopt::DIVERGING_ITERATES: return "DIVERGING_ITERATES";
    case Ipopt::RESTORATION_FAILURE: return "RESTORATION_FAILURE";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "ERROR_IN_STEP_COMPUTATION";
    case Ipopt::INVALID_NUMBER_DETECTED: return "INVALID_NUMBER_DETECTED";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "TOO_FEW_DEGREES_OF_FREEDOM";
    case Ipopt::INVALID_OPTION: return "INVALID_OPTION";
    case Ipopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case Ipopt::INTERNAL_ERROR: return "INTERNAL_ERROR";
    default: return "UNASSIGNED";
  }
}

PlanStatus plan_status(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS: return PlanStatus::kSolved;
    case Ipopt::LOCAL_INFEASIBILITY: return PlanStatus::kInfeasible;
    case Ipopt::MAXITER_EXCEEDED:
    case Ipopt::CPUTIME_EXCEEDED: return PlanStatus::kIterationLimit;
    default: return PlanStatus::kFailed;
  }
}

// Ipopt's MA27 interface calls MA27 through its HSL loader; give the loader the entry points
// of planner/kkt (AMD + sparse LDL^T) instead of letting it look for a libhsl.so.
void use_kkt_ldl_as_ma27() {
  static std::once_flag once;
  std::call_once(once, [] {
    LSL_setMA27(unthrottled_ma27ad, unthrottled_ma27bd, unthrottled_ma27cd, unthrottled_ma27id);
  });
}

class LandingNlp : public Ipopt::TNLP {
 public:
  LandingNlp(const Transcription& transcription, const GuessTrajectory& guess, PlanResult* result)
      : tr_(transcription), guess_(guess), result_(result) {
    start_ = tr_.initial_point(guess);
    tr_.variable_bounds(&z_lower_, &z_upper_);
    tr_.constraint_bounds(&g_lower_, &g_upper_);
    // A start outside the bounds would only be pushed in by Ipopt; clip it here so the
    // derivative checker and the first iterate see a point the model is meant for.
    start_ = start_.cwiseMax(z_lower_).cwiseMin(z_upper_);
  }

  bool has_duals() const {
    return guess_.z.size() == tr_.variables() && guess_.z_lower.size() == tr_.variables() &&
           guess_.z_upper.size() == tr_.variables() && guess_.lambda.size() == tr_.constraints();
  }
  double callback_seconds() const { return callback_seconds_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = tr_.variables();
    m = tr_.constraints();
    nnz_jac_g = tr_.jacobian_nonzeros();
    nnz_h_lag = tr_.hessian_nonzeros();
    index_style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::copy_n(z_lower_.data(), n, x_l);
    std::copy_n(z_upper_.data(), n, x_u);
    std::copy_n(g_lower_.data(), m, g_l);
    std::copy_n(g_upper_.data(), m, g_u);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy_n(start_.data(), n, x);
    if (init_z) {
      if (!has_duals()) return false;
      std::copy_n(guess_.z_lower.data(), n, z_L);
      std::copy_n(guess_.z_upper.data(), n, z_U);
    }
    if (init_lambda) {
      if (!has_duals()) return false;
      std::copy_n(guess_.lambda.data(), m, lambda);
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    const Timer timer(&callback_seconds_);
    obj_value = tr_.objective(x);
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    const Timer timer(&callback_seconds_);
    tr_.objective_gradient(x, grad_f);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index, Number* g) override {
    const Timer timer(&callback_seconds_);
    tr_.constraint_values(x, g, &points_at(n, x, new_x, false));
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    const Timer timer(&callback_seconds_);
    if (values == nullptr) tr_.jacobian_structure(iRow, jCol);
    else tr_.jacobian_values(x, values, &points_at(n, x, new_x, true));
    return true;
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index, const Number* lambda,
              bool, Index, Index* iRow, Index* jCol, Number* values) override {
    const Timer timer(&callback_seconds_);
    if (values == nullptr) tr_.hessian_structure(iRow, jCol);
    else tr_.hessian_values(x, obj_factor, lambda, values, &points_at(n, x, new_x, true));
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result_->status = plan_status(status);
    result_->ipopt_status = solver_return_name(status);
    result_->objective = obj_value;
    result_->z = Eigen::Map<const Eigen::VectorXd>(x, n);
    result_->z_lower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    result_->z_upper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    result_->lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

 private:
  struct Timer {
    explicit Timer(double* total) : total_(total), start_(Clock::now()) {}
    ~Timer() { *total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
    double* total_;
    Clock::time_point start_;
  };

  // The dynamics at the points of iterate x, evaluated once per iterate for the
  // constraints, their Jacobian and the Hessian (with the Jacobian blocks if asked).
  const PointValues& points_at(Index n, const Number* x, bool new_x, bool jacobian) {
    const bool same_x = !new_x && points_valid_ && std::equal(x, x + n, points_x_.data());
    if (!same_x) {
      points_x_.assign(x, x + n);
      points_valid_ = true;
      tr_.evaluate_points(x, jacobian, &points_);
    } else if (jacobian && points_.jacobian.empty()) {
      tr_.evaluate_points(x, true, &points_);
    }
    return points_;
  }

  const Transcription& tr_;
  const GuessTrajectory& guess_;
  PlanResult* result_;
  PointValues points_;
  std::vector<double> points_x_;
  bool points_valid_ = false;
  Eigen::VectorXd start_, z_lower_, z_upper_, g_lower_, g_upper_;
  double callback_seconds_ = 0.0;
};

PlanResult solve_with(const PlanProblem& problem, const GuessTrajectory& guess,
                      const SolverOptions& options, const std::string& linear_solver) {
  // Debian's sequential MUMPS (libmumps-seq) keeps global state and is not thread-safe:
  // solves on several threads (guided campaigns) take MUMPS one at a time.
  static std::mutex mumps_mutex;
  std::unique_lock<std::mutex> mumps_lock(mumps_mutex, std::defer_lock);
  if (linear_solver == "mumps") mumps_lock.lock();
  const Transcription transcription(problem);
  PlanResult result;
  result.variables = transcription.variables();
  result.constraints = transcription.constraints();
  Ipopt::SmartPtr<LandingNlp> nlp = new LandingNlp(transcription, guess, &result);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(true);
  Ipopt::OptionsList& o = *app->Options();
  const PlannerSettings& s = problem.settings;
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", options.verbose ? 5 : 0);
  if (!options.output_file.empty()) {
    o.SetStringValue("output_file", options.output_file);
    o.SetIntegerValue("file_print_level", options.file_print_level);
  }
  o.SetIntegerValue("max_iter", s.max_iterations);
  o.SetNumericValue("tol", s.tolerance);
  o.SetNumericValue("constr_viol_tol", 1e-10);
  // Ipopt relaxes bounds by this factor; 1e-10 keeps every inequality within 1e-8.
  o.SetNumericValue("bound_relax_factor", 1e-10);
  o.SetStringValue("mu_strategy", "adaptive");
  if (s.limited_memory_hessian) o.SetStringValue("hessian_approximation", "limited-memory");
  if (nlp->has_duals()) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-9);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
    o.SetNumericValue("mu_init", 1e-6);
  }
  if (linear_solver == "ldl") {
    use_kkt_ldl_as_ma27();
    o.SetStringValue("linear_solver", "ma27");
    o.SetStringValue("linear_system_scaling", "none");  // MC19 would need the HSL itself
    // The LDL^T does not pivot: a row with a zero diagonal that AMD orders before all of its
    // neighbours (defect rows, Hessian-free states) is a zero pivot, reported as singular,
    // and Ipopt refactorizes with a regularization delta_x. Any tiny one removes these
    // structural zeros; Ipopt's first try, 1e-4, damps the steps for several iterations (a
    // warm start took 10 instead of MUMPS's 2). A permanent delta_c (perturb_always_cd)
    // would avoid most zero pivots but moves the solution of flat problems by up to 1e-2.
    o.SetNumericValue("first_hessian_perturbation", 1e-8);
    // Ipopt's least-squares estimate of the constraint multipliers (which planner/kkt
    // factors in CAMD's order) is kept only up to this max-norm, else Ipopt starts from zero.
    // Measured: on the nominal landings the estimate exceeds 100 and lengthens the path
    // (iterations min-effort / paper HS60 / HS200: 53 / 33 / 53 kept, 42 / 29 / 39 dropped);
    // over 150 random landings dropping it above 100 changes the objective agreement with
    // MUMPS by one draw (same 76 -> 75, MUMPS lower 25 -> 26) and no status.
    o.SetNumericValue("constr_mult_init_max", 100.0);
  } else if (linear_solver == "mumps") {
    o.SetStringValue("linear_solver", "mumps");
  } else {
    result.ipopt_status = "INVALID_OPTION";
    return result;
  }
  for (const auto& [name, value] : options.string_options) o.SetStringValue(name, value);
  for (const auto& [name, value] : options.numeric_options) o.SetNumericValue(name, value);
  for (const auto& [name, value] : options.integer_options) o.SetIntegerValue(name, value);

  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.ipopt_status = "INVALID_OPTION";
    return result;
  }
  const Clock::time_point start = Clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.solve_time_ms = 1e3 * std::chrono::duration<double>(Clock::now() - start).count();
  result.function_time_ms = 1e3 * nlp->callback_seconds();
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
    result.iterations = stats->IterationCount();
  if (Ipopt::SmartPtr<Ipopt::IpoptData> data = app->IpoptDataObject(); Ipopt::IsValid(data)) {
    Ipopt::TimingStatistics& timing = data->TimingStats();
    // The primal-dual (KKT) system solves: MUMPS factorizations, inertia corrections and
    // back solves (Ipopt 3.11 books MUMPS's numeric factorization under this task only).
    result.linear_solver_time_ms = 1e3 * timing.PDSystemSolverTotal().TotalWallclockTime();
  }
  if (result.z.size() != transcription.variables()) {
    // Ipopt stopped before it had an iterate (e.g. an invalid number at the start).
    if (result.ipopt_status.empty())
      result.ipopt_status = "application status " + std::to_string(static_cast<int>(status));
    result.status = PlanStatus::kFailed;
    result.z = transcription.initial_point(guess);
  }
  result.trajectory = transcription.trajectory(result.z.data());
  result.max_defect = transcription.max_defect(result.z.data());
  result.max_violation = transcription.max_violation(result.z.data(), &result.most_violated);
  return result;
}

}  // namespace

PlanResult solve_plan(const PlanProblem& problem, const GuessTrajectory& guess,
                      const SolverOptions& options) {
  const std::string& linear_solver = problem.settings.linear_solver;
  PlanResult r = solve_with(problem, guess, options, linear_solver);
  // Statuses the linear solver cannot have caused: success, options, the caller's own
  // bounds on the work, and a start Ipopt could not even evaluate.
  const bool ldl_may_be_at_fault =
      linear_solver == "ldl" && r.iterations > 0 && r.ipopt_status != "SUCCESS" &&
      r.status != PlanStatus::kIterationLimit && r.ipopt_status != "INVALID_OPTION";
  if (!ldl_may_be_at_fault) return r;
  // Without pivoting the LDL^T can misjudge the inertia near a solution, and Ipopt then
  // regularizes until it stalls (seen: a vertical motor descent ended at an acceptable
  // point, inf_du 6e-9 with delta_x ~ 1e-5, where MUMPS converges with no regularization).
  // Then MUMPS solves the problem again from the same guess; the times and iterations of
  // both runs are reported.
  ++kkt::ma27_counters().mumps_fallbacks;
  PlanResult m = solve_with(problem, guess, options, "mumps");
  m.iterations += r.iterations;
  m.solve_time_ms += r.solve_time_ms;
  m.function_time_ms += r.function_time_ms;
  m.linear_solver_time_ms += r.linear_solver_time_ms;
  return m;
}

}  // namespace unthrottled
