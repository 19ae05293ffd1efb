// Flying the plan (issue 5) through the program: plan, track with each model, compare;
// the acceptance thresholds of the issue, the TVLQR-vs-constant comparison, and bad
// references.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_unthrottled;


class TrackPaperLanding : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, several at once: one folder per process.
    dir_ = fs::temp_directory_path() / ("unthrottled_track_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const auto r = run_unthrottled("plan scenarios/paper_landing.yaml --out '" + plan_dir() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string plan_dir() { return (dir_ / "plan").string(); }
  static std::string reference() { return (dir_ / "plan" / "reference.csv").string(); }

  // Tracks with `model` (and extra flags) and returns the comparison JSON.
  static json track_and_compare(const std::string& model, const std::string& extra = "",
                                const std::string& scenario = "scenarios/paper_landing.yaml",
                                const std::string& ref = reference()) {
    const std::string out = (dir_ / ("flown_" + model + extra.substr(0, extra.find(' ')))).string();
    auto r = run_unthrottled("track " + scenario + " --reference '" + ref + "' --model " + model +
                             " --out '" + out + "' " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = run_unthrottled("compare '" + ref + "' '" + out + "/trajectory.csv' --json");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return json::parse(r.output);
  }

  static fs::path dir_;
};
fs::path TrackPaperLanding::dir_;

TEST_F(TrackPaperLanding, FullModelLandsOnThePlan) {
  const json c = track_and_compare("full");
  std::printf("full: touchdown error %.4f m, vz %.4f (planned %.4f), max deviation %.4f m\n",
              c["touchdown_position_error_m"].get<double>(), c["touchdown_vz_mps"].get<double>(),
              c["planned_touchdown_vz_mps"].get<double>(), c["max_position_deviation_m"].get<double>());
  EXPECT_TRUE(c["flown_touched_down"].get<bool>());
  EXPECT_LT(c["touchdown_position_error_m"].get<double>(), 0.05);
  EXPECT_LT(std::abs(c["touchdown_vz_mps"].get<double>() - c["planned_touchdown_vz_mps"].get<double>()), 0.1);
  EXPECT_LT(c["max_position_deviation_m"].get<double>(), 0.20);
}

TEST_F(TrackPaperLanding, ActuatorModelStillLandsWithin25cm) {
  const json c = track_and_compare("actuator");
  std::printf("actuator: touchdown error %.4f m, vz %.4f\n",
              c["touchdown_position_error_m"].get<double>(), c["touchdown_vz_mps"].get<double>());
  EXPECT_TRUE(c["flown_touched_down"].get<bool>());
  EXPECT_LT(c["touchdown_position_error_m"].get<double>(), 0.25);
}

TEST_F(TrackPaperLanding, AveragedModelReproducesThePlanWithin1cm) {
  const json c = track_and_compare("averaged");
  EXPECT_LT(c["max_position_deviation_m"].get<double>(), 0.01);
  EXPECT_LT(c["touchdown_position_error_m"].get<double>(), 0.01);
}

TEST_F(TrackPaperLanding, CompareJsonHasTheDocumentedKeys) {
  const json c = track_and_compare("averaged");
  for (const char* key : {"rms", "max_abs", "touchdown_position_error_m", "touchdown_vz_mps",
                          "touchdown_time_error_s", "max_abs_theta_deg", "max_abs_delta_deg"})
    EXPECT_TRUE(c.contains(key)) << key;
  for (const char* state : {"px", "pz", "vx", "vz", "theta", "q"}) {
    EXPECT_TRUE(c["rms"].contains(state)) << state;
    EXPECT_TRUE(c["max_abs"].contains(state)) << state;
  }
}

TEST(TrackDivert, TvlqrTracksAtLeastAsWellAsConstantGains) {
  const fs::path dir = fs::temp_directory_path() / "unthrottled_track_divert";
  fs::remove_all(dir);
  auto r = run_unthrottled("plan scenarios/divert.yaml --out '" + (dir / "plan").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string ref = (dir / "plan" / "reference.csv").string();
  double rms_position[2];
  int i = 0;
  for (const char* gains : {"constant", "tvlqr"}) {
    const std::string out = (dir / gains).string();
    r = run_unthrottled("track scenarios/divert.yaml --reference '" + ref + "' --gains " + gains +
                        " --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run_unthrottled("compare '" + ref + "' '" + out + "/trajectory.csv' --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const json c = json::parse(r.output);
    rms_position[i++] = std::hypot(c["rms"]["px"].get<double>(), c["rms"]["pz"].get<double>());
  }
  std::printf("divert RMS position: constant %.4f m, tvlqr %.4f m\n", rms_position[0], rms_position[1]);
  EXPECT_LE(rms_position[1], rms_position[0]);
  fs::remove_all(dir);
}

class BadReference : public TrackPaperLanding {
 protected:
  // Writes a copy of the plan's reference with `edit` applied to its lines.
  static std::string broken(const std::string& name,
                            const std::function<void(std::vector<std::string>&)>& edit) {
    std::vector<std::string> lines;
    std::stringstream in(testing::read_file(reference()));
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    edit(lines);
    const std::string path = (dir_ / (name + ".csv")).string();
    std::ofstream out(path);
    for (const auto& l : lines) out << l << "\n";
    return path;
  }
  static void expect_rejected(const std::string& path, const std::string& message,
                              const std::string& scenario = "scenarios/paper_landing.yaml") {
    const std::string out = (dir_ / "bad_out").string();
    const auto r = run_unthrottled("track " + scenario + " --reference '" + path + "' --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "expected '" << message << "' in " << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
};

TEST_F(BadReference, MissingColumn) {
  const auto p = broken("missing", [](auto& lines) {
    for (auto& l : lines) l = l.substr(0, l.rfind(','));  // drop the A column
  });
  expect_rejected(p, p + ":1: missing column 'A'");
}

TEST_F(BadReference, TimeNotIncreasing) {
  const auto p = broken("swapped", [](auto& lines) { std::swap(lines[5], lines[6]); });
  expect_rejected(p, p + ":7: t = ");
  expect_rejected(p, "is not after the previous row's t");
}

TEST_F(BadReference, NotANumber) {
  const auto p = broken("nan", [](auto& lines) {
    auto& l = lines[10];
    const auto comma = l.find(',');
    l = l.substr(0, comma + 1) + "nan" + l.substr(l.find(',', comma + 1));
  });
  expect_rejected(p, p + ":11: column 'px': 'nan' is not a finite number");
}

TEST_F(BadReference, PlannedForAnotherVehicle) {
  // Plan with T/W = 1.06 instead of 1.03, then track it with the paper vehicle.
  std::string text = testing::read_file(fs::path(UNTHROTTLED_SOURCE_DIR) / "scenarios/paper_landing.yaml");
  text.replace(text.find("thrust_to_weight: 1.03"), 22, "thrust_to_weight: 1.06");
  const std::string scenario = (dir_ / "heavier_thrust.yaml").string();
  std::ofstream(scenario) << text;
  const std::string other = (dir_ / "other_plan").string();
  auto r = run_unthrottled("plan '" + scenario + "' --out '" + other + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_rejected(other + "/reference.csv", "the reference was planned for another vehicle");
}

TEST(Fly, WritesThePlanEveryFlightAndTheComparison) {
  const fs::path dir = fs::temp_directory_path() / "unthrottled_fly_test";
  fs::remove_all(dir);
  const auto r = run_unthrottled("fly scenarios/paper_landing.yaml --out '" + dir.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json j = json::parse(r.output);
  for (const char* model : {"full", "averaged", "actuator"}) {
    EXPECT_TRUE(fs::exists(dir / model / "trajectory.csv")) << model;
    EXPECT_TRUE(j["compare"].contains(model)) << model;
  }
  EXPECT_TRUE(fs::exists(dir / "plan" / "reference.csv"));
  EXPECT_TRUE(fs::exists(dir / "compare.json"));
  EXPECT_EQ(j["plan"]["status"], "solved");
  // fly = plan + track: its full-model flight is the one `track` gives on the same plan.
  const auto t = run_unthrottled("track scenarios/paper_landing.yaml --reference '" +
                                 (dir / "plan" / "reference.csv").string() + "' --out '" +
                                 (dir / "again").string() + "'");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_EQ(testing::read_file(dir / "full" / "trajectory.csv"), testing::read_file(dir / "again" / "trajectory.csv"));
  fs::remove_all(dir);
}

TEST(Fly, InfeasiblePlanExits3AndLeavesNothing) {
  const fs::path dir = fs::temp_directory_path() / "unthrottled_fly_infeasible";
  fs::remove_all(dir);
  const auto r = run_unthrottled("fly scenarios/infeasible.yaml --out '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_FALSE(fs::exists(dir / "plan" / "reference.csv"));
  EXPECT_FALSE(fs::exists(dir / "full"));
}

}  // namespace
}  // namespace unthrottled
