// The `floquet` command: its JSON keys and a stable orbit, the actuator model's eight
// multipliers, the paper's orbit and monodromy, the no-orbit status, bad input, and the
// sweep's CSV and lowest frequency (the analysis itself: tests/analysis/floquet_test.cc).
#include <gtest/gtest.h>


#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <nlohmann/json.hpp>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/analysis/monodromy.h"
#include "unthrottled/analysis/periodic_orbit.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "test_support.h"

namespace unthrottled {
namespace {
// --- the command ------------------------------------------------------------------------

TEST(FloquetCommand, JsonHasTheDocumentedKeysAndAStableOrbit) {
  const auto r = testing::run_unthrottled("floquet scenarios/paper_landing.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  for (const char* key : {"nu_hz", "orbit_exists", "multipliers", "max_abs_multiplier", "stable",
                          "hover_pz_offset_m"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["nu_hz"].get<double>(), 3.0);
  EXPECT_TRUE(j["orbit_exists"].get<bool>());
  EXPECT_TRUE(j["stable"].get<bool>());
  ASSERT_EQ(j["multipliers"].size(), 6u);
  for (const auto& mu : j["multipliers"]) {
    EXPECT_TRUE(mu.contains("re") && mu.contains("im") && mu.contains("abs"));
    EXPECT_LT(mu["abs"].get<double>(), 1.0);
  }
}

TEST(FloquetCommand, ActuatorModelGivesEightMultipliers) {
  const auto r = testing::run_unthrottled(
      "floquet scenarios/paper_landing.yaml --model actuator --method central --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["multipliers"].size(), 8u);
}

TEST(FloquetCommand, PaperWayOrbitAndMonodromy) {
  const auto r = testing::run_unthrottled(
      "floquet scenarios/paper_landing.yaml --orbit transient --method paper --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["orbit_search"], "transient");
  EXPECT_EQ(j["method"], "paper");
  EXPECT_TRUE(j["stable"].get<bool>());
  // The slow pz mode (multiplier 0.967 per period) needs hundreds of periods to settle.
  EXPECT_GT(j["periods_integrated"].get<int>(), 100);
}

TEST(FloquetCommand, NoOrbitExitsWithStatus) {
  const auto r = testing::run_unthrottled("floquet scenarios/paper_landing.yaml --nu 0.3 --json");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("\"orbit_exists\": false"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no periodic orbit at nu = 0.3 Hz"), std::string::npos) << r.output;
}

TEST(FloquetCommand, BadInputIsOneLineAndExitTwo) {
  auto r = testing::run_unthrottled("floquet scenarios/paper_landing.yaml --method exact");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--method: 'exact' is not one of paper, central, variational"),
            std::string::npos) << r.output;
  r = testing::run_unthrottled("floquet scenarios/paper_landing.yaml --sweep 1:0.5:0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("needs HI >= LO"), std::string::npos) << r.output;
  r = testing::run_unthrottled("floquet scenarios/paper_landing.yaml --orbit guess");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--orbit: 'guess' is not one of newton, transient"), std::string::npos)
      << r.output;
  r = testing::run_unthrottled("floquet scenarios/paper_landing.yaml --nu -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--nu: must be a frequency > 0 Hz"), std::string::npos) << r.output;
  r = testing::run_unthrottled("floquet scenarios/hover.yaml --model actuator");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("needs an 'actuator' section"), std::string::npos) << r.output;
}

TEST(FloquetCommand, SweepWritesCsvAndPrintsLowestFrequency) {
  const testing::TempDir dir;
  const std::string out = (dir / "sweep.csv").string();
  const auto r = testing::run_unthrottled("floquet scenarios/paper_landing.yaml --sweep 0.35:0.40:0.01 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("lowest nu with a periodic orbit: 0.37 Hz"), std::string::npos) << r.output;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("nu_hz,orbit_exists,status,max_abs_multiplier,stable,hover_pz_offset_m,mu1_re", 0), 0u)
      << header;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 6);
}

}  // namespace
}  // namespace unthrottled
