// A spatial scenario with a motor: section through the program: `simulate` flies the motor
// (no thrust to modulate before the file's ignition time), `montecarlo` writes the motor's
// draws beside the spatial ones with the same bytes on 1 and 2 threads, and the commands
// with no motor form yet refuse it in one line without writing anything; `plan` plans it,
// `montecarlo --oracle` plans each run for its truth motor, and a guidance section is read.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "spatial_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {



std::string write_scenario(const testing::TempDir& dir, const std::string& extra = "") {
  const std::string path = (dir / "s.yaml").string();
  std::ofstream(path) << testing::spatial_motor_scenario_yaml(extra);
  return path;
}

// The law's dT and A are 0 until the motor lights at ignition_time_s = 0.3 s (T = 0 leaves
// nothing to modulate), and the oscillation runs once the motor burns.
TEST(SpatialMotorCli, SimulateFliesTheMotorInEveryModel) {
  const testing::TempDir dir;
  const std::string scenario = write_scenario(dir);
  const auto r = testing::run_unthrottled("simulate '" + scenario + "' --out '" + dir.str() + "/o'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* model : {"full", "averaged", "actuator"}) {
    const auto rows = testing::csv_cells(testing::read_file(dir.str() + "/o/" + model + "/trajectory.csv"));
    ASSERT_GT(rows.size(), 2u) << model;
    const std::size_t t = testing::csv_column(rows[0], "t"), dT = testing::csv_column(rows[0], "dT"), A = testing::csv_column(rows[0], "A");
    ASSERT_LT(A, rows[0].size()) << model;
    double largest_amplitude = 0.0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      if (std::stod(rows[k][t]) < 0.3) {
        EXPECT_EQ(std::stod(rows[k][dT]), 0.0) << model << " row " << k;
        EXPECT_EQ(std::stod(rows[k][A]), 0.0) << model << " row " << k;
      } else {
        largest_amplitude = std::max(largest_amplitude, std::stod(rows[k][A]));
      }
    }
    EXPECT_GT(largest_amplitude, 0.0) << model;
  }
  const auto lqr = testing::run_unthrottled("lqr '" + scenario + "'");
  ASSERT_EQ(lqr.exit_code, 0) << lqr.output;
  EXPECT_NE(lqr.output.find("K_delta_bar_1"), std::string::npos) << lqr.output;
}

// The motor's three draws follow the spatial draws in runs.csv, spread around 1, 1, 0.
TEST(SpatialMotorCli, MontecarloWritesTheMotorDrawsWithTheSameBytesOnAnyThreadCount) {
  const testing::TempDir dir;
  const std::string scenario = write_scenario(dir);
  for (int threads : {1, 2}) {
    const auto r = testing::run_unthrottled("montecarlo '" + scenario + "' --runs 4 --seed 3 --threads " +
                                            std::to_string(threads) + " --out '" + dir.str() + "/" +
                                            std::to_string(threads) + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* file : {"/runs.csv", "/summary.json"})
    EXPECT_EQ(testing::read_file(dir.str() + "/1" + file), testing::read_file(dir.str() + "/2" + file)) << file;
  const auto rows = testing::csv_cells(testing::read_file(dir.str() + "/1/runs.csv"));
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string>& header = rows[0];
  const std::size_t delay = testing::csv_column(header, "delay_s");
  ASSERT_LT(delay + 3, header.size());
  EXPECT_EQ(header[delay + 1], "motor_thrust_scale");
  EXPECT_EQ(header[delay + 2], "burn_time_stretch");
  EXPECT_EQ(header[delay + 3], "ignition_delay_s");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_NE(std::stod(rows[k][delay + 1]), 1.0) << k;
    EXPECT_NE(std::stod(rows[k][delay + 2]), 1.0) << k;
    EXPECT_NE(std::stod(rows[k][delay + 3]), 0.0) << k;
  }
}

TEST(SpatialMotorCli, CommandsWithoutAMotorFormRefuseItInOneLineAndWriteNothing) {
  const testing::TempDir dir;
  const std::string scenario = write_scenario(dir);
  const auto floquet = testing::run_unthrottled("floquet '" + scenario + "'");
  EXPECT_EQ(floquet.exit_code, 2) << floquet.output;
  EXPECT_NE(floquet.output.find("s.yaml: motor: floquet of the spatial hover orbit needs a constant thrust"),
            std::string::npos)
      << floquet.output;
  // A planner section: `plan` plans the coast, the ignition and the burn (the planner's own
  // tests: tests/planner/spatial_motor_planner_test.cc), `fly` and `montecarlo` fly the plan
  // (tests/cli/spatial_solid_landing_test.cc); the oracles plan each run's truth motor and
  // a guidance section re-plans it in flight (tests/cli/spatial_solid_guided_test.cc).
  const std::string planned = (dir / "p.yaml").string();
  std::ofstream(planned) << testing::spatial_motor_scenario_yaml(
      "planner:\n  segments: 30\n  objective: centered\n  tf_min_s: 0.5\n  tf_max_s: 5\n"
      "  touchdown_vz_m_s: [-0.5, -0.1]\n");
  const auto plan = testing::run_unthrottled("plan '" + planned + "' --out '" + dir.str() + "/p'");
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  const std::string plan_json = testing::read_file(dir.str() + "/p/plan.json");
  EXPECT_NE(plan_json.find("\"ignition_time\""), std::string::npos);
  EXPECT_NE(plan_json.find("\"status\": \"solved\""), std::string::npos);
  const auto oracle = testing::run_unthrottled("montecarlo '" + planned + "' --runs 2 --oracle --out '" + dir.str() + "/f'");
  EXPECT_EQ(oracle.exit_code, 0) << oracle.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "f" / "runs.csv"));
  std::ofstream(planned) << testing::spatial_motor_scenario_yaml(
      "planner:\n  segments: 30\n  objective: centered\n  tf_min_s: 0.5\n  tf_max_s: 5\n"
      "  touchdown_vz_m_s: [-0.5, -0.1]\nguidance:\n  rate_hz: 2\n");
  const auto guided = testing::run_unthrottled("plan '" + planned + "' --out '" + dir.str() + "/g'");
  EXPECT_EQ(guided.exit_code, 0) << guided.output;
}

}  // namespace
}  // namespace unthrottled
