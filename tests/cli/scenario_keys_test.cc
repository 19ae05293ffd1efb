// The `scenario-keys` command: docs/scenarios.md is what it prints, and its JSON lists
// every key once (the table against the loader: tests/scenario_io/scenario_keys_test.cc).
#include <gtest/gtest.h>

#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "test_support.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_keys.h"
#include "unthrottled/scenario/yaml_reader.h"

namespace unthrottled {
namespace {
namespace fs = std::filesystem;

using testing::kSource;

TEST(ScenarioKeys, DocsScenariosMdIsWhatTheProgramPrints) {
  const auto r = testing::run_unthrottled("scenario-keys");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string committed = testing::read_file(kSource + "/docs/scenarios.md");
  EXPECT_TRUE(r.output == committed)
      << "docs/scenarios.md differs from the program's key table; regenerate it with\n"
         "  build/unthrottled scenario-keys > docs/scenarios.md";
}

TEST(ScenarioKeys, JsonListsEveryKeyOnce) {
  const auto r = testing::run_unthrottled("scenario-keys --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["keys"].size(), scenario_keys().size());
  std::set<std::string> paths;
  for (const auto& k : j["keys"]) EXPECT_TRUE(paths.insert(k["path"].get<std::string>()).second) << k["path"];
  EXPECT_EQ(j["keys"][0]["path"], "name");
  // Spot checks against the paper and the library defaults.
  std::map<std::string, nlohmann::json> by_path;
  for (const auto& k : j["keys"]) by_path[k["path"].get<std::string>()] = k;
  EXPECT_EQ(by_path["vehicle.delta_max_deg"]["bound"], (nlohmann::json{{"greater_than", 0}, {"less_than", 90}}));
  EXPECT_EQ(by_path["controller.Q"]["default"], (std::vector<double>{1, 1, 1, 100, 1, 0.1}));  // eq. (51)
  EXPECT_EQ(by_path["controller.R"]["default"], (std::vector<double>{10, 1}));                // eq. (52)
  EXPECT_EQ(by_path["planner.segments"]["default"], 60);
  EXPECT_EQ(by_path["simulation.t_max_s"]["required"], true);
}

}  // namespace
}  // namespace unthrottled
