// The landing window's guided and oracle cells through `window`: the same bytes on any
// thread count, and refused without a guidance section (the oracle itself:
// tests/guidance/motor_oracle_test.cc).
#include <algorithm>
#include <cstdio>

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/guided_window.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/mission/window_run.h"
#include "unthrottled/scenario/scenario.h"
#include "test_support.h"

namespace unthrottled {
namespace {
const std::string kScenario =
    std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/solid_landing_guided.yaml";

// The window's guided law on a 2 x 2 grid near the nominal motor (ignition +/- 40 ms,
// thrust 0.99 and 1.03): the same bytes on 1 and 2 threads, and --guided refused for a
// scenario without a guidance section. Measured: oscillatory 2, guided 3 of the 4 cells
// (the oracle, --oracle, all 4: OracleCellLandsWhereOpenLoopFails).
TEST(GuidedWindow, SameBytesOnAnyThreadCountAndRefusedWithoutGuidance) {
  const testing::TempDir dir("guided_window");
  std::string yaml = testing::read_file(kScenario);
  auto set = [&yaml](const std::string& from, const std::string& to) {
    const std::size_t at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  set("file: ../data/motors/", "file: " UNTHROTTLED_SOURCE_DIR "/data/motors/");
  set("design_thrust_scale: 0.99", "design_thrust_scale: 1");  // the nominal plan's ignition
  set("ignition_error_s: [-0.1, 0.1]", "ignition_error_s: [-0.04, 0.04]");
  set("ignition_points: 41", "ignition_points: 2");
  // Re-plans at 1 Hz on 12 segments (the scenario: 4 Hz, 20): the same landed cells for
  // 1.2 s instead of 4.9 s CPU per window.
  set("rate_hz: 4 ", "rate_hz: 1 ");
  set("  segments: 20", "  segments: 12");
  set("thrust_scale: [0.96, 1.04]", "thrust_scale: [0.99, 1.03]");
  set("thrust_points: 41", "thrust_points: 2");
  const std::string path = dir.str() + "/guided.yaml";
  std::ofstream(path) << yaml;
  std::string csv[2], json[2];
  for (int threads : {1, 2}) {
    const std::string out = dir.str() + "/t" + std::to_string(threads);
    const auto r = testing::run_unthrottled("window " + path + " --guided --out " + out +
                                            " --threads " + std::to_string(threads));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    csv[threads - 1] = testing::read_file(out + "/window.csv");
    json[threads - 1] = testing::read_file(out + "/window.json");
  }
  EXPECT_EQ(csv[0], csv[1]);
  EXPECT_EQ(json[0], json[1]);
  const nlohmann::json j = nlohmann::json::parse(json[0]);
  const int oscillatory = j["laws"]["oscillatory"]["landed_cells"];
  const int guided = j["laws"]["guided"]["landed_cells"];
  EXPECT_EQ(j["laws"]["guided"]["cells"], 4);
  EXPECT_GT(guided, oscillatory);
  EXPECT_DOUBLE_EQ(j["guided_cells_ratio"]["oscillatory"].get<double>(),
                   static_cast<double>(guided) / oscillatory);
  EXPECT_NE(csv[0].find("\nguided,"), std::string::npos);
  EXPECT_FALSE(j["laws"].contains("oracle"));

  const auto refused = testing::run_unthrottled(
      "window " UNTHROTTLED_SOURCE_DIR "/scenarios/solid_landing.yaml --guided --out " +
      dir.str() + "/refused");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("solid_landing.yaml: window --guided needs a guidance section"),
            std::string::npos)
      << refused.output;
}

}  // namespace
}  // namespace unthrottled
