// The whole job: `unthrottled fly` on the paper landing (plan, three flights, compare,
// files written; no plots), in-process through the program's own entry point.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.h"

namespace {

int run_quietly(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  const int saved = dup(STDOUT_FILENO);
  const int null = open("/dev/null", O_WRONLY);
  dup2(null, STDOUT_FILENO);
  const int code = unthrottled::run_cli(static_cast<int>(argv.size()), argv.data());
  fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(null);
  close(saved);
  return code;
}

void BM_FlyPaperLanding(benchmark::State& st) {
  const std::string out = (std::filesystem::temp_directory_path() / "unthrottled_bench_fly").string();
  const std::string scenario = std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml";
  for (auto _ : st) {
    if (run_quietly({"unthrottled", "fly", scenario, "--out", out}) != 0) st.SkipWithError("fly failed");
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_FlyPaperLanding)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SimulatePaperLanding(benchmark::State& st) {
  const std::string out = (std::filesystem::temp_directory_path() / "unthrottled_bench_sim").string();
  const std::string scenario = std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml";
  for (auto _ : st) {
    if (run_quietly({"unthrottled", "simulate", scenario, "--model", "full", "--out", out}) != 0)
      st.SkipWithError("simulate failed");
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_SimulatePaperLanding)->Unit(benchmark::kMillisecond);

// The solid-motor jobs: `fly` of solid_landing (ignition plan, TVLQR along T(t),
// m(t), full-model flight) and `window` (two plans, 2 x 1681 full-model flights).
void BM_FlySolidLanding(benchmark::State& st) {
  const std::string out = (std::filesystem::temp_directory_path() / "unthrottled_bench_solid").string();
  const std::string scenario = std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/solid_landing.yaml";
  for (auto _ : st) {
    if (run_quietly({"unthrottled", "fly", scenario, "--out", out}) != 0) st.SkipWithError("fly failed");
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_FlySolidLanding)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// `window` of a solid-motor scenario file in scenarios/ on st.range(0) threads.
void window_bench(benchmark::State& st, const std::string& file) {
  const std::string out = (std::filesystem::temp_directory_path() / "unthrottled_bench_window").string();
  const std::string scenario = std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/" + file;
  const std::string threads = std::to_string(st.range(0));
  for (auto _ : st) {
    if (run_quietly({"unthrottled", "window", scenario, "--threads", threads, "--out", out}) != 0)
      st.SkipWithError("window failed");
  }
  st.counters["cells_per_s"] = benchmark::Counter(2 * 1681.0 * st.iterations(), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(out);
}

void BM_WindowSolidLanding(benchmark::State& st) { window_bench(st, "solid_landing.yaml"); }
BENCHMARK(BM_WindowSolidLanding)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same grid in 3-D: spatial plans, 2 x 1681 full spatial-model flights.
void BM_WindowSpatialSolidLanding(benchmark::State& st) { window_bench(st, "spatial_solid_landing.yaml"); }
BENCHMARK(BM_WindowSpatialSolidLanding)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
