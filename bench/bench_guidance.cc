// In-flight re-plan latency of scenarios/paper_landing_guided.yaml (the guided scenario, at
// its re-plan segment count and iteration limit): one guided dispersed landing per
// iteration, runs 0, 1, 2, ... of seed 42, one thread. Counters: the re-plans' solve times
// as p50 / p95 / p99 / max over every re-plan flown, in CPU time of the solving thread
// (cpu_*: what the solve costs, whatever else shares the machine) and wall time (wall_*:
// the planner's own figure, inflated when other processes compete for the cores), their
// iterations, and the re-plans per landing.
// Targets: re-plan p50 <= 3 ms, p99 <= 15 ms. The landing's own time (simulation, estimator,
// the Planner and its first application built per flight) is the benchmark's time.
// BM_GuidedReplanIterations re-flies the same landings at other max_iterations.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

Scenario guided_scenario() {
  return load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_guided.yaml");
}

void fly_guided(benchmark::State& state, const Scenario& s) {
  const MonteCarloJob job = montecarlo_job(s, std::nullopt, false);
  std::vector<double> cpu_ms, wall_ms, iterations;
  int run = 0, failures = 0, successes = 0;
  for (auto _ : state) {
    const GuidedRun r = fly_guided_run(job.setup, job.guidance, 42, run++);
    for (const ReplanRecord& p : r.replans) {
      cpu_ms.push_back(p.solve_cpu_ms);
      wall_ms.push_back(p.solve_ms);
      iterations.push_back(p.iterations);
    }
    failures += r.failures;
    successes += r.outcome.success;
  }
  const char* names[3] = {"p50_ms", "p95_ms", "p99_ms"};
  const double levels[3] = {50.0, 95.0, 99.0};
  for (int i = 0; i < 3; ++i) {
    state.counters[std::string("cpu_") + names[i]] = percentile(cpu_ms, levels[i]);
    state.counters[std::string("wall_") + names[i]] = percentile(wall_ms, levels[i]);
  }
  state.counters["cpu_max_ms"] = cpu_ms.empty() ? 0.0 : *std::max_element(cpu_ms.begin(), cpu_ms.end());
  state.counters["iterations_p99"] = percentile(iterations, 99.0);
  state.counters["replans_per_landing"] = static_cast<double>(cpu_ms.size()) / run;
  state.counters["failed_replans"] = failures;
  state.counters["success_rate"] = static_cast<double>(successes) / run;
}

void BM_GuidedDispersedLanding(benchmark::State& state) { fly_guided(state, guided_scenario()); }
BENCHMARK(BM_GuidedDispersedLanding)->Iterations(200)->Unit(benchmark::kMillisecond);

void BM_GuidedReplanIterations(benchmark::State& state) {
  Scenario s = guided_scenario();
  s.guidance->max_iterations = static_cast<int>(state.range(0));
  fly_guided(state, s);
}
BENCHMARK(BM_GuidedReplanIterations)->Arg(40)->Arg(60)->Arg(150)->Iterations(200)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace unthrottled
