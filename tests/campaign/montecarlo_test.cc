// Monte Carlo campaigns: portable random streams, percentiles, and the dispersed closed
// loop against the nominal full closed loop and deterministic per run (the command:
// tests/cli/montecarlo_test.cc).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/campaign/random.h"
#include "unthrottled/controller/flight.h"
#include "campaign_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {
TEST(CampaignRandom, StreamDependsOnlyOnSeedAndRun) {
  RunRandom a(7, 3), b(7, 3), c(7, 4), d(8, 3);
  const double x = a.uniform();
  EXPECT_EQ(x, b.uniform());
  EXPECT_NE(x, c.uniform());
  EXPECT_NE(x, d.uniform());
}

TEST(CampaignRandom, NormalHasUnitMomentsAndTruncates) {
  RunRandom r(1, 0);
  const int n = 200000;
  double sum = 0, sum2 = 0, max_abs = 0;
  for (int i = 0; i < n; ++i) {
    const double v = r.truncated_normal(3.0);
    sum += v;
    sum2 += v * v;
    max_abs = std::max(max_abs, std::abs(v));
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 0.995, 0.01);  // E[min(|n|, 3)^2] = 0.99501 for N(0,1) clipped at 3 sigma
  EXPECT_LE(max_abs, 3.0);
}

TEST(CampaignPercentile, MatchesLinearInterpolation) {
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 95), 4.8);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

// With every spread zero the sampled-data loop is the paper's continuous law held over
// each 1.67 ms step: it must land where the nominal full closed loop lands. Both fly the
// ideal gimbal, so the law takes the paper's factor (the scenario's pitch-swing gain models
// its actuator loop; with it the ideal-gimbal descent is slow and the touchdown time
// sensitive: 8.52 s sampled against 8.72 s continuous).
TEST(DispersedClosedLoop, WithoutDispersionsLandsLikeTheNominalLoop) {
  Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) +
                             "/scenarios/paper_landing_dispersed.yaml");
  s.controller.thrust_factor_model.amplitude_gain = 1.0;
  const OscillatoryLaw law = scenario_law(s, gain_matrix(scenario_lqr(s)));
  FlightSetup nominal = scenario_flight(s, PlantModel::kFull, law);
  nominal.options.keep_trajectory = true;
  const FlightRecord flight = fly(nominal);
  ASSERT_EQ(flight.stop_reason, StopReason::kTouchdown);

  CampaignSetup setup;
  setup.vehicle = s.vehicle;
  setup.law = law;
  setup.reference = nominal.reference;
  setup.initial_state = s.initial_state;
  setup.options = nominal.options;
  setup.dispersions = testing::no_dispersions();
  const RunOutcome run = fly_run(setup, 1, 0);
  ASSERT_EQ(run.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_NEAR(run.flight.stop_time, flight.t.back(), 0.03);  // 21 ms: the held command
  EXPECT_NEAR(run.flight.final_state[state::kPx], flight.x.back()[state::kPx], 0.01);
  EXPECT_NEAR(run.flight.final_state[state::kVz], flight.x.back()[state::kVz], 0.01);
  EXPECT_TRUE(run.success);
}

// A run is reproducible from (seed, run) alone; the delay is flown in whole steps.
TEST(DispersedClosedLoop, DelayAndNoiseAreDeterministicPerRun) {
  const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) +
                                   "/scenarios/paper_landing_dispersed.yaml");
  const CampaignSetup setup = scenario_campaign(s, gain_matrix(scenario_lqr(s)));
  const RunOutcome a = fly_run(setup, 5, 17), b = fly_run(setup, 5, 17);
  EXPECT_EQ(a.flight.stop_time, b.flight.stop_time);
  EXPECT_EQ(a.flight.final_state, b.flight.final_state);
  EXPECT_EQ(a.draw.delay, a.draw.delay_steps * s.step);
  EXPECT_GE(a.draw.delay, 0.0);
  EXPECT_LE(a.draw.delay, 0.01 + 0.5 * s.step);
}

}  // namespace
}  // namespace unthrottled
