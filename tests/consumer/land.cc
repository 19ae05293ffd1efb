// Plans and flies a scenario's landing through the installed libraries; prints one line per
// flown model and exits 0 when every model touched down, 1 otherwise (2 on bad input, 3
// when the plan failed).
#include <cstdio>
#include <exception>

#include "unthrottled/mission/mission.h"
#include "unthrottled/scenario/input_error.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: land SCENARIO.yaml\n");
    return 2;
  }
  try {
    const unthrottled::Scenario s = unthrottled::load_scenario(argv[1]);
    const unthrottled::PlanRun run = unthrottled::plan_scenario(s);
    if (!run.solved()) {
      std::fprintf(stderr, "%s\n", unthrottled::plan_failure(s, run).c_str());
      return 3;
    }
    bool landed = true;
    for (const unthrottled::TrackedFlight& f : unthrottled::fly_plan(s, run)) {
      const unthrottled::Comparison& c = f.comparison;
      std::printf("%s: touched down %d, position error %.4f m, vz %+.4f m/s\n",
                  unthrottled::to_string(f.flight.record.model), c.flown_touched_down,
                  c.touchdown_position_error_m, c.touchdown_vz_mps);
      landed = landed && c.flown_touched_down;
    }
    return landed ? 0 : 1;
  } catch (const unthrottled::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
