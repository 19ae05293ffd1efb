// `unthrottled plan` end to end: the files it writes, warm start from its own output, the
// failure path (exit 3, nothing left behind) and the validation of the planner section
// (exit 2 with FILE:LINE: planner.key: what).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::run_unthrottled;

using testing::kSource;


TEST(PlannerCli, PlanWritesReferenceAndSummary) {
  const testing::TempDir temp;
  const fs::path dir = temp / "paper";
  const auto r = run_unthrottled("plan scenarios/paper_landing_min_time.yaml --json --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = testing::read_file(dir / "reference.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,px,pz,vx,vz,theta,q,delta_bar,dT,A");
  // 60 segments x 10 samples + 1, plus the header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 602);
  const auto j = nlohmann::json::parse(testing::read_file(dir / "plan.json"));
  for (const char* key : {"status", "iterations", "objective", "tf", "solve_time_ms",
                          "max_defect", "nodes"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["nodes"], 61);
  EXPECT_LT(j["max_defect"].get<double>(), 1e-8);
  // --json prints the same summary.
  EXPECT_NE(r.output.find("\"max_defect\""), std::string::npos);

  // Warm start from the file just written lands on the same optimum.
  const fs::path warm = temp / "paper_warm";
  const auto w = run_unthrottled("plan scenarios/paper_landing_min_time.yaml --json --out " +
                                 warm.string() + " --warm-start " + (dir / "reference.csv").string());
  ASSERT_EQ(w.exit_code, 0) << w.output;
  const auto jw = nlohmann::json::parse(testing::read_file(warm / "plan.json"));
  EXPECT_EQ(jw["initial_guess"], "file");
  EXPECT_NEAR(jw["tf"].get<double>(), j["tf"].get<double>(), 1e-6);
  EXPECT_LE(jw["iterations"].get<int>(), j["iterations"].get<int>());
}

TEST(PlannerCli, OtherScenariosSolve) {
  const testing::TempDir temp;
  for (const char* name : {"divert", "vertical", "paper_landing_actuator"}) {
    const fs::path dir = temp / name;
    const auto r = run_unthrottled(std::string("plan scenarios/") + name + ".yaml --out " + dir.string());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_TRUE(fs::exists(dir / "reference.csv")) << name;
  }
}

TEST(PlannerCli, InfeasibleExitsThreeAndLeavesNoFile) {
  const testing::TempDir temp;
  const fs::path dir = temp / "infeasible";
  // A stale reference from an earlier run must not survive either.
  fs::create_directories(dir);
  std::ofstream(dir / "reference.csv") << "stale\n";
  const auto r = run_unthrottled("plan scenarios/infeasible.yaml --out " + dir.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("Ipopt status"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("most violated:"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "reference.csv"));
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
}

// A plan the interior point has not solved within the scenario's max_iterations ends there
// (Ipopt does not run after it): the one-line error names the interior point, not Ipopt.
TEST(PlannerCli, IterationLimitOfTheInteriorPointIsNamedInTheError) {
  const testing::TempDir temp;
  const std::string path =
      testing::scenario_with(temp, "paper_landing.yaml", "planner", "max_iterations: 3", "few_iterations.yaml");
  const auto r = run_unthrottled("plan " + path + " --out " + (temp / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("the interior point stopped (iteration limit) after 3 iterations; most violated:"),
            std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Ipopt"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_FALSE(fs::exists(temp / "out" / "reference.csv"));
}

// The paper scenario with its planner section replaced by `planner` (one key per line,
// starting on the line after "planner:"); returns the file path.
fs::path scenario_with_planner(const fs::path& dir, const std::string& name, const std::string& planner, int* first_line) {
  std::string text = testing::read_file(kSource + "/scenarios/paper_landing_min_time.yaml");
  text = text.substr(0, text.find("\nplanner:") + 1);
  *first_line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 2;
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << text << "planner:\n" << planner;
  return path;
}

TEST(PlannerCli, BadPlannerKeysGiveFileLineErrors) {
  const testing::TempDir temp;
  struct Case {
    std::string name, planner;
    int line_offset;  // line of the offending key after "planner:", 0-based
    std::string message;
  };
  const std::vector<Case> cases = {
      {"unknown", "  segments: 60\n  segmnts: 60\n", 1, "planner.segmnts: unknown key"},
      {"transcription", "  transcription: euler\n", 0,
       "planner.transcription: 'euler' is not one of hermite_simpson, hermite_simpson_separated, "
       "hermite_simpson_compressed, trapezoidal"},
      {"segments", "  objective: min_time\n  segments: 1.5\n", 1,
       "planner.segments: = 1.5 must be a whole number in [2, 2000]"},
      {"objective", "  objective: fastest\n", 0,
       "planner.objective: 'fastest' is not one of min_time, min_effort, weighted_sum"},
      {"tf_order", "  tf_min_s: 5\n  tf_max_s: 2\n", 1,
       "planner.tf_max_s: tf_min_s = 5 exceeds tf_max_s = 2"},
      {"window", "  touchdown_vz_m_s: [0.1, 0.5]\n", 0,
       "planner.touchdown_vz_m_s: needs [min, max] with min <= max <= 0"},
      {"cone", "  glide_slope_deg: 80\n", 0,
       "planner.glide_slope_deg: the initial state lies outside the cone"},
      {"weight", "  objective: min_time\n  time_weight: 2\n", 1,
       "planner.time_weight: is only used with objective: weighted_sum"},
      {"guess", "  initial_guess: file\n", 0, "planner.initial_guess: 'file' needs initial_guess_file"},
      {"number", "  tf_max_s: soon\n", 0, "planner.tf_max_s: expected a number, got 'soon'"},
  };
  for (const Case& c : cases) {
    int first_line = 0;
    const fs::path path = scenario_with_planner(temp.path(), c.name, c.planner, &first_line);
    const auto r = run_unthrottled("plan " + path.string() + " --out " + (temp / c.name).string());
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    const std::string where = path.string() + ":" + std::to_string(first_line + c.line_offset) + ": ";
    EXPECT_NE(r.output.find(where + c.message), std::string::npos)
        << c.name << ": expected '" << where << c.message << "' in\n" << r.output;
  }
}

// The compressed Hermite-Simpson form has no motor phase: a motor scenario that asks for it
// is an input error at the key.
TEST(PlannerCli, CompressedFormWithAMotorIsAnInputError) {
  const testing::TempDir temp;
  std::string text = testing::read_file(kSource + "/scenarios/solid_landing.yaml");
  const std::string key = "transcription: hermite_simpson\n";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  text.replace(at, key.size(), "transcription: hermite_simpson_compressed\n");
  for (std::size_t d = text.find("../data/"); d != std::string::npos; d = text.find("../data/"))
    text.replace(d, 8, kSource + "/data/");  // the motor file, from the temporary folder
  const fs::path path = temp / "solid_compressed.yaml";
  std::ofstream(path) << text;
  const auto r = run_unthrottled("plan " + path.string() + " --out " + (temp / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(path.string() + ":" + std::to_string(line) +
                          ": planner.transcription: the compressed form has no motor phase"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace unthrottled
