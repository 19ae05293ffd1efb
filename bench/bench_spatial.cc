// Spatial lander speed: one closed-loop RK4 step of the spatial full model (the planar
// one is bench_core's BM_FullClosedLoopRk4Step) and the whole spatial landing per model.
#include <benchmark/benchmark.h>

#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "rk4_step_loop.h"

namespace unthrottled {
namespace {

const Scenario& spatial_landing() {
  static const Scenario s =
      load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/spatial_landing.yaml");
  return s;
}

// One step as the simulation loop takes it (k2, k3, k4 and f at the step's end).
void BM_SpatialFullClosedLoopRk4Step(benchmark::State& st) {
  const spatial::FlightSetup f = scenario_spatial_flight(spatial_landing(), PlantModel::kFull);
  bench::rk4_step_loop(st, spatial::FullClosedLoop{{f.plant, f.law, f.reference}, {}},
                       f.initial_state, f.options.step);
}
BENCHMARK(BM_SpatialFullClosedLoopRk4Step);

void BM_SpatialLanding(benchmark::State& st) {
  const spatial::FlightSetup f =
      scenario_spatial_flight(spatial_landing(), static_cast<PlantModel>(st.range(0)));
  for (auto _ : st) {
    spatial::FlightRecord r = spatial::fly(f);
    benchmark::DoNotOptimize(r);
  }
  st.SetLabel(to_string(f.model));
}
BENCHMARK(BM_SpatialLanding)
    ->Arg(static_cast<int>(PlantModel::kFull))
    ->Arg(static_cast<int>(PlantModel::kAveraged))
    ->Arg(static_cast<int>(PlantModel::kActuator))
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unthrottled

