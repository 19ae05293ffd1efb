// `floquet` and `controllability` on scenarios/spatial_hover.yaml against the planar
// commands on scenarios/hover.yaml (the same vehicle, weights and setpoint in the x-z
// plane): the controlled multipliers hold the planar ones and the roll pair is neutral, the
// sweep's lowest frequency with an orbit is the planar sweep's, the sweep's bytes do not
// depend on the thread count, the ranks are those of the analytic argument
// (tests/analysis/spatial_controllability_test.cc), and the options without a spatial
// counterpart are refused.
#include <gtest/gtest.h>

#include <complex>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.h"

namespace unthrottled {
namespace {

const std::string kSpatial = "scenarios/spatial_hover.yaml";
const std::string kPlanar = "scenarios/hover.yaml";

nlohmann::json run_json(const std::string& args) {
  const auto r = testing::run_unthrottled(args);
  EXPECT_EQ(r.exit_code, 0) << args << ": " << r.output;
  return nlohmann::json::parse(r.output);
}

std::vector<std::complex<double>> multipliers(const nlohmann::json& list) {
  std::vector<std::complex<double>> out;
  for (const auto& m : list) out.emplace_back(m["re"].get<double>(), m["im"].get<double>());
  return out;
}

// Against the planar variational monodromy (a second method): every planar multiplier is
// among the spatial controlled ones (measured worst nearest distance 1.2e-9: the spatial
// orbit point is converged to the transient tolerance only); the roll pair is 1 to 2.8e-14.
TEST(SpatialFloquetCommand, ControlledMultipliersHoldThePlanarOnesAndRollIsNeutral) {
  const nlohmann::json s = run_json("floquet " + kSpatial + " --json");
  const nlohmann::json p = run_json("floquet " + kPlanar + " --json");
  EXPECT_EQ(s["method"], "central");
  EXPECT_EQ(s["orbit_search"], "transient");
  EXPECT_TRUE(s["stable"].get<bool>());
  ASSERT_EQ(s["neutral_multipliers"].size(), 2u);
  for (const auto& mu : multipliers(s["neutral_multipliers"])) EXPECT_LT(std::abs(mu - 1.0), 1e-6);
  const auto spatial = multipliers(s["multipliers"]);
  EXPECT_EQ(spatial.size(), 10u);  // 12 chart coordinates less roll and roll rate
  for (const auto& mu : multipliers(p["multipliers"])) {
    double nearest = 1e300;
    for (const auto& m : spatial) nearest = std::min(nearest, std::abs(m - mu));
    EXPECT_LT(nearest, 1e-6) << mu;
  }
  EXPECT_NEAR(s["max_abs_multiplier"].get<double>(), p["max_abs_multiplier"].get<double>(), 1e-6);
  EXPECT_EQ(s["orbit_point"].size(), 13u);
  EXPECT_EQ(s["monodromy_coordinates"][8], "rz");
}

// The planar sweep by the same (transient) orbit search: no orbit below 0.37 Hz in both.
TEST(SpatialFloquetCommand, SweepLowestFrequencyIsThePlanarOnesAndBytesIgnoreThreads) {
  const std::string sweep = " --sweep 0.34:0.4:0.01 --json";
  const nlohmann::json s = run_json("floquet " + kSpatial + sweep);
  const nlohmann::json p = run_json("floquet " + kPlanar + sweep + " --orbit transient");
  EXPECT_DOUBLE_EQ(s["lowest_nu_with_orbit_hz"].get<double>(), 0.37);
  EXPECT_EQ(s["lowest_nu_with_orbit_hz"], p["lowest_nu_with_orbit_hz"]);
  ASSERT_EQ(s["sweep"].size(), p["sweep"].size());
  for (std::size_t i = 0; i < s["sweep"].size(); ++i) {
    EXPECT_EQ(s["sweep"][i]["orbit_exists"], p["sweep"][i]["orbit_exists"]) << i;
    if (s["sweep"][i]["orbit_exists"].get<bool>())
      EXPECT_NEAR(s["sweep"][i]["max_abs_multiplier"].get<double>(),
                  p["sweep"][i]["max_abs_multiplier"].get<double>(), 1e-6) << i;
  }
  const testing::TempDir dir;
  std::vector<std::string> csv;
  for (int threads : {1, 2}) {
    const std::string out = (dir / ("sweep" + std::to_string(threads) + ".csv")).string();
    const auto r = testing::run_unthrottled("floquet " + kSpatial + " --sweep 0.36:0.4:0.02 --threads " +
                                            std::to_string(threads) + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("lowest nu with a periodic orbit: 0.38 Hz"), std::string::npos) << r.output;
    csv.push_back(testing::read_file(out));
  }
  EXPECT_FALSE(csv[0].empty());
  EXPECT_EQ(csv[0], csv[1]);
}

TEST(SpatialFloquetCommand, RefusesOptionsWithoutASpatialCounterpart) {
  const testing::TempDir dir;
  const std::string perturbed = (dir / "p.csv").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--method variational", "--method: the spatial floquet has central differences only"},
      {"--method paper", "--method: the spatial floquet has central differences only"},
      {"--orbit newton", "--orbit: the spatial floquet finds the orbit by transient integration only"},
      {"--perturbed " + perturbed, "--perturbed: not for a spatial scenario"},
      {"--model sideways", "--model: 'sideways' is not one of full, averaged, actuator"}};
  for (const auto& [option, message] : cases) {
    const auto r = testing::run_unthrottled("floquet " + kSpatial + " " + option);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(perturbed));
  EXPECT_EQ(testing::run_unthrottled("floquet " + kSpatial + " --method central --orbit transient --nu 5").exit_code, 0);
}

TEST(SpatialControllabilityCommand, RanksWithRollFreeAndTheDropAtZeroThrust) {
  const nlohmann::json j = run_json("controllability " + kSpatial + " --json");
  EXPECT_EQ(j["state_dim"].get<int>(), 11);
  EXPECT_EQ(j["roll"], "free");
  EXPECT_EQ(j["kalman_rank"].get<int>(), 8);
  EXPECT_EQ(j["lie_rank"].get<int>(), 10);
  EXPECT_EQ(j["kalman_unreached"], nlohmann::json({"vz", "qz", "wz"}));
  EXPECT_EQ(j["lie_unreached"], nlohmann::json({"wz"}));
  EXPECT_EQ(j["zero_thrust"]["lie_rank"].get<int>(), 2);
  EXPECT_TRUE(j["rank_drops_at_zero_thrust"].get<bool>());
  const auto text = testing::run_unthrottled("controllability " + kSpatial);
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("Lie rank 10, not reached by any bracket: wz"), std::string::npos) << text.output;
}

}  // namespace
}  // namespace unthrottled
