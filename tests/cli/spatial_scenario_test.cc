// Spatial scenarios through the program: `simulate` writes the 3-D trajectory and its
// summary, and the planar-only commands refuse a spatial scenario without writing anything
// (loading and landing: tests/scenario_io/spatial_scenario_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled {
namespace {
using testing::kSource;

TEST(SpatialScenario, SimulateWritesTheSpatialTrajectoryAndSummary) {
  const testing::TempDir dir;
  const auto r = testing::run_unthrottled("simulate scenarios/spatial_landing.yaml --model full --out " + dir.str());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = testing::read_file((dir / "trajectory.csv").string());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,tilt,roll,delta_1,delta_2,delta_bar_1,delta_bar_2,dT,A,roll_torque");
  const std::string summary = testing::read_file((dir / "summary.json").string());
  EXPECT_NE(summary.find("\"lander\": \"spatial\""), std::string::npos);
  EXPECT_NE(summary.find("\"miss_m\""), std::string::npos);
  const auto lqr = testing::run_unthrottled("lqr scenarios/spatial_landing.yaml");
  ASSERT_EQ(lqr.exit_code, 0) << lqr.output;
  EXPECT_NE(lqr.output.find("K_delta_bar_1"), std::string::npos);
}

TEST(SpatialScenario, PlanarOnlyCommandsRefuseASpatialScenarioAndWriteNothing) {
  const testing::TempDir dir;
  for (const std::string command : {"export"}) {
    const auto out = dir / "out";
    const auto r = testing::run_unthrottled(command + " scenarios/spatial_landing.yaml --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.output;
    EXPECT_NE(r.output.find("scenarios/spatial_landing.yaml: " + command.substr(0, command.find(' ')) +
                            " flies the planar lander only"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << command;
  }
}

// `window` takes a spatial scenario with a motor (SpatialWindowCli.*); one without is
// refused as a planar one is, before anything is written.
TEST(SpatialScenario, WindowRefusesASpatialScenarioWithoutAMotorAndWritesNothing) {
  const testing::TempDir dir;
  const auto out = dir / "out";
  const auto r = testing::run_unthrottled("window scenarios/spatial_landing.yaml --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scenarios/spatial_landing.yaml: window needs a motor section"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// scenarios/spatial_hover.yaml with integral action: `weights` on the line after `integral:`.
std::string spatial_hover_with_integral(const std::string& weights) {
  std::string yaml = testing::read_file(kSource + "/scenarios/spatial_hover.yaml");
  const std::string key = "  thrust_factor: paper\n";
  yaml.replace(yaml.find(key), key.size(), key + "  integral:\n    enabled: true\n    weights: " + weights + "\n");
  return yaml;
}

TEST(SpatialScenario, IntegralActionFliesInSimulateAndBadWeightsAreRefusedAtTheirLine) {
  const testing::TempDir dir;
  const auto good = dir / "integral.yaml";
  std::ofstream(good) << spatial_hover_with_integral("[0.1, 1]");
  const auto r = testing::run_unthrottled("simulate '" + good.string() + "' --model actuator --out '" + dir.str() + "/o'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "o" / "trajectory.csv"));
  const auto floquet = testing::run_unthrottled("floquet '" + good.string() + "'");
  EXPECT_EQ(floquet.exit_code, 2) << floquet.output;
  EXPECT_NE(floquet.output.find("floquet of the spatial law has no integral action"), std::string::npos) << floquet.output;
  // The weights sit on line 18 of the edited file.
  for (const std::string bad : {"[0, 1]", "[0.1, -1]", "[0.1]"}) {
    const auto path = dir / "bad.yaml";
    std::ofstream(path) << spatial_hover_with_integral(bad);
    const auto out = dir / "bad_out";
    const auto b = testing::run_unthrottled("simulate '" + path.string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.output;
    EXPECT_NE(b.output.find(path.string() + ":18: controller.integral.weights"), std::string::npos) << bad << ": " << b.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
  }
}

}  // namespace
}  // namespace unthrottled
