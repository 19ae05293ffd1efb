// Warm re-solves of the paper landing (scenarios/paper_landing_min_time.yaml, Hermite-Simpson,
// N = 60): one cold solve from the LQR-flight guess, then `--solves K` re-solves from that
// solution with its multipliers, either each with a fresh solve_plan() (`--mode fresh`) or
// with one Planner kept over all of them (`--mode kept`, the default), as guidance re-plans.
// Prints per solve: iterations, objective, solve ms. For instruction counts run it under
// callgrind twice (e.g. K = 1 and K = 11): the difference / 10 is the cost of one warm solve,
// free of the cold solve and of the process start.
//
// `--form compressed|separated`: the Hermite-Simpson form (default: the scenario's).
//
//   build/bench/planner_warm [--solves K] [--mode kept|fresh] [--form F] [--quiet]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"

int main(int argc, char** argv) {
  using namespace unthrottled;
  int solves = 10;
  bool kept = true, quiet = false;
  std::string form;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--solves") && i + 1 < argc) solves = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--mode") && i + 1 < argc) kept = std::string(argv[++i]) != "fresh";
    else if (!std::strcmp(argv[i], "--form") && i + 1 < argc) form = argv[++i];
    else if (!std::strcmp(argv[i], "--quiet")) quiet = true;
    else {
      std::fprintf(stderr, "usage: %s [--solves K] [--mode kept|fresh] [--form compressed|separated] [--quiet]\n", argv[0]);
      return 2;
    }
  }
  const Scenario s =
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_min_time.yaml");
  PlanProblem problem = scenario_plan_problem(s);
  if (form == "compressed") problem.settings.hermite_simpson_form = HermiteSimpsonForm::kCompressed;
  else if (form == "separated") problem.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  Planner planner;
  const PlanResult cold = planner.solve(problem, scenario_lqr_guess(s));
  std::printf("cold: %d iterations, objective %.12g, %.3f ms\n", cold.iterations, cold.objective,
              cold.solve_time_ms);
  const GuessTrajectory warm = warm_start_guess(cold);
  double total_ms = 0.0;
  for (int k = 0; k < solves; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const PlanResult r = kept ? planner.solve(problem, warm) : solve_plan(problem, warm);
    const double ms =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    total_ms += ms;
    if (!quiet)
      std::printf("warm %d: %s, %d iterations, objective %.12g, %.3f ms (call %.3f ms)\n", k,
                  r.final_attempt().message.c_str(), r.iterations, r.objective, r.solve_time_ms, ms);
  }
  if (solves > 0)
    std::printf("warm mean: %.3f ms per call; %d solves reused the application\n",
                total_ms / solves, planner.reused_solves());
  return 0;
}
