// Every shipped scenario with a planner lands softly in every model it flies, with the gains
// it ships: `fly` plans it, flies the plan with each model of tracking.models and compares.
// The criteria are the user's, not measured figures: touchdown within 0.1 m of the planned
// point and slower than 1 m/s. scenarios/infeasible.yaml, the one scenario made to fail, is
// left out (its exit 3 is tested with the fly command itself).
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

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_unthrottled;

constexpr double kTouchdownPositionMax = 0.1;  // m from the planned touchdown point
constexpr double kTouchdownSpeedMax = 1.0;     // m/s, |(vx, vz)| at touchdown

bool has_planner(const fs::path& scenario) {
  std::ifstream in(scenario);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("planner:", 0) == 0) return true;
  return false;
}

// The scenario files (names without .yaml) that have a planner: section, sorted.
std::vector<std::string> planned_scenarios() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(fs::path(UNTHROTTLED_SOURCE_DIR) / "scenarios"))
    if (entry.path().extension() == ".yaml" && entry.path().stem() != "infeasible" &&
        has_planner(entry.path()))
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, EveryModelItFliesLandsSoftlyOnThePlannedPoint) {
  testing::TempDir dir("shipped_" + GetParam());
  const std::string scenario = "scenarios/" + GetParam() + ".yaml";
  const auto r = run_unthrottled("fly " + scenario + " --no-guidance --out '" + dir.str() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "compare.json");
  const json summary = json::parse(in);
  ASSERT_FALSE(summary["compare"].empty()) << scenario << " flies no model";
  for (const auto& [model, c] : summary["compare"].items()) {
    EXPECT_TRUE(c["flown_touched_down"].get<bool>()) << scenario << " " << model;
    EXPECT_LT(c["touchdown_position_error_m"].get<double>(), kTouchdownPositionMax)
        << scenario << " " << model;
    EXPECT_LT(c["touchdown_speed_mps"].get<double>(), kTouchdownSpeedMax)
        << scenario << " " << model;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedScenario, ::testing::ValuesIn(planned_scenarios()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace unthrottled
