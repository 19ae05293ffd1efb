// Integral action through the program: `floquet` analyses the augmented orbit, and bad
// integral weights are refused (the design and the orbit: tests/campaign/integral_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/controller/integral_action.h"
#include "test_support.h"

namespace unthrottled {
namespace {
Scenario hover_integral() {
  return load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/hover_integral.yaml");
}

TEST(IntegralAction, FloquetCommandAnalysesTheAugmentedOrbit) {
  const auto r = testing::run_unthrottled("floquet scenarios/hover_integral.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"stable\": true"), std::string::npos) << r.output;
  std::size_t count = 0;
  for (std::size_t at = r.output.find("\"abs\""); at != std::string::npos; at = r.output.find("\"abs\"", at + 1))
    ++count;
  EXPECT_EQ(count, static_cast<std::size_t>(kAugmentedDim)) << r.output;
}

TEST(IntegralAction, ScenarioRejectsBadWeights) {
  std::ifstream in(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/hover_integral.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string key = "weights: [0.1, 1]";
  yaml.replace(yaml.find(key), key.size(), "weights: [0, 1]");
  const testing::TempDir dir;
  const auto path = dir / "bad_integral.yaml";
  std::ofstream(path) << yaml;
  const auto r = testing::run_unthrottled("lqr '" + path.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(path.string() + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("controller.integral.weights"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace unthrottled
