// `plan` and `fly` on a spatial scenario: the 3-D plan's files, the flights that track it
// in every model and their comparison, the guided flight of fly and of track, the refusal of what the spatial planner has not (at
// the key's line, nothing written), and exit 3 with no files for an infeasible plan
// (the planner itself: tests/planner/spatial_planner_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace unthrottled {
namespace {
using nlohmann::json;
using testing::kSource;

TEST(SpatialPlanCommand, WritesThe3dReferenceAndPlanJson) {
  const testing::TempDir dir;
  const auto r = testing::run_unthrottled("plan scenarios/spatial_divert.yaml --out " + dir.str());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = testing::read_file((dir / "reference.csv").string());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,sx,sy,roll,delta_bar_1,delta_bar_2,dT,A");
  std::ifstream in(dir / "plan.json");
  const json plan = json::parse(in);
  EXPECT_EQ(plan["status"], "solved");
  EXPECT_EQ(plan["model"], "spatial");
  // The planner's touchdown conditions: within px_tolerance_m (default 0.01 m) of (0, 3).
  EXPECT_LE(plan["touchdown_distance"].get<double>(), 0.01 + 1e-8);
  EXPECT_NEAR(plan["final_state"]["py"].get<double>(), 3.0, 0.01 + 1e-8);
  EXPECT_NEAR(plan["final_state"]["pz"].get<double>(), 0.0, 1e-9);
}

TEST(SpatialPlanCommand, FlyTracksThePlanInEveryModelAndComparesIn3d) {
  const testing::TempDir dir;
  const auto r = testing::run_unthrottled("fly scenarios/spatial_divert.yaml --out " + dir.str());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "compare.json");
  const json summary = json::parse(in);
  EXPECT_EQ(summary["gains"], "tvlqr");
  for (const char* model : {"full", "averaged", "actuator"}) {
    ASSERT_TRUE(summary["compare"].contains(model)) << model;
    EXPECT_TRUE(std::filesystem::exists(dir / model / "trajectory.csv")) << model;
    const json& c = summary["compare"][model];
    EXPECT_TRUE(c["flown_touched_down"].get<bool>()) << model;
    EXPECT_TRUE(c["rms"].contains("py")) << model;
  }
  // The averaged model is the plan's own model: the law follows it to the planner's
  // accuracy (measured 2.2e-3 m over the 9.9 s divert, 1e-4 s at touchdown).
  EXPECT_LT(summary["compare"]["averaged"]["max_position_deviation_m"].get<double>(), 1e-2);
  EXPECT_LT(std::abs(summary["compare"]["averaged"]["touchdown_time_error_s"].get<double>()), 1e-2);
  // compare on the files gives fly's comparison (the CSVs hold every value round-trip).
  const auto c = testing::run_unthrottled("compare " + (dir / "plan" / "reference.csv").string() + " " +
                                          (dir / "full" / "trajectory.csv").string() + " --json");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(json::parse(c.output), summary["compare"]["full"]);
}

// track flies a spatial plan's reference.csv as fly does (the same bytes), and refuses a
// reference whose quaternion is not unit at the row's line.
TEST(SpatialPlanCommand, TrackFliesThePlansReferenceAsFlyDoesAndChecksItsRows) {
  const testing::TempDir dir;
  ASSERT_EQ(testing::run_unthrottled("fly scenarios/spatial_divert.yaml --out " + dir.str() + "/fly").exit_code, 0);
  const std::string reference = (dir / "fly" / "plan" / "reference.csv").string();
  const auto r = testing::run_unthrottled("track scenarios/spatial_divert.yaml --reference " + reference +
                                          " --model actuator --out " + dir.str() + "/track");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::read_file((dir / "track" / "trajectory.csv").string()),
            testing::read_file((dir / "fly" / "actuator" / "trajectory.csv").string()));
  std::string csv = testing::read_file(reference);
  const std::size_t row3 = csv.find('\n', csv.find('\n', csv.find('\n') + 1) + 1) + 1;  // line 4
  std::size_t qw = row3;
  for (int comma = 0; comma < 7; ++comma) qw = csv.find(',', qw) + 1;  // t, p (3), v (3) before qw
  csv.replace(qw, csv.find(',', qw) - qw, "0.9");
  const auto bad = dir / "bad.csv";
  std::ofstream(bad) << csv;
  const auto refused = testing::run_unthrottled("track scenarios/spatial_divert.yaml --reference '" + bad.string() +
                                                "' --out '" + dir.str() + "/bad'");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("bad.csv:4: the quaternion (qw, qx, qy, qz) has norm"), std::string::npos)
      << refused.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

// With a guidance section fly also flies the nominal truth re-planned in flight (the
// spatial guidance: tests/guidance/spatial_guidance_test.cc) and reports it in compare.json
// (--dispersed-run: tests/cli/spatial_montecarlo_test.cc).
TEST(SpatialPlanCommand, FlyAndTrackWithAGuidanceSectionReportTheSameGuidedFlight) {
  const testing::TempDir dir;
  std::string yaml = testing::read_file(kSource + "/scenarios/spatial_divert.yaml");
  yaml.replace(yaml.find("tracking:\n"), 10, "guidance:\n  rate_hz: 2\ntracking:\n");
  const auto file = dir / "guided.yaml";
  std::ofstream(file) << yaml;
  const auto r = testing::run_unthrottled("fly '" + file.string() + "' --out '" + dir.str() + "/fly'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "fly" / "compare.json");
  const json summary = json::parse(in);
  ASSERT_TRUE(summary.contains("guidance"));
  const json& g = summary["guidance"];
  EXPECT_EQ(g["stop_reason"], "touchdown");
  EXPECT_LT(g["touchdown_position_error_m"].get<double>(), 0.1);
  EXPECT_LT(g["touchdown_speed_mps"].get<double>(), 1.0);
  EXPECT_GE(g["replans"].size(), 10u);

  // `track` of the plan's reference.csv flies the same guided flight: it starts on the
  // reference read back (the plan's samples, round-trip digits) and re-plans from the
  // scenario's plan, so its summary's guidance is fly's, every re-plan alike.
  const std::string track = "track '" + file.string() + "' --reference '" + dir.str() + "/fly/plan/reference.csv'";
  const auto t = testing::run_unthrottled(track + " --out '" + dir.str() + "/track'");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const json tracked = json::parse(testing::read_file(dir / "track" / "summary.json"));
  ASSERT_TRUE(tracked.contains("guidance"));
  EXPECT_EQ(tracked["guidance"], g);
  const auto plain = testing::run_unthrottled(track + " --no-guidance --out '" + dir.str() + "/plain'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_FALSE(json::parse(testing::read_file(dir / "plain" / "summary.json")).contains("guidance"));
  EXPECT_EQ(testing::read_file(dir / "plain" / "trajectory.csv"), testing::read_file(dir / "track" / "trajectory.csv"));
}

// scenarios/spatial_divert.yaml with `line` in its planner section: in place of the line of
// the same key, or added first.
std::string divert_with(const std::string& line) {
  std::string yaml = testing::read_file(kSource + "/scenarios/spatial_divert.yaml");
  const std::string section = "planner:\n";
  const std::size_t planner = yaml.find(section);
  const std::size_t same = yaml.find("\n  " + line.substr(0, line.find(':') + 1), planner);
  if (same != std::string::npos) yaml.replace(same + 3, yaml.find('\n', same + 1) - same - 3, line);
  else yaml.replace(planner, section.size(), section + "  " + line + "\n");
  return yaml;
}

TEST(SpatialPlanCommand, RefusesWhatTheSpatialPlannerHasNotAtTheKeysLine) {
  const testing::TempDir dir;
  const struct {
    std::string line, message;
  } cases[] = {{"glide_slope_deg: 20", "planner.glide_slope_deg: the spatial planner has no glide slope"},
               {"initial_guess: file\n  initial_guess_file: x.csv",
                "planner.initial_guess: file: a spatial plan starts from lqr or straight_line"},
               {"initial_guess_file: x.csv", "planner.initial_guess_file: is only used with initial_guess: file"}};
  for (const auto& c : cases) {
    const auto file = dir / "bad.yaml";
    const std::string yaml = divert_with(c.line);
    std::ofstream(file) << yaml;
    const int line = static_cast<int>(std::count(yaml.begin(), yaml.begin() + yaml.find(c.line), '\n')) + 1;
    const auto out = dir / "out";
    const auto r = testing::run_unthrottled("plan '" + file.string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("bad.yaml:" + std::to_string(line) + ": " + c.message), std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  // target_py_m belongs to spatial scenarios.
  std::string planar = testing::read_file(kSource + "/scenarios/paper_landing.yaml");
  planar.replace(planar.find("planner:"), 8, "planner:\n  target_py_m: 1");
  std::ofstream(dir / "planar.yaml") << planar;
  const auto r = testing::run_unthrottled("plan '" + (dir / "planar.yaml").string() + "' --out '" + dir.str() + "/o'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("planner.target_py_m: is only used with a spatial section"), std::string::npos) << r.output;
}

TEST(SpatialPlanCommand, AnInfeasiblePlanExits3AndWritesNothing) {
  const testing::TempDir dir;
  const auto file = dir / "short.yaml";
  // 1.5 s to fall 6 m and divert 5 m: no thrust history lands that (10 segments: quicker).
  std::string yaml = divert_with("final_time_s: 1.5");
  for (const char* key : {"  tf_min_s: 1\n", "  tf_max_s: 30\n", "  segments: 60\n"})
    yaml.erase(yaml.find(key), std::string(key).size());
  yaml.replace(yaml.find("planner:\n"), 9, "planner:\n  segments: 10\n");
  std::ofstream(file) << yaml;
  const auto out = dir / "out";
  const auto r = testing::run_unthrottled("plan '" + file.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("most violated"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "reference.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "plan.json"));
}

// The compressed form on the command line: 12 variables fewer per segment, the same
// touchdown conditions (its optimum against the separated form's: tests/planner/
// spatial_compressed_test.cc).
TEST(SpatialPlanCommand, TheCompressedFormPlansTheLandingWithFewerVariables) {
  const testing::TempDir dir;
  std::ofstream(dir / "compressed.yaml") << divert_with("transcription: hermite_simpson_compressed");
  const auto r = testing::run_unthrottled("plan '" + (dir / "compressed.yaml").string() + "' --out " + dir.str());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "plan.json");
  const json plan = json::parse(in);
  EXPECT_EQ(plan["status"], "solved");
  const int segments = plan["segments"].get<int>();
  EXPECT_EQ(plan["variables"].get<int>(), 15 * (2 * segments + 1) + 1 - 12 * segments);
  EXPECT_LE(plan["touchdown_distance"].get<double>(), 0.01 + 1e-8);
  EXPECT_NEAR(plan["final_state"]["pz"].get<double>(), 0.0, 1e-9);
}

}  // namespace
}  // namespace unthrottled
