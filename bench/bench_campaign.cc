// Monte Carlo campaign speed: 10,000 dispersed paper landings on 2 threads
// (target < 10 s), and one dispersed landing on one thread; the cost per item of
// parallel::run_items itself (items that only make a runs.csv-sized record), in one process
// or under `mpirun -n K build/bench/bench_campaign --benchmark_filter=Runner` (every rank
// runs the same fixed iterations; rank 0's figure counts).
#include <benchmark/benchmark.h>

#include <string>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/parallel/world.h"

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

// 200,000 trivial items of 330 bytes, 1000 per chunk, one thread per rank, in memory.
void BM_RunnerOverheadPerItem(benchmark::State& state) {
  parallel::ItemJob job;
  job.name = "bench";
  job.items = 200000;
  job.run = [](std::int64_t i) { return std::string(330, static_cast<char>('a' + i % 26)); };
  parallel::init_world();  // under mpirun: the job spans the ranks
  parallel::RunOptions options;
  options.threads = 1;
  options.chunk_items = 1000;
  double communication = 0.0, seconds = 0.0;
  for (auto _ : state) {
    const auto records = parallel::run_items(job, options);
    if (records) {
      communication += records->stats().communication_seconds;
      seconds += records->stats().seconds;
    }
  }
  const double items = static_cast<double>(job.items) * static_cast<double>(state.iterations());
  state.counters["ranks"] = parallel::world_size();
  state.counters["us_per_item"] = 1e6 * seconds / items;
  state.counters["communication_us_per_item"] = 1e6 * communication / items;
}
BENCHMARK(BM_RunnerOverheadPerItem)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace unthrottled
