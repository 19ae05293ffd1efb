// The solid-motor landing end to end: the planned ignition and landing of
// scenarios/solid_landing.yaml flown in the full model with the nominal motor, and the
// landing window of the oscillatory law against plain TVC.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "unthrottled/scenario/csv_table.h"
#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::run_unthrottled;

class SolidLanding : public ::testing::Test {
 protected:

  // solid_landing.yaml with its motor file made absolute and a 15 x 15 window grid over the
  // same ranges (an odd count keeps the nominal cell; 225 of the 1681 cells, to keep the
  // test short: oscillatory 49, plain 7 landed cells).
  std::string small_window_scenario() {
    std::ifstream in(UNTHROTTLED_SOURCE_DIR "/scenarios/solid_landing.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string s = std::regex_replace(text.str(), std::regex("file: \\.\\./data"),
                                       "file: " UNTHROTTLED_SOURCE_DIR "/data");
    s = std::regex_replace(s, std::regex("_points: 41"), "_points: 15");
    const std::string path = (dir_ / "solid.yaml").string();
    std::ofstream(path) << s;
    return path;
  }


  const testing::TempDir dir_;  // this test's own folder
};

// The flown touchdown against the planned one (TVLQR on the time-varying linearization;
// the plan's knot rounding of T(t) is the main model difference). Measured: px 0.50 mm,
// velocity 0.94 mm/s, time 6.1 ms; bounds 2 mm, 4 mm/s, 20 ms.
TEST_F(SolidLanding, FlownPlanTouchesDownNearThePlan) {
  const std::string out = (dir_ / "fly").string();
  const auto r = run_unthrottled("fly scenarios/solid_landing.yaml --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable plan = read_csv(out + "/plan/reference.csv");
  const CsvTable flown = read_csv(out + "/full/trajectory.csv");
  const std::size_t p = plan.rows() - 1, f = flown.rows() - 1;
  EXPECT_NEAR(flown.column("pz")[f], 0.0, 1e-9);  // stopped at touchdown
  const double dpx = flown.column("px")[f] - plan.column("px")[p];
  const double dvx = flown.column("vx")[f] - plan.column("vx")[p];
  const double dvz = flown.column("vz")[f] - plan.column("vz")[p];
  EXPECT_LT(std::abs(dpx), 2e-3);
  EXPECT_LT(std::hypot(dvx, dvz), 4e-3);
  EXPECT_NEAR(flown.column("t")[f], plan.column("t")[p], 2e-2);
  // The plan ignites in flight: coast rows first, then thrust.
  EXPECT_EQ(plan.column("T")[0], 0.0);
  EXPECT_GT(plan.column("T")[p], 0.0);
}

TEST_F(SolidLanding, OscillatoryWindowIsLargerThanPlainTvcAndThreadIndependent) {
  const std::string scenario = small_window_scenario();
  const auto a = run_unthrottled("window " + scenario + " --threads 1 --out " + (dir_ / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto b = run_unthrottled("window " + scenario + " --threads 2 --out " + (dir_ / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(testing::read_file(dir_ / "a/window.csv"), testing::read_file(dir_ / "b/window.csv"));
  EXPECT_EQ(testing::read_file(dir_ / "a/window.json"), testing::read_file(dir_ / "b/window.json"));

  const auto j = nlohmann::json::parse(testing::read_file(dir_ / "a/window.json"));
  const int osc = j["laws"]["oscillatory"]["landed_cells"], plain = j["laws"]["plain"]["landed_cells"];
  EXPECT_EQ(j["laws"]["oscillatory"]["cells"].get<int>(), 15 * 15);
  EXPECT_GT(plain, 0);
  EXPECT_GT(osc, 2 * plain) << "oscillatory " << osc << " vs plain " << plain << " cells";
  EXPECT_NEAR(j["area_ratio"].get<double>(), static_cast<double>(osc) / plain, 1e-12);
  EXPECT_NEAR(j["laws"]["oscillatory"]["area_s"].get<double>(),
              osc * (0.2 / 14) * (0.08 / 14), 1e-12);

  // The nominal cell (no error) is the flight `fly` makes: both laws land there, and the
  // oscillatory one touches down where fly's full-model flight does.
  std::istringstream csv(testing::read_file(dir_ / "a/window.csv"));
  std::string line, nominal_osc, nominal_plain;
  while (std::getline(csv, line)) {
    if (line.rfind("oscillatory,0,1,", 0) == 0) nominal_osc = line;
    if (line.rfind("plain,0,1,", 0) == 0) nominal_plain = line;
  }
  ASSERT_FALSE(nominal_osc.empty());
  EXPECT_EQ(nominal_osc.substr(0, 27), "oscillatory,0,1,1,touchdown");
  EXPECT_EQ(nominal_plain.substr(0, 21), "plain,0,1,1,touchdown");
  const auto f = run_unthrottled("fly " + scenario + " --out " + (dir_ / "fly").string());
  ASSERT_EQ(f.exit_code, 0) << f.output;
  const CsvTable flown = read_csv((dir_ / "fly/full/trajectory.csv").string());
  std::vector<std::string> fields;
  std::stringstream row(nominal_osc);
  for (std::string cell; std::getline(row, cell, ',');) fields.push_back(cell);
  // t_stop, px: the same closed loop and step, so equal up to rounding of the CSV text.
  EXPECT_NEAR(std::stod(fields[5]), flown.column("t").back(), 1e-12);
  EXPECT_NEAR(std::stod(fields[6]), flown.column("px").back(), 1e-12);
}

// `track` with the plan's reference.csv lights the motor where the plan does (the tau
// column): the same flight as `fly`'s; a reference without tau is refused for a motor.
TEST_F(SolidLanding, TrackingAMotorPlanFromItsFileIsTheFlyFlight) {
  const std::string out = (dir_ / "fly").string();
  ASSERT_EQ(run_unthrottled("fly scenarios/solid_landing.yaml --out " + out).exit_code, 0);
  const auto r = run_unthrottled("track scenarios/solid_landing.yaml --reference " + out +
                                 "/plan/reference.csv --out " + (dir_ / "track").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::read_file(dir_ / "track/trajectory.csv"), testing::read_file(dir_ / "fly/full/trajectory.csv"));

  const std::string paper = (dir_ / "paper").string();
  ASSERT_EQ(run_unthrottled("plan scenarios/paper_landing.yaml --out " + paper).exit_code, 0);
  const auto bad = run_unthrottled("track scenarios/solid_landing.yaml --reference " + paper +
                                   "/reference.csv --out " + (dir_ / "bad").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("reference.csv:1: missing column 'tau'"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(SolidLanding, WindowNeedsAMotor) {
  const std::string out = (dir_ / "w").string();
  const auto r = run_unthrottled("window scenarios/paper_landing.yaml --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("paper_landing.yaml: window needs a motor section"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// `fly` on the guided solid landing (nominal truth): guided/ and the guidance block with
// the ignition fit. The guided flight commands the ignition of the plan for the scenario's
// 1 % weak design motor (planned_s, 21 ms before the nominal plan's), so the nominal motor
// lit there has thrust to shed and its re-plans touch down in the widened vz window (the
// soft one where it solves). Measured: 10 re-plans, none failed; guided touchdown 1.2 mm
// from the target at 0.832 m/s (open loop, the nominal plan: 9.8 mm at 0.501 m/s).
TEST(SolidLandingGuided, FlyReportsTheIgnitionFitAndLands) {
  const testing::TempDir temp;
  const auto r = run_unthrottled("fly scenarios/solid_landing_guided.yaml --json --out '" +
                                 (temp / "fly").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json g = nlohmann::json::parse(r.output)["guidance"];
  ASSERT_TRUE(g.contains("ignition"));
  EXPECT_NEAR(g["ignition"]["estimated_s"].get<double>(), g["ignition"]["planned_s"].get<double>(), 3e-5);
  EXPECT_NEAR(g["ignition"]["thrust_scale"].get<double>(), 1.0, 1e-3);
  EXPECT_GE(g["replans"]["replans"].get<int>(), 5);
  EXPECT_EQ(g["replans"]["replan_failures"].get<int>(), 0);
  EXPECT_TRUE(g["guided"]["success"].get<bool>());
  EXPECT_LT(g["guided"]["position_error_m"].get<double>(), 0.025);
  EXPECT_LT(g["guided"]["speed_m_s"].get<double>(), 0.95);
  EXPECT_TRUE(fs::exists(temp / "fly" / "guided" / "replans.csv"));
}

}  // namespace
}  // namespace unthrottled
