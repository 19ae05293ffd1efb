// `montecarlo` and `fly --dispersed-run` on the spatial solid-motor landing re-planned in
// flight (scenarios/spatial_solid_landing_guided.yaml, made cheap): the guided and the after-ignition
// oracle's campaigns write the same bytes on one and two threads, the four laws draw the same
// vehicles and motors, and `fly --dispersed-run N` flies run N of the guided campaign with
// its ignition fit reported (the runs themselves: tests/guidance/spatial_motor_guidance_test.cc).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace unthrottled {
namespace {

// spatial_solid_landing_guided.yaml made cheap to fly: 20 planner segments, re-plans at 2 Hz
// on 10 segments within 30 iterations (the shipped section's runs cost ~12 s each, its
// after-ignition oracle's ~35 s); seed 7's two runs re-plan 4 and 5 times and light 26 and
// 23 ms late.
std::string cheap_solid(const testing::TempDir& dir) {
  return testing::scenario_edited(dir, "spatial_solid_landing_guided.yaml",
                                  {{"  segments: 60", "  segments: 20"},
                                   {"  rate_hz: 4 ", "  rate_hz: 2 "},
                                   {"  segments: 20\n  max_iterations: 80", "  segments: 10\n  max_iterations: 30"}},
                                  "solid_guided.yaml");
}

testing::CommandResult solid_montecarlo(const std::string& scenario, const std::string& flags, const std::string& out) {
  return testing::run_unthrottled("montecarlo '" + scenario + "' --runs 2 --seed 7 " + flags + " --out '" + out + "'");
}

TEST(SpatialSolidGuidedCli, CampaignsSameBytesOnOneAndTwoThreadsAndTheLawsDrawTheSameMotors) {
  const testing::TempDir temp("spatial_solid_guided");
  const std::string base = temp.str() + "/";
  const std::string scenario = cheap_solid(temp);
  const std::vector<std::string> laws = {"--threads 1", "--threads 2", "--oracle",
                                         "--oracle-after-ignition --threads 1",
                                         "--oracle-after-ignition --threads 2", "--no-guidance"};
  for (const std::string& flags : laws) {
    const auto r = solid_montecarlo(scenario, flags, base + flags);
    ASSERT_EQ(r.exit_code, 0) << flags << "\n" << r.output;
  }
  for (const char* file : {"/runs.csv", "/summary.json"}) {
    EXPECT_EQ(testing::read_file(base + "--threads 1" + file), testing::read_file(base + "--threads 2" + file)) << file;
    EXPECT_EQ(testing::read_file(base + "--oracle-after-ignition --threads 1" + file),
              testing::read_file(base + "--oracle-after-ignition --threads 2" + file))
        << file;
  }
  const auto guided = testing::csv_cells(testing::read_file(base + "--threads 1/runs.csv"));
  const std::vector<std::string>& header = guided[0];
  const std::size_t first = testing::csv_column(header, "thrust_scale");
  const std::size_t last = testing::csv_column(header, "ignition_delay_s");
  ASSERT_LT(last, header.size());
  for (const std::string& flags : {std::string("--oracle"), std::string("--oracle-after-ignition --threads 1"),
                                   std::string("--no-guidance")}) {
    const auto other = testing::csv_cells(testing::read_file(base + flags + "/runs.csv"));
    ASSERT_EQ(other.size(), guided.size()) << flags;
    for (std::size_t k = 1; k < guided.size(); ++k)
      for (std::size_t c = first; c <= last; ++c) EXPECT_EQ(guided[k][c], other[k][c]) << flags << " " << header[c];
  }
  for (std::size_t k = 1; k < guided.size(); ++k)
    EXPECT_GT(std::stoi(guided[k][testing::csv_column(header, "replans")]), 0) << k;
  const nlohmann::json after =
      nlohmann::json::parse(testing::read_file(base + "--oracle-after-ignition --threads 1/summary.json"));
  EXPECT_EQ(after["law"], "oracle_after_ignition");
}

TEST(SpatialSolidGuidedCli, FlyDispersedRunFliesThatRunWithItsIgnitionFit) {
  const testing::TempDir temp("spatial_solid_fly");
  const std::string base = temp.str() + "/";
  const std::string scenario = cheap_solid(temp);
  ASSERT_EQ(solid_montecarlo(scenario, "--threads 2", base + "guided").exit_code, 0);
  const auto r = testing::run_unthrottled("fly '" + scenario + "' --dispersed-run 1 --seed 7 --out '" + base + "fly'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json g = nlohmann::json::parse(testing::read_file(base + "fly/compare.json"))["guidance"];
  const auto rows = testing::csv_cells(testing::read_file(base + "guided/runs.csv"));
  const std::vector<std::string>& h = rows[0];
  const std::vector<std::string>& row = rows[2];
  EXPECT_DOUBLE_EQ(g["guided"]["stop_time_s"].get<double>(), std::stod(row[testing::csv_column(h, "stop_time_s")]));
  EXPECT_DOUBLE_EQ(g["guided"]["speed_m_s"].get<double>(), std::stod(row[testing::csv_column(h, "speed_m_s")]));
  EXPECT_EQ(g["replans"]["replans"], std::stoi(row[testing::csv_column(h, "replans")]));
  // The motor lit the drawn delay after the commanded ignition; the fit finds it within
  // 20 ms (the control delay, up to 10 ms, and the sensor noise blur it).
  const double delay = std::stod(row[testing::csv_column(h, "ignition_delay_s")]);
  ASSERT_TRUE(g["ignition"]["estimated_s"].is_number()) << g.dump();
  EXPECT_NEAR(g["ignition"]["estimated_s"].get<double>(), g["ignition"]["planned_s"].get<double>() + delay, 0.02);
}

}  // namespace
}  // namespace unthrottled
