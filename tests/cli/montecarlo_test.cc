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

// A spatial scenario's campaign: runs.csv with the 3-D draws and final state, the same bytes
// for any thread count, and each run's success recomputed from its row: the horizontal
// distance to the setpoint's (0, 0), the speed |(vx, vy, vz)| and the tilt |(tilt_x, tilt_y)|
// (the swing's angle) against the scenario's criteria.
TEST(MonteCarloCli, SpatialScenarioWritesTheSpatialRunsOnAnyThreadCount) {
  const testing::TempDir temp("spatial");
  const std::string base = temp.str() + "/";
  for (int threads : {1, 2}) {
    const auto r = testing::run_unthrottled(
        "montecarlo scenarios/spatial_landing_dispersed.yaml --runs 8 --seed 5 --threads " +
        std::to_string(threads) + " --out '" + base + std::to_string(threads) + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* file : {"/runs.csv", "/summary.json"})
    EXPECT_EQ(testing::read_file(base + "1" + file), testing::read_file(base + "2" + file)) << file;
  const auto runs = testing::csv_cells(testing::read_file(base + "1/runs.csv"));
  ASSERT_EQ(runs.size(), 9u);
  const std::vector<std::string>& header = runs[0];
  auto index = [&](const std::string& c) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), c) - header.begin());
  };
  for (const char* column : {"py0", "vy0", "tilt_x0_deg", "wz0_deg_s", "misalignment_1_deg",
                             "wind_y_n", "roll_torque_n_m", "py", "vy", "roll_deg"})
    EXPECT_LT(index(column), header.size()) << column;
  constexpr double kDegree = 3.141592653589793 / 180.0;
  int successes = 0;
  for (std::size_t k = 1; k < runs.size(); ++k) {
    ASSERT_EQ(runs[k].size(), header.size()) << k;
    auto at = [&](const char* c) { return std::stod(runs[k].at(index(c))); };
    const double position = std::hypot(at("px"), at("py"));
    const double speed = std::sqrt(at("vx") * at("vx") + at("vy") * at("vy") + at("vz") * at("vz"));
    const double tilt = std::hypot(at("tilt_x_deg"), at("tilt_y_deg"));
    EXPECT_NEAR(position, at("position_error_m"), 1e-12) << k;
    EXPECT_NEAR(speed, at("speed_m_s"), 1e-12) << k;
    EXPECT_NEAR(tilt, at("tilt_deg"), 1e-9) << k;
    const bool within = position <= 0.5 && speed <= 1.0 && tilt * kDegree <= 10.0 * kDegree;
    EXPECT_EQ(at("success") == 1.0, within) << k;
    successes += within;
  }
  const std::string summary = testing::read_file(base + "1/summary.json");
  EXPECT_NE(summary.find("\"target_m\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"successes\": " + std::to_string(successes)), std::string::npos) << summary;
  const auto oracle = testing::run_unthrottled(
      "montecarlo scenarios/spatial_landing_dispersed.yaml --runs 2 --oracle --out '" + base + "o'");
  EXPECT_EQ(oracle.exit_code, 2) << oracle.output;
  EXPECT_NE(oracle.output.find("has no planner section"), std::string::npos) << oracle.output;
  EXPECT_FALSE(std::filesystem::exists(base + "o"));
}

}  // namespace
}  // namespace unthrottled
