// Speed of the Floquet analysis: the monodromy matrix by variational equations
// at 3 Hz (target <= 2 ms) and the 0.3:5:0.01 Hz sweep, 471 frequencies including finding
// each orbit, on 2 threads (target <= 20 s).
#include <benchmark/benchmark.h>

#include <numbers>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {
namespace {

/// The paper's vehicle and hover LQR (Table 1, eq. 51) regulated to hover at nu (Hz).
FlightSetup paper_hover(double nu_hz) {
  FlightSetup setup;
  setup.model = PlantModel::kFull;
  setup.plant = paper_vehicle();
  setup.law.vehicle = setup.plant;
  const State q = (State() << 1, 1, 1, 100, 1, 0.1).finished();
  setup.law.gains = gain_matrix(hover_lqr(setup.plant, q, Input(10, 1)));
  setup.law.omega = 2.0 * std::numbers::pi * nu_hz;
  setup.reference = hover_reference(setup.plant, State::Zero());
  return setup;
}

void BM_MonodromyVariational3Hz(benchmark::State& st) {
  const FlightSetup setup = paper_hover(3.0);
  const FullClosedLoop loop = full_closed_loop(setup);
  const FloquetResult r = floquet_analysis(setup, FloquetOptions{});
  if (!r.orbit_exists) {
    st.SkipWithError("no orbit at 3 Hz");
    return;
  }
  const PeriodGrid grid{r.period, 200};
  const FullClosedLoop::Vector x0 = r.orbit_point;
  for (auto _ : st) benchmark::DoNotOptimize(monodromy_variational(loop, grid, x0));
}
BENCHMARK(BM_MonodromyVariational3Hz)->Unit(benchmark::kMillisecond);

void BM_FloquetAnalysis3Hz(benchmark::State& st) {
  const FlightSetup setup = paper_hover(3.0);
  for (auto _ : st) benchmark::DoNotOptimize(floquet_analysis(setup, FloquetOptions{}));
}
BENCHMARK(BM_FloquetAnalysis3Hz)->Unit(benchmark::kMillisecond);

void BM_Sweep471Frequencies2Threads(benchmark::State& st) {
  const FlightSetup setup = paper_hover(3.0);
  std::vector<double> nu;
  for (int k = 30; k <= 500; ++k) nu.push_back(k / 100.0);
  for (auto _ : st) benchmark::DoNotOptimize(floquet_sweep(setup, nu, FloquetOptions{}, 2));
}
BENCHMARK(BM_Sweep471Frequencies2Threads)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace unthrottled
