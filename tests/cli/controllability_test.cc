// The `controllability` command: the ranks and the admissible T/W interval in its JSON,
// and the text report of the rank drop at T = 0 (the analysis itself:
// tests/analysis/controllability_test.cc).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "unthrottled/analysis/controllability.h"
#include "unthrottled/sim/vehicle.h"
#include "test_support.h"

namespace unthrottled {
namespace {
using testing::kDeg;

TEST(ControllabilityCommand, JsonGivesTheRanksAndTheThrustToWeightInterval) {
  const auto r = testing::run_unthrottled("controllability scenarios/paper_landing.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["state_dim"].get<int>(), 5);
  EXPECT_EQ(j["kalman_rank"].get<int>(), 4);
  EXPECT_EQ(j["lie_rank"].get<int>(), 5);
  EXPECT_EQ(j["zero_thrust"]["lie_rank"].get<int>(), 1);
  EXPECT_TRUE(j["rank_drops_at_zero_thrust"].get<bool>());
  EXPECT_NEAR(j["admissible_thrust_to_weight"]["max"].get<double>(), 1.0718, 1e-4);
}

TEST(ControllabilityCommand, TextReportSaysTheRankDrops) {
  const auto r = testing::run_unthrottled("controllability scenarios/paper_landing.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("at T = 0: Lie rank 1: the rank drops"), std::string::npos) << r.output;
  EXPECT_EQ(testing::run_unthrottled("controllability scenarios/missing.yaml").exit_code, 2);
}

}  // namespace
}  // namespace unthrottled
