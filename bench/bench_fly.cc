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

}  // namespace
