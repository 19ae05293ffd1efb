// `montecarlo` and `fly --dispersed-run` on a spatial scenario with a planner and a guidance
// section (scenarios/spatial_landing_guided.yaml): the guided campaign's bytes on one and two
// threads, the three laws drawing the same vehicles, `fly --dispersed-run N` flying run N
// of the campaign, and the oracle flags a spatial scenario refuses (the runs themselves:
// tests/guidance/spatial_guided_run_test.cc).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace unthrottled {
namespace {

const std::string kGuided = "scenarios/spatial_landing_guided.yaml";


testing::CommandResult montecarlo(const std::string& flags, const std::string& out) {
  return testing::run_unthrottled("montecarlo " + kGuided + " --runs 3 --seed 5 " + flags + " --out '" + out + "'");
}

TEST(SpatialMonteCarloCli, GuidedCampaignSameBytesOnOneAndTwoThreadsAndTheLawsDrawTheSameVehicles) {
  const testing::TempDir temp("spatial_guided");
  const std::string base = temp.str() + "/";
  for (const char* flags : {"--threads 1", "--threads 2", "--oracle", "--no-guidance"}) {
    const auto r = montecarlo(flags, base + flags);
    ASSERT_EQ(r.exit_code, 0) << flags << "\n" << r.output;
  }
  for (const char* file : {"/runs.csv", "/summary.json"})
    EXPECT_EQ(testing::read_file(base + "--threads 1" + file), testing::read_file(base + "--threads 2" + file)) << file;
  const auto guided = testing::csv_cells(testing::read_file(base + "--threads 1/runs.csv"));
  const auto oracle = testing::csv_cells(testing::read_file(base + "--oracle/runs.csv"));
  const auto open = testing::csv_cells(testing::read_file(base + "--no-guidance/runs.csv"));
  ASSERT_EQ(guided.size(), 4u);
  ASSERT_EQ(oracle.size(), 4u);
  ASSERT_EQ(open.size(), 4u);
  const std::vector<std::string>& header = guided[0];
  EXPECT_EQ(header.back(), "replan_failures");
  EXPECT_EQ(header[header.size() - 2], "replans");
  EXPECT_EQ(oracle[0].back(), "oracle_plan_solved");
  EXPECT_EQ(open[0].back(), "success");
  // The draws: every column from thrust_scale to delay_s, the same text for the three laws.
  const std::size_t first = testing::csv_column(header, "thrust_scale"), last = testing::csv_column(header, "delay_s");
  ASSERT_LT(last, header.size());
  ASSERT_EQ(testing::csv_column(header, "py0"), first + 6);
  for (std::size_t k = 1; k < 4; ++k) {
    for (std::size_t c = first; c <= last; ++c) {
      EXPECT_EQ(guided[k][c], oracle[k][c]) << k << " " << header[c];
      EXPECT_EQ(guided[k][c], open[k][c]) << k << " " << header[c];
    }
    EXPECT_GT(std::stoi(guided[k][testing::csv_column(header, "replans")]), 0) << k;
  }
  const nlohmann::json summary = nlohmann::json::parse(testing::read_file(base + "--threads 1/summary.json"));
  EXPECT_EQ(summary["law"], "guided");
  EXPECT_EQ(summary["reference"], "planned");
  EXPECT_EQ(summary["guidance"]["segments"], 20);
  int replans = 0;
  for (std::size_t k = 1; k < 4; ++k) replans += std::stoi(guided[k][testing::csv_column(header, "replans")]);
  EXPECT_EQ(summary["guidance"]["replans"], replans);
  const nlohmann::json o = nlohmann::json::parse(testing::read_file(base + "--oracle/summary.json"));
  EXPECT_EQ(o["law"], "oracle");
  EXPECT_TRUE(o.contains("oracle_plans_failed"));
}

// Run N of `fly --dispersed-run N --seed S` is run N of `montecarlo --seed S`: the guided
// and open-loop outcomes in compare.json are those rows' (stop time, position error, speed),
// replans.csv holds as many re-plans as the row counts, and trajectory.csv ends in the row's
// final position.
TEST(SpatialMonteCarloCli, FlyDispersedRunFliesThatRunOfTheCampaign) {
  const testing::TempDir temp("spatial_fly_run");
  const std::string base = temp.str() + "/";
  ASSERT_EQ(montecarlo("--threads 2", base + "guided").exit_code, 0);
  ASSERT_EQ(montecarlo("--no-guidance", base + "open").exit_code, 0);
  const auto r = testing::run_unthrottled("fly " + kGuided + " --dispersed-run 2 --seed 5 --out '" + base + "fly'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("re-plans:"), std::string::npos) << r.output;
  const nlohmann::json g = nlohmann::json::parse(testing::read_file(base + "fly/compare.json"))["guidance"];
  EXPECT_EQ(g["truth"], "dispersed");
  EXPECT_EQ(g["run"], 2);
  for (const char* law : {"guided", "open"}) {
    const auto rows = testing::csv_cells(testing::read_file(base + law + "/runs.csv"));
    const std::vector<std::string>& h = rows[0];
    const std::vector<std::string>& row = rows[3];
    const nlohmann::json& flown = g[std::string(law) == "open" ? "open_loop" : "guided"];
    EXPECT_DOUBLE_EQ(flown["stop_time_s"].get<double>(), std::stod(row[testing::csv_column(h, "stop_time_s")])) << law;
    EXPECT_DOUBLE_EQ(flown["position_error_m"].get<double>(), std::stod(row[testing::csv_column(h, "position_error_m")])) << law;
    EXPECT_DOUBLE_EQ(flown["speed_m_s"].get<double>(), std::stod(row[testing::csv_column(h, "speed_m_s")])) << law;
    EXPECT_EQ(flown["success"].get<bool>(), row[testing::csv_column(h, "success")] == "1") << law;
    if (std::string(law) != "guided") continue;
    const int replans = std::stoi(row[testing::csv_column(h, "replans")]);
    EXPECT_EQ(g["replans"]["replans"], replans);
    EXPECT_EQ(testing::csv_cells(testing::read_file(base + "fly/guided/replans.csv")).size(), replans + 1u);
    const auto trajectory = testing::csv_cells(testing::read_file(base + "fly/guided/trajectory.csv"));
    for (const char* c : {"px", "py", "pz"})
      EXPECT_DOUBLE_EQ(std::stod(trajectory.back()[testing::csv_column(trajectory[0], c)]), std::stod(row[testing::csv_column(h, c)])) << c;
  }
  EXPECT_TRUE(std::filesystem::exists(base + "fly/guided/open_loop_trajectory.csv"));
}

TEST(SpatialMonteCarloCli, RefusesTheOraclesASpatialScenarioCannotFly) {
  const testing::TempDir temp("spatial_refused");
  const std::string base = temp.str() + "/";
  const auto after = montecarlo("--oracle-after-ignition", base + "after");
  EXPECT_EQ(after.exit_code, 2) << after.output;
  EXPECT_NE(after.output.find("--oracle-after-ignition: " + kGuided + " has no motor section"), std::string::npos)
      << after.output;
  EXPECT_EQ(std::count(after.output.begin(), after.output.end(), '\n'), 1) << after.output;
  EXPECT_FALSE(std::filesystem::exists(base + "after"));
  const auto unplanned = testing::run_unthrottled(
      "montecarlo scenarios/spatial_landing_dispersed.yaml --runs 2 --oracle --out '" + base + "unplanned'");
  EXPECT_EQ(unplanned.exit_code, 2) << unplanned.output;
  EXPECT_NE(unplanned.output.find("--oracle: scenarios/spatial_landing_dispersed.yaml has no planner section"),
            std::string::npos)
      << unplanned.output;
  EXPECT_FALSE(std::filesystem::exists(base + "unplanned"));
}

}  // namespace
}  // namespace unthrottled
