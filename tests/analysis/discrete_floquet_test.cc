// Floquet analysis of the discrete law (analysis/discrete_floquet.h): its period condition
// and its convergence to the continuous law's multipliers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_support.h"
#include "unthrottled/analysis/discrete_floquet.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

FlightSetup hover_setup() {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/hover.yaml");
  return scenario_flight(s, PlantModel::kFull, scenario_law(s, gain_matrix(scenario_lqr(s))));
}

// At 3 Hz, Pi = 1/3 s: 100 Hz gives 33.3 control periods per Pi (refused), 150 Hz gives 50
// (with h = Pi/200, 4 RK4 steps per control period: accepted).
TEST(DiscreteFloquet, RefusesRatesWhoseSamplesDoNotRepeatEveryPeriod) {
  FlightSetup setup = hover_setup();
  setup.sampling.rate_hz = 100.0;
  const std::string problem = discrete_floquet_problem(setup, 200);
  EXPECT_NE(problem.find("whole number of control periods"), std::string::npos) << problem;
  EXPECT_NE(problem.find("33.3333"), std::string::npos) << problem;
  FloquetOptions options;
  EXPECT_THROW(floquet_analysis(setup, options), std::invalid_argument);
  setup.sampling.rate_hz = 150.0;
  EXPECT_EQ(discrete_floquet_problem(setup, 200), "");
  setup.sampling.rate_hz = 300.0;  // 100 samples per Pi, but 1.6 RK4 steps of Pi/160 each
  EXPECT_NE(discrete_floquet_problem(setup, 160).find("RK4 steps"), std::string::npos);
  setup.sampling.rate_hz = 150.0;
  setup.sampling.servo_step = 0.001;
  EXPECT_NE(discrete_floquet_problem(setup, 200).find("quantization"), std::string::npos);
}

// The discrete law at the RK4 step rate differs from the continuous law by O(h) (the held
// angle lags by h/2 on average), so its spectral radius and hover offset approach the
// continuous law's (variational monodromy, Newton orbit) at first order in h.
TEST(DiscreteFloquet, AtTheStepRateConvergesToTheContinuousMultipliersAtFirstOrder) {
  double radius_gap[2], offset_gap[2];
  for (int level = 0; level < 2; ++level) {
    FlightSetup setup = hover_setup();
    FloquetOptions options;
    options.steps_per_period = 100 << level;
    const FloquetResult continuous = floquet_analysis(setup, options);
    setup.sampling.rate_hz = options.steps_per_period * 3.0;
    const FloquetResult discrete = floquet_analysis(setup, options);
    ASSERT_TRUE(continuous.orbit_exists && discrete.orbit_exists);
    EXPECT_TRUE(discrete.stable);
    radius_gap[level] = std::abs(discrete.max_abs_multiplier - continuous.max_abs_multiplier);
    offset_gap[level] = std::abs(discrete.hover_pz_offset - continuous.hover_pz_offset);
    std::printf("[ discrete floquet ] %d steps: |mu|max %.6f vs %.6f, pz offset %.6f vs %.6f m\n",
                options.steps_per_period, discrete.max_abs_multiplier,
                continuous.max_abs_multiplier, discrete.hover_pz_offset,
                continuous.hover_pz_offset);
  }
  EXPECT_NEAR(radius_gap[0] / radius_gap[1], 2.0, 0.3);
  EXPECT_NEAR(offset_gap[0] / offset_gap[1], 2.0, 0.3);
}

}  // namespace
}  // namespace unthrottled
