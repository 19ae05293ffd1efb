// The `montecarlo` command: a pinned success rate at a fixed seed, the same bytes on any
// thread count, a planned scenario flying its reference, and a bad dispersion key named
// with its file and line (the campaign itself: tests/campaign/montecarlo_test.cc).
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
