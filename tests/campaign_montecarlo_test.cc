// Monte Carlo campaigns: portable random streams, the dispersed closed loop against
// the nominal full closed loop, a pinned success rate, and thread-count invariance.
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

// The pinned campaign: 1000 runs of the dispersed paper landing at seed 42.
TEST(MonteCarloCli, ThousandRunsAtFixedSeedHavePinnedSuccessRate) {
  const testing::TempDir temp("1000");
  const std::string dir = temp.str();
  const auto r = testing::run_unthrottled(
      "montecarlo scenarios/paper_landing_dispersed.yaml --runs 1000 --seed 42 --threads 2 "
      "--out '" + dir + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = testing::read_file(dir + "/summary.json");
  EXPECT_NE(summary.find("\"runs\": 1000"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"success_rate\": 0.982,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"successes\": 982,"), std::string::npos) << summary;
  const std::string csv = testing::read_file(dir + "/runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1001);
}

TEST(MonteCarloCli, BytesDoNotDependOnTheThreadCount) {
  const testing::TempDir temp("threads");
  const std::string base = temp.str() + "/";
  for (int threads : {1, 2, 3}) {
    const auto r = testing::run_unthrottled(
        "montecarlo scenarios/paper_landing_dispersed.yaml --runs 60 --seed 9 --threads " +
        std::to_string(threads) + " --out '" + base + std::to_string(threads) + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* file : {"/runs.csv", "/summary.json"}) {
    const std::string one = testing::read_file(base + "1" + file);
    ASSERT_FALSE(one.empty());
    EXPECT_EQ(one, testing::read_file(base + "2" + file)) << file;
    EXPECT_EQ(one, testing::read_file(base + "3" + file)) << file;
  }
}

// With a planner section the landing is planned once and every run tracks that plan.
TEST(MonteCarloCli, PlannerScenarioFliesThePlannedReference) {
  const testing::TempDir temp("planned");
  const std::string dir = temp.str();
  const auto r = testing::run_unthrottled("montecarlo scenarios/paper_landing.yaml --runs 20 --seed 3 --out '" +
                                          dir + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"reference\": \"planned\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"touchdowns\": 20"), std::string::npos) << r.output;
}

TEST(MonteCarloCli, BadDispersionKeyNamesFileAndLine) {
  const testing::TempDir temp("bad");
  const std::string dir = temp.str();
  std::string text = testing::read_file(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_dispersed.yaml");
  const std::string key = "  thrust_scale: 0.01";
  text.replace(text.find(key), key.size(), "  thrust_scale: 0.5");
  std::ofstream(dir + "/bad_dispersions.yaml") << text;
  const auto r = testing::run_unthrottled("montecarlo '" + dir + "/bad_dispersions.yaml' --runs 2 --out '" + dir + "/out'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad_dispersions.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dispersions.thrust_scale"), std::string::npos) << r.output;
  const auto runs = testing::run_unthrottled("montecarlo scenarios/paper_landing_dispersed.yaml --runs 0 --out '" + dir + "/out'");
  EXPECT_EQ(runs.exit_code, 2) << runs.output;
  EXPECT_NE(runs.output.find("--runs"), std::string::npos) << runs.output;
}

}  // namespace
}  // namespace unthrottled
