// Monte Carlo campaign speed (issue 6): 10,000 dispersed paper landings on 2 threads
// (target < 10 s), and one dispersed landing on one thread.
#include <benchmark/benchmark.h>

#include <string>

#include "app/scenario.h"
#include "app/scenario_dispersions.h"
#include "app/setup.h"
#include "campaign/monte_carlo.h"

namespace unthrottled {
namespace {

CampaignSetup dispersed_landing() {
  const Scenario s =
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_dispersed.yaml");
  return scenario_campaign(s, gain_matrix(scenario_lqr(s)));
}

void BM_DispersedLandingsTwoThreads(benchmark::State& state) {
  const CampaignSetup setup = dispersed_landing();
  const int runs = static_cast<int>(state.range(0));
  long steps = 0;
  int successes = 0;
  for (auto _ : state) {
    const auto outcomes = run_campaign(setup, 42, runs, 2);
    for (const auto& o : outcomes) {
      steps += o.flight.steps;
      successes += o.success;
    }
    benchmark::DoNotOptimize(outcomes.data());
  }
  state.counters["landings"] = runs;
  state.counters["rk4_steps_per_landing"] =
      static_cast<double>(steps) / (runs * static_cast<double>(state.iterations()));
  state.counters["success_rate"] = successes / (runs * static_cast<double>(state.iterations()));
}
BENCHMARK(BM_DispersedLandingsTwoThreads)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_OneDispersedLanding(benchmark::State& state) {
  const CampaignSetup setup = dispersed_landing();
  int run = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fly_run(setup, 42, run++));
}
BENCHMARK(BM_OneDispersedLanding)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace unthrottled
