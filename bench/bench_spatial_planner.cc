// Spatial planner speed (planner/spatial_transcription.h) on the 3-D divert of
// spatial_divert.h: cold solves from the straight-line guess and from the planar LQR flight
// lifted (its lateral offset taken out linearly in time); warm re-plans from the cold plan's
// iterate with the initial state moved as a guidance re-plan moves it (replan_problem), by a
// new Planner per solve (Warm) and by one Planner kept over the solves (WarmKept). Counters
// as bench_planner's (plan_counters.h): callbacks_ms is our transcription, kkt_solve_ms the
// KKT solves. Wall times on a shared machine are noisy: compare CPU medians, and callgrind
// (spatial_plan_driver). The solid-motor landing (scenarios/solid_landing.yaml, its centered
// objective) is solved cold from the ignition guess by both planners: the planar problem and
// the same problem lifted into the x-z plane (the spatial planner's coast, ignition and
// powered phase). The *Compressed cases solve the compressed Hermite-Simpson form
// (spatial_compressed.h) of the divert.
#include <benchmark/benchmark.h>

#include <string>

#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/planner/spatial_plan.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "plan_counters.h"
#include "spatial_divert.h"

namespace unthrottled::spatial {
namespace {

using bench::divert_case;
using bench::replan_problem;
using unthrottled::bench::report;

// The default attempts (the interior point for a cold start, Ipopt for a warm one: the
// path guidance takes); interior_point = 1 where the plan is the interior point's.
void report_spatial(benchmark::State& state, const PlanResult& r) {
  report(state, r);
  state.counters["interior_point"] = r.final_attempt().solver == NlpSolver::kInteriorPoint;
  state.counters["tf_s"] = r.trajectory.tf;
}

PlanProblem in_form(PlanProblem p, HermiteSimpsonForm form) {
  p.settings.hermite_simpson_form = form;
  return p;
}
constexpr HermiteSimpsonForm kCompressed = HermiteSimpsonForm::kCompressed;

void run_cold(benchmark::State& state, const GuessTrajectory& guess, HermiteSimpsonForm form = HermiteSimpsonForm::kAuto) {
  const PlanProblem p = in_form(divert_case().problem, form);
  PlanResult r;
  for (auto _ : state) {
    r = solve_plan(p, guess);
    benchmark::DoNotOptimize(r.objective);
  }
  report_spatial(state, r);
}

void BM_SpatialDivertHS60ColdStraightLine(benchmark::State& state) {
  run_cold(state, straight_line_guess(divert_case().problem));
}
void BM_SpatialDivertHS60ColdLqr(benchmark::State& state) { run_cold(state, divert_case().lqr_guess); }

void BM_SpatialDivertHS60Warm(benchmark::State& state) {
  const PlanProblem& p = divert_case().problem;
  const GuessTrajectory warm = warm_start_guess(solve_plan(p, straight_line_guess(p)));
  const PlanProblem q = replan_problem();
  PlanResult r;
  for (auto _ : state) {
    r = solve_plan(q, warm);
    benchmark::DoNotOptimize(r.objective);
  }
  report_spatial(state, r);
}

// One Planner over all solves, as guidance re-plans (its kept Ipopt application reused).
void run_warm_kept(benchmark::State& state, HermiteSimpsonForm form) {
  Planner planner;
  const PlanProblem p = in_form(divert_case().problem, form);
  const GuessTrajectory warm = warm_start_guess(planner.solve(p, straight_line_guess(p)));
  const PlanProblem q = in_form(replan_problem(), form);
  PlanResult r;
  for (auto _ : state) {
    r = planner.solve(q, warm);
    benchmark::DoNotOptimize(r.objective);
  }
  report_spatial(state, r);
  state.counters["reused_solves"] = planner.reused_solves();
}
void BM_SpatialDivertHS60WarmKept(benchmark::State& state) { run_warm_kept(state, HermiteSimpsonForm::kAuto); }

void BM_SpatialDivertHS60ColdStraightLineCompressed(benchmark::State& state) {
  run_cold(state, straight_line_guess(divert_case().problem), kCompressed);
}
void BM_SpatialDivertHS60ColdLqrCompressed(benchmark::State& state) {
  run_cold(state, divert_case().lqr_guess, kCompressed);
}
void BM_SpatialDivertHS60WarmKeptCompressed(benchmark::State& state) { run_warm_kept(state, kCompressed); }

// solid_landing's planar problem, separated Hermite-Simpson (60 segments), and lifted.
const unthrottled::PlanProblem& solid_planar() {
  static const unthrottled::PlanProblem p = [] {
    unthrottled::PlanProblem q =
        scenario_plan_problem(load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/solid_landing.yaml"));
    q.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
    return q;
  }();
  return p;
}
const PlanProblem& solid_lifted() {
  static const PlanProblem p = in_plane_problem(solid_planar(), 0.00375);  // Jz of paper_vehicle()
  return p;
}

void BM_SolidLandingPlanarHS60Cold(benchmark::State& state) {
  const unthrottled::GuessTrajectory guess = unthrottled::ignition_guess(solid_planar());
  unthrottled::PlanResult r;
  for (auto _ : state) {
    r = unthrottled::solve_plan(solid_planar(), guess);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r);
  state.counters["ignition_s"] = r.ignition_time();
}

void BM_SpatialSolidLandingHS60Cold(benchmark::State& state) {
  const GuessTrajectory guess = ignition_guess(solid_lifted());
  PlanResult r;
  for (auto _ : state) {
    r = solve_plan(solid_lifted(), guess);
    benchmark::DoNotOptimize(r.objective);
  }
  report_spatial(state, r);
  state.counters["ignition_s"] = r.trajectory.ignition_time;
}

BENCHMARK(BM_SpatialDivertHS60ColdStraightLine)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SpatialDivertHS60ColdLqr)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SpatialDivertHS60Warm)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SpatialDivertHS60WarmKept)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SpatialDivertHS60ColdStraightLineCompressed)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SpatialDivertHS60ColdLqrCompressed)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SpatialDivertHS60WarmKeptCompressed)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SolidLandingPlanarHS60Cold)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SpatialSolidLandingHS60Cold)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace unthrottled::spatial
