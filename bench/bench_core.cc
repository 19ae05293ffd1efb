// Core speed: one closed-loop RK4 step of the full model, the whole paper landing with the
// trajectory kept, and the averaged and actuator loops for comparison.
#include <benchmark/benchmark.h>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/controller/flight.h"
#include "rk4_step_loop.h"

namespace unthrottled {
namespace {

const Scenario& paper() {
  static const Scenario s =
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml");
  return s;
}

FlightSetup paper_setup(PlantModel model) {
  const Scenario& s = paper();
  return scenario_flight(s, model, scenario_law(s, gain_matrix(scenario_lqr(s))));
}

// One step as the simulation loop takes it: four evaluations of law + dynamics (k2, k3, k4
// and f at the step's end, which is the next step's k1).
void BM_FullClosedLoopRk4Step(benchmark::State& st) {
  const FlightSetup f = paper_setup(PlantModel::kFull);
  bench::rk4_step_loop(st, FullClosedLoop{{f.plant, f.law, f.reference}, {}}, f.initial_state,
                       f.options.step);
}
BENCHMARK(BM_FullClosedLoopRk4Step);

void BM_PaperLanding(benchmark::State& st) {
  const FlightSetup f = paper_setup(static_cast<PlantModel>(st.range(0)));
  for (auto _ : st) {
    FlightRecord r = fly(f);
    benchmark::DoNotOptimize(r);
  }
  st.SetLabel(to_string(f.model));
}
BENCHMARK(BM_PaperLanding)
    ->Arg(static_cast<int>(PlantModel::kFull))
    ->Arg(static_cast<int>(PlantModel::kAveraged))
    ->Arg(static_cast<int>(PlantModel::kActuator))
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unthrottled
