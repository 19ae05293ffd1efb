// Flying the plan through the program: plan, track with each model, compare (the
// comparison itself is checked on known answers in tests/mission/compare_test.cc); the --gains flag
// (TVLQR against constant gains), and bad references.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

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
    dir_ = std::make_unique<testing::TempDir>("track");
    const auto r = run_unthrottled("plan scenarios/paper_landing_min_time.yaml --out '" + plan_dir() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static fs::path dir() { return dir_->path(); }
  static std::string plan_dir() { return (dir() / "plan").string(); }
  static std::string reference() { return (dir() / "plan" / "reference.csv").string(); }

  // Tracks with `model` (and extra flags) and returns the comparison JSON.
  static json track_and_compare(const std::string& model, const std::string& extra = "",
                                const std::string& scenario = "scenarios/paper_landing_min_time.yaml",
                                const std::string& ref = reference()) {
    const std::string out = (dir() / ("flown_" + model + extra.substr(0, extra.find(' ')))).string();
    auto r = run_unthrottled("track " + scenario + " --reference '" + ref + "' --model " + model +
                             " --out '" + out + "' " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = run_unthrottled("compare '" + ref + "' '" + out + "/trajectory.csv' --json");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return json::parse(r.output);
  }

  static std::unique_ptr<testing::TempDir> dir_;
};
std::unique_ptr<testing::TempDir> TrackPaperLanding::dir_;

// The full model (3 Hz oscillation) on the min-time plan. Measured: touchdown 7.8 mm from
// the planned point, vz 0.049 m/s faster than planned, max deviation 0.078 m.
TEST_F(TrackPaperLanding, FullModelLandsOnThePlan) {
  const json c = track_and_compare("full");
  EXPECT_TRUE(c["flown_touched_down"].get<bool>());
  EXPECT_LT(c["touchdown_position_error_m"].get<double>(), 0.03);
  EXPECT_LT(std::abs(c["touchdown_vz_mps"].get<double>() - c["planned_touchdown_vz_mps"].get<double>()), 0.1);
  EXPECT_LT(c["max_position_deviation_m"].get<double>(), 0.20);
}

// The actuator lags the commanded oscillation; measured touchdown 0.092 m from the plan.
TEST_F(TrackPaperLanding, ActuatorModelStillLandsWithin25cm) {
  const json c = track_and_compare("actuator");
  EXPECT_TRUE(c["flown_touched_down"].get<bool>());
  EXPECT_LT(c["touchdown_position_error_m"].get<double>(), 0.25);
}

// The averaged model is the plan's own model: what is left is the difference between the
// plan's input interpolant and the law's state feedback inside a step, and RK4. Measured:
// max deviation 9.8e-5 m, touchdown 1.4e-5 m from the planned point.
TEST_F(TrackPaperLanding, AveragedModelReproducesThePlanWithinAFractionOfAMillimetre) {
  const json c = track_and_compare("averaged");
  EXPECT_LT(c["max_position_deviation_m"].get<double>(), 5e-4);
  EXPECT_LT(c["touchdown_position_error_m"].get<double>(), 7e-5);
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

// Tracks `ref` with the scenario and `gains` ("" for the scenario's own choice); returns the
// flown trajectory.csv and the x-z RMS position deviation from the plan.
struct Tracked {
  std::string trajectory;
  double rms_position_m = 0.0;
};
Tracked track_with_gains(const std::string& scenario, const std::string& ref,
                         const std::string& gains, const fs::path& out) {
  Tracked t;
  auto r = run_unthrottled("track " + scenario + " --reference '" + ref + "'" +
                           (gains.empty() ? "" : " --gains " + gains) + " --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run_unthrottled("compare '" + ref + "' '" + (out / "trajectory.csv").string() + "' --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json c = json::parse(r.output);
  t.rms_position_m = std::hypot(c["rms"]["px"].get<double>(), c["rms"]["pz"].get<double>());
  t.trajectory = testing::read_file(out / "trajectory.csv");
  return t;
}

// --gains overrides the scenario's tracking.gains both ways: divert.yaml and
// solid_landing.yaml (both tvlqr) flown with --gains constant; the flag naming the scenario's
// own choice changes nothing. On the divert, TVLQR tracks the plan more closely: measured RMS
// position 0.117 m against 0.191 m with constant gains (ratio 0.61) on the plan ldl finds
// (tf 6.753 s); the ratio depends on the local optimum (0.27 on the 6.884 s one, 0.14
// on MUMPS's 6.719 s one), so the bound is 0.75.
TEST(TrackGains, TheFlagChoosesTheGains) {
  const testing::TempDir dir;
  auto r = run_unthrottled("plan scenarios/divert.yaml --out '" + (dir / "divert").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string divert_ref = (dir / "divert" / "reference.csv").string();
  const Tracked own = track_with_gains("scenarios/divert.yaml", divert_ref, "", dir / "d_own");
  const Tracked constant = track_with_gains("scenarios/divert.yaml", divert_ref, "constant", dir / "d_constant");
  const Tracked tvlqr = track_with_gains("scenarios/divert.yaml", divert_ref, "tvlqr", dir / "d_tvlqr");
  ASSERT_FALSE(own.trajectory.empty());
  EXPECT_EQ(tvlqr.trajectory, own.trajectory);
  EXPECT_NE(constant.trajectory, own.trajectory);
  std::printf("divert RMS position: constant %.4f m, tvlqr %.4f m\n", constant.rms_position_m,
              tvlqr.rms_position_m);
  EXPECT_LT(tvlqr.rms_position_m, 0.75 * constant.rms_position_m);

  r = run_unthrottled("plan scenarios/solid_landing.yaml --out '" + (dir / "solid").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string solid_ref = (dir / "solid" / "reference.csv").string();
  const Tracked solid_own = track_with_gains("scenarios/solid_landing.yaml", solid_ref, "", dir / "s_own");
  const Tracked solid_tvlqr = track_with_gains("scenarios/solid_landing.yaml", solid_ref, "tvlqr", dir / "s_tvlqr");
  const Tracked solid_constant =
      track_with_gains("scenarios/solid_landing.yaml", solid_ref, "constant", dir / "s_constant");
  ASSERT_FALSE(solid_own.trajectory.empty());
  EXPECT_EQ(solid_tvlqr.trajectory, solid_own.trajectory);
  EXPECT_NE(solid_constant.trajectory, solid_own.trajectory);
  EXPECT_EQ(run_unthrottled("track scenarios/divert.yaml --reference '" + divert_ref +
                            "' --gains lqr --out '" + (dir / "bad").string() + "'").exit_code, 2);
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
    const std::string path = (dir() / (name + ".csv")).string();
    std::ofstream out(path);
    for (const auto& l : lines) out << l << "\n";
    return path;
  }
  static void expect_rejected(const std::string& path, const std::string& message,
                              const std::string& scenario = "scenarios/paper_landing_min_time.yaml") {
    const std::string out = (dir() / "bad_out").string();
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
  std::string text = testing::read_file(fs::path(UNTHROTTLED_SOURCE_DIR) / "scenarios/paper_landing_min_time.yaml");
  text.replace(text.find("thrust_to_weight: 1.03"), 22, "thrust_to_weight: 1.06");
  const std::string scenario = (dir() / "heavier_thrust.yaml").string();
  std::ofstream(scenario) << text;
  const std::string other = (dir() / "other_plan").string();
  auto r = run_unthrottled("plan '" + scenario + "' --out '" + other + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_rejected(other + "/reference.csv", "the reference was planned for another vehicle");
}

TEST(Fly, WritesThePlanEveryFlightAndTheComparison) {
  const testing::TempDir temp;
  const fs::path dir = temp / "fly";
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
}

// `track` with a guidance section flies the guided flight that starts on the given
// reference and re-plans from the scenario's plan warm-started from it: on the reference
// `fly` planned for the same scenario, `fly`'s guided flight. Measured: touchdown position
// errors equal to 1.1e-15 m (both re-plan from the same solution; the reference.csv numbers
// round-trip), 9 re-plans, all solved. --no-guidance flies the reference alone; --guidance
// on a scenario without a guidance section is bad input.
TEST(TrackGuidance, GuidedFlightOfTheReferenceIsFlysGuidedFlight) {
  const testing::TempDir temp;
  const std::string scenario = "scenarios/paper_landing_guided.yaml";
  auto r = run_unthrottled("fly " + scenario + " --out '" + (temp / "fly").string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json fly_guided = json::parse(r.output)["guidance"];
  const std::string ref = (temp / "fly" / "plan" / "reference.csv").string();
  r = run_unthrottled("track " + scenario + " --reference '" + ref + "' --out '" + (temp / "track").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json summary = json::parse(testing::read_file(temp / "track" / "summary.json"));
  ASSERT_TRUE(summary.contains("guidance"));
  const json& g = summary["guidance"];
  EXPECT_TRUE(g["guided"]["success"].get<bool>());
  EXPECT_NEAR(g["guided"]["position_error_m"].get<double>(),
              fly_guided["guided"]["position_error_m"].get<double>(), 1e-9);
  EXPECT_NEAR(g["guided"]["stop_time_s"].get<double>(), fly_guided["guided"]["stop_time_s"].get<double>(), 1e-9);
  EXPECT_EQ(g["replans"]["replans"], fly_guided["replans"]["replans"]);
  EXPECT_GE(g["replans"]["replans"].get<int>(), 8);  // 2 Hz from 0.5 s to ~4.5 s
  EXPECT_EQ(g["replans"]["replan_failures"].get<int>(), 0);
  // replans.csv: a header and one row per re-plan.
  std::stringstream rows(testing::read_file(temp / "track" / "guided" / "replans.csv"));
  int lines = 0;
  for (std::string line; std::getline(rows, line);) ++lines;
  EXPECT_EQ(lines, 1 + g["replans"]["replans"].get<int>());
  EXPECT_TRUE(fs::exists(temp / "track" / "guided" / "trajectory.csv"));

  r = run_unthrottled("track " + scenario + " --reference '" + ref + "' --no-guidance --out '" +
                      (temp / "plain").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(temp / "plain" / "guided"));
  EXPECT_FALSE(json::parse(testing::read_file(temp / "plain" / "summary.json")).contains("guidance"));
  EXPECT_EQ(testing::read_file(temp / "plain" / "trajectory.csv"), testing::read_file(temp / "track" / "trajectory.csv"));

  r = run_unthrottled("track scenarios/paper_landing.yaml --reference '" + ref + "' --guidance --out '" +
                      (temp / "none").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("guidance"), std::string::npos) << r.output;
}

TEST(Fly, InfeasiblePlanExits3AndLeavesNothing) {
  const testing::TempDir temp;
  const fs::path dir = temp / "fly";
  const auto r = run_unthrottled("fly scenarios/infeasible.yaml --out '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_FALSE(fs::exists(dir / "plan" / "reference.csv"));
  EXPECT_FALSE(fs::exists(dir / "full"));
}

}  // namespace
}  // namespace unthrottled
