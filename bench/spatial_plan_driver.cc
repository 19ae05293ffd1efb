// One spatial plan of spatial_divert.h, for callgrind's instruction counts and for
// comparing plans across changes of the transcription:
//   spatial_plan_driver cold|lqr|warm|kept [REPEATS] [Z_FILE]
// cold: from the straight-line guess; lqr: from the lifted LQR flight; warm: the re-plan
// (replan_problem) from the cold plan's iterate by a new Planner; kept: REPEATS re-plans on
// one Planner (after its cold solve). Prints the last plan's status, iterations, objective,
// tf (17 digits) and its time split; Z_FILE: its final iterate, one value a line.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "unthrottled/planner/planner.h"
#include "spatial_divert.h"

namespace sp = unthrottled::spatial;
using unthrottled::PlanStatus;

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "cold";
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 1;
  const sp::PlanProblem& p = sp::bench::divert_case().problem;
  sp::PlanResult r;
  if (mode == "cold") {
    r = unthrottled::solve_plan(p, sp::straight_line_guess(p));
  } else if (mode == "lqr") {
    r = unthrottled::solve_plan(p, sp::bench::divert_case().lqr_guess);
  } else if (mode == "warm" || mode == "kept") {
    unthrottled::Planner planner;
    const sp::GuessTrajectory warm = sp::warm_start_guess(planner.solve(p, sp::straight_line_guess(p)));
    const sp::PlanProblem q = sp::bench::replan_problem();
    if (mode == "warm") r = unthrottled::solve_plan(q, warm);
    for (int k = 0; mode == "kept" && k < repeats; ++k) r = planner.solve(q, warm);
  } else {
    std::fprintf(stderr, "spatial_plan_driver: mode must be cold, lqr, warm or kept (got %s)\n", mode.c_str());
    return 2;
  }
  std::printf("status %d iterations %d objective %.17g tf %.17g\n", static_cast<int>(r.status), r.iterations,
              r.objective, r.trajectory.tf);
  std::printf("solve_ms %.3f callbacks_ms %.3f kkt_solve_ms %.3f\n", r.solve_time_ms, r.function_time_ms,
              r.linear_solver_time_ms);
  if (argc > 3) {
    FILE* out = std::fopen(argv[3], "w");
    if (!out) {
      std::fprintf(stderr, "spatial_plan_driver: cannot write %s\n", argv[3]);
      return 1;
    }
    for (int i = 0; i < r.z.size(); ++i) std::fprintf(out, "%.17g\n", r.z[i]);
    std::fclose(out);
  }
  return r.status == PlanStatus::kSolved ? 0 : 1;
}
