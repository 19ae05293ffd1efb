// Planner speed: the min-time paper landing (scenarios/paper_landing_min_time.yaml),
// Hermite-Simpson, N = 60 from the LQR-flight guess (cold) and from the previous solution
// with its multipliers (warm: a new Ipopt application per solve; warm kept: one Planner
// over all solves), and N = 200 cold; and the fixed-time minimum-effort landing posed
// identically in PSOPT (scenarios/paper_landing_min_effort.yaml, straight-line guess), each
// with Ipopt alone (nlp_solver ipopt). Counters: Ipopt iterations, ms per iteration, and
// where the time goes: our callbacks (function, Jacobian, Hessian evaluations), the KKT
// solves and the rest of Ipopt; with the default KKT solver (ldl, planner/kkt) also
// factorizations, zero pivots (each one costs Ipopt a regularized refactorization), factor
// and back-solve ms. *Mumps: the same with MUMPS. *InteriorPoint: the same cold starts with
// the default nlp_solver interior_point (the planner's own interior point; its callbacks_ms
// and kkt_solve_ms are its own timers).
// Wall times on a shared machine are noisy: compare CPU medians, and callgrind.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/planner/planner.h"
#include "plan_counters.h"

namespace unthrottled {
namespace {

using bench::report;

struct PaperCase {
  PlanProblem problem;
  GuessTrajectory lqr_guess;
};

// form: the Hermite-Simpson form solved (none: the scenario's).
using Form = std::optional<HermiteSimpsonForm>;
PaperCase paper_case(int segments, LinearSolver linear_solver, Form form = std::nullopt) {
  const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_min_time.yaml");
  PaperCase c{scenario_plan_problem(s), scenario_lqr_guess(s)};
  c.problem.settings.segments = segments;
  if (form) c.problem.settings.hermite_simpson_form = *form;
  c.problem.settings.linear_solver = linear_solver;
  c.problem.settings.nlp_solver = NlpSolver::kIpopt;
  return c;
}

// KKT_PIVOT_FLOOR=F in the environment: ldl's static pivot floor (SolverOptions).
SolverOptions timed_options() {
  SolverOptions o;
  o.string_options = {{"print_timing_statistics", "yes"}};
  if (const char* floor = std::getenv("KKT_PIVOT_FLOOR")) o.kkt_pivot_floor = std::atof(floor);
  return o;
}

void run_cold(benchmark::State& state, int segments, LinearSolver linear_solver,
              Form form = std::nullopt) {
  const PaperCase c = paper_case(segments, linear_solver, form);
  const SolverOptions options = timed_options();
  PlanResult r;
  for (auto _ : state) {
    r = solve_plan(c.problem, c.lqr_guess, options);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r);
}

void run_warm(benchmark::State& state, LinearSolver linear_solver) {
  const PaperCase c = paper_case(60, linear_solver);
  const SolverOptions options = timed_options();
  const PlanResult previous = solve_plan(c.problem, c.lqr_guess, options);
  const GuessTrajectory warm = warm_start_guess(previous);
  PlanResult r;
  for (auto _ : state) {
    r = solve_plan(c.problem, warm, options);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r);
}

// The same warm re-solve with one Planner kept over all solves (as guidance re-plans): the
// Ipopt application, its spaces and algorithm objects are reused (ReOptimizeTNLP).
void run_warm_kept(benchmark::State& state, Form form = std::nullopt) {
  const PaperCase c = paper_case(60, LinearSolver::kLdl, form);
  Planner planner(timed_options());
  const GuessTrajectory warm = warm_start_guess(planner.solve(c.problem, c.lqr_guess));
  PlanResult r;
  for (auto _ : state) {
    r = planner.solve(c.problem, warm);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r);
  state.counters["reused_solves"] = planner.reused_solves();
}

// The PSOPT comparison problem from its straight-line guess (PSOPT: 47 iterations, 1.13 s).
void run_min_effort(benchmark::State& state, LinearSolver linear_solver,
                    Form form = std::nullopt) {
  const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_min_effort.yaml");
  PaperCase c{scenario_plan_problem(s), {}};
  c.problem.settings.linear_solver = linear_solver;
  c.problem.settings.nlp_solver = NlpSolver::kIpopt;
  if (form) c.problem.settings.hermite_simpson_form = *form;
  const GuessTrajectory guess = straight_line_guess(c.problem);
  const SolverOptions options = timed_options();
  PlanResult r;
  for (auto _ : state) {
    r = solve_plan(c.problem, guess, options);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r);
}

// Cold starts with nlp_solver interior_point (the planner's own interior point; Ipopt only
// where it fails, which the counter interior_point = 0 would show).
void run_interior_point(benchmark::State& state, PlanProblem problem, const GuessTrajectory& guess) {
  problem.settings.nlp_solver = NlpSolver::kInteriorPoint;
  PlanResult r;
  for (auto _ : state) {
    r = solve_plan(problem, guess);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r);
  state.counters["interior_point"] = r.final_attempt().solver == NlpSolver::kInteriorPoint;
}
void BM_PaperLandingHS60ColdInteriorPoint(benchmark::State& state) {
  const PaperCase c = paper_case(60, LinearSolver::kLdl);
  run_interior_point(state, c.problem, c.lqr_guess);
}
void BM_PaperLandingHS200ColdInteriorPoint(benchmark::State& state) {
  const PaperCase c = paper_case(200, LinearSolver::kLdl);
  run_interior_point(state, c.problem, c.lqr_guess);
}
void BM_MinEffortHS60InteriorPoint(benchmark::State& state) {
  const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_min_effort.yaml");
  const PlanProblem problem = scenario_plan_problem(s);
  run_interior_point(state, problem, straight_line_guess(problem));
}

void BM_PaperLandingHS60Cold(benchmark::State& state) { run_cold(state, 60, LinearSolver::kLdl); }
void BM_MinEffortHS60(benchmark::State& state) { run_min_effort(state, LinearSolver::kLdl); }
void BM_MinEffortHS60Mumps(benchmark::State& state) { run_min_effort(state, LinearSolver::kMumps); }
void BM_PaperLandingHS60Warm(benchmark::State& state) { run_warm(state, LinearSolver::kLdl); }
void BM_PaperLandingHS60WarmKept(benchmark::State& state) { run_warm_kept(state); }
void BM_PaperLandingHS200Cold(benchmark::State& state) { run_cold(state, 200, LinearSolver::kLdl); }
void BM_PaperLandingHS60ColdMumps(benchmark::State& state) { run_cold(state, 60, LinearSolver::kMumps); }
void BM_PaperLandingHS60WarmMumps(benchmark::State& state) { run_warm(state, LinearSolver::kMumps); }
void BM_PaperLandingHS200ColdMumps(benchmark::State& state) { run_cold(state, 200, LinearSolver::kMumps); }
// Both Hermite-Simpson forms explicitly (the cases above solve the scenarios' default form).
constexpr HermiteSimpsonForm kSeparated = HermiteSimpsonForm::kSeparated;
constexpr HermiteSimpsonForm kCompressed = HermiteSimpsonForm::kCompressed;
void BM_PaperLandingHS60ColdSeparated(benchmark::State& state) { run_cold(state, 60, LinearSolver::kLdl, kSeparated); }
void BM_PaperLandingHS60ColdCompressed(benchmark::State& state) { run_cold(state, 60, LinearSolver::kLdl, kCompressed); }
void BM_PaperLandingHS60WarmKeptSeparated(benchmark::State& state) { run_warm_kept(state, kSeparated); }
void BM_PaperLandingHS60WarmKeptCompressed(benchmark::State& state) { run_warm_kept(state, kCompressed); }
void BM_PaperLandingHS200ColdSeparated(benchmark::State& state) { run_cold(state, 200, LinearSolver::kLdl, kSeparated); }
void BM_PaperLandingHS200ColdCompressed(benchmark::State& state) { run_cold(state, 200, LinearSolver::kLdl, kCompressed); }
void BM_MinEffortHS60Separated(benchmark::State& state) { run_min_effort(state, LinearSolver::kLdl, kSeparated); }
void BM_MinEffortHS60Compressed(benchmark::State& state) { run_min_effort(state, LinearSolver::kLdl, kCompressed); }

// The LQR-flight guess itself (not part of the solve times above).
void BM_LqrFlightGuess(benchmark::State& state) {
  const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_min_time.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(scenario_lqr_guess(s).t.size());
}

BENCHMARK(BM_PaperLandingHS60Cold)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60Warm)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60WarmKept)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS200Cold)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60ColdMumps)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60WarmMumps)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS200ColdMumps)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_MinEffortHS60)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_MinEffortHS60Mumps)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60ColdSeparated)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60ColdCompressed)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60WarmKeptSeparated)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60WarmKeptCompressed)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS200ColdSeparated)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS200ColdCompressed)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_MinEffortHS60Separated)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_MinEffortHS60Compressed)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS60ColdInteriorPoint)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PaperLandingHS200ColdInteriorPoint)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_MinEffortHS60InteriorPoint)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_LqrFlightGuess)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace unthrottled
