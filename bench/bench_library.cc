// The library calls the Python bindings wrap, timed in C++ (bench/bench_bindings.py times
// the same calls from Python and reports the difference as the binding overhead): the
// whole plan of the paper landing (problem, LQR-flight guess, Ipopt) and the hover LQR
// design with its JSON.
#include <benchmark/benchmark.h>

#include <string>

#include "unthrottled/mission/analysis_json.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

const Scenario& paper_landing() {
  static const Scenario s =
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml");
  return s;
}

void BM_PlanScenario(benchmark::State& state) {
  for (auto _ : state) {
    const PlanRun run = plan_scenario(paper_landing());
    if (!run.solved()) state.SkipWithError("plan failed");
    benchmark::DoNotOptimize(run.result.objective);
  }
}
BENCHMARK(BM_PlanScenario)->Unit(benchmark::kMillisecond);

void BM_LqrJson(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(lqr_json(scenario_lqr(paper_landing())));
}
BENCHMARK(BM_LqrJson)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unthrottled
