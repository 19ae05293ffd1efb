// Scenario validation through the program: every broken file gives one line
// `FILE:LINE: key: what is wrong`, exit code 2, and no output files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::run_unthrottled;

// A valid scenario; line numbers below refer to this text (line 1 = "name: ...").
const std::vector<std::string> kBase = {
    "name: check",                                                         // 1
    "vehicle:",                                                            // 2
    "  mass: 3.0",                                                         // 3
    "  inertia: 0.12",                                                     // 4
    "  lever_arm: 0.52",                                                   // 5
    "  thrust_to_weight: 1.03",                                            // 6
    "  delta_max_deg: 30",                                                 // 7
    "controller:",                                                         // 8
    "  nu_hz: 3",                                                          // 9
    "  thrust_factor: paper",                                              // 10
    "initial_state: {px: -2, pz: 2, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}",  // 11
    "setpoint: {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}",    // 12
    "simulation:",                                                         // 13
    "  steps_per_period: 200",                                             // 14
    "  t_max_s: 20",                                                       // 15
};

class ScenarioValidation : public ::testing::Test {
 protected:

  // Writes kBase with line `line` (1-based) replaced by `text` ("" deletes; line 0 appends).
  std::string write(int line, const std::string& text) {
    std::vector<std::string> lines = kBase;
    if (line == 0) lines.push_back(text);
    else if (text.empty()) lines.erase(lines.begin() + (line - 1));
    else lines[line - 1] = text;
    const std::string path = (dir_ / "s.yaml").string();
    std::ofstream out(path);
    for (const auto& l : lines) out << l << "\n";
    return path;
  }

  // Runs simulate on `path` and checks exit 2, one line, the expected text, no output.
  void expect_error(const std::string& path, const std::string& expected,
                    const std::string& extra_args = "") {
    const std::string out = (dir_ / "out").string();
    const auto r = run_unthrottled("simulate '" + path + "' --out '" + out + "' " + extra_args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos)
        << "expected '" << expected << "' in: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "output was written despite the error";
  }

  const testing::TempDir dir_;  // this test's own folder
};

TEST_F(ScenarioValidation, TheBaseScenarioIsValid) {
  const std::string path = write(0, "");
  const auto r = run_unthrottled("simulate '" + path + "' --out '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(ScenarioValidation, UnknownKey) {
  const std::string p = write(0, "  colour: red");
  // An indented line appended after simulation: belongs to the simulation mapping.
  expect_error(p, p + ":16: simulation.colour: unknown key");
}

TEST_F(ScenarioValidation, UnknownTopLevelKey) {
  const std::string p = write(0, "wings: 2");
  expect_error(p, p + ":16: wings: unknown key");
}

TEST_F(ScenarioValidation, WrongType) {
  const std::string p = write(3, "  mass: heavy");
  expect_error(p, p + ":3: vehicle.mass: expected a number, got 'heavy'");
}

TEST_F(ScenarioValidation, MissingKey) {
  const std::string p = write(4, "");
  expect_error(p, ": vehicle.inertia: missing key");
}

TEST_F(ScenarioValidation, MissingSection) {
  const std::string p = (dir_ / "s.yaml").string();
  std::ofstream out(p);
  for (std::size_t i = 0; i < 12; ++i) out << kBase[i] << "\n";  // drop the simulation section
  out.close();
  expect_error(p, p + ":1: simulation: missing key");
}

TEST_F(ScenarioValidation, ThrustToWeightOutsideTheHoverInterval) {
  const std::string p = write(6, "  thrust_to_weight: 1.2");
  expect_error(p, p + ":6: vehicle.thrust_to_weight: = 1.2 is outside (1, 1.0718)");
  const std::string q = write(6, "  thrust_to_weight: 0.98");
  expect_error(q, q + ":6: vehicle.thrust_to_weight: = 0.98 is outside (1, 1.0718)");
}

TEST_F(ScenarioValidation, TheHoverIntervalFollowsTheThrustFactorModel) {
  // 1/J0(30 deg) = 1.07263 > 2/(1 + cos 30 deg) = 1.07180: T/W = 1.072 is admissible only
  // with the exact Bessel factor.
  const std::string p = write(6, "  thrust_to_weight: 1.072");
  expect_error(p, p + ":6: vehicle.thrust_to_weight: = 1.072 is outside (1, 1.0718)");
  std::vector<std::string> lines = kBase;
  std::ofstream out(p);
  for (std::size_t i = 0; i < lines.size(); ++i)
    out << (i == 5 ? "  thrust_to_weight: 1.072" : i == 9 ? "  thrust_factor: bessel" : lines[i])
        << "\n";
  out.close();
  const auto r = run_unthrottled("lqr '" + p + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(ScenarioValidation, NonPositiveMassAndInertia) {
  const std::string p = write(3, "  mass: -1");
  expect_error(p, p + ":3: vehicle.mass: = -1 must be greater than 0");
  const std::string q = write(4, "  inertia: 0");
  expect_error(q, q + ":4: vehicle.inertia: = 0 must be greater than 0");
}

TEST_F(ScenarioValidation, StepLargerThanAnEighthOfThePeriod) {
  const std::string p = write(14, "  step_s: 0.05");
  expect_error(p, p + ":14: simulation.step_s: = 0.05 is outside (0, 0.0416667], period/8");
}

TEST_F(ScenarioValidation, UnknownThrustFactorModel) {
  const std::string p = write(10, "  thrust_factor: magic");
  expect_error(p, p + ":10: controller.thrust_factor: 'magic' is not one of paper, bessel");
}

TEST_F(ScenarioValidation, NonFiniteNumber) {
  const std::string p = write(9, "  nu_hz: .nan");
  expect_error(p, p + ":9: controller.nu_hz: expected a finite number");
}

TEST_F(ScenarioValidation, YamlSyntaxError) {
  const std::string p = write(5, "  lever_arm: [0.52");
  expect_error(p, p + ":");
  expect_error(p, "YAML syntax error");
}

TEST_F(ScenarioValidation, MissingFile) {
  expect_error((dir_ / "nope.yaml").string(), "nope.yaml: cannot open scenario file");
}

TEST_F(ScenarioValidation, ActuatorModelWithoutActuatorSection) {
  const std::string p = write(0, "");
  expect_error(p, "--model actuator needs an 'actuator' section", "--model actuator");
}

TEST_F(ScenarioValidation, UnknownModelFlag) {
  const std::string p = write(0, "");
  expect_error(p, "--model: 'warp' is not one of full, averaged, actuator", "--model warp");
}

TEST(Simulate, SameScenarioGivesTheSameBytes) {
  const testing::TempDir temp;
  const fs::path& dir = temp.path();
  for (const char* run : {"a", "b"}) {
    const auto r = run_unthrottled("simulate scenarios/paper_landing.yaml --model full --out '" +
                                   (dir / run).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* file : {"trajectory.csv", "summary.json"})
    EXPECT_EQ(testing::read_file(dir / "a" / file), testing::read_file(dir / "b" / file)) << file;
  const std::string csv = testing::read_file(dir / "a" / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,px,pz,vx,vz,theta,q,delta,delta_bar,dT,A");
}

TEST(Lqr, JsonHasTheDocumentedKeys) {
  const auto r = run_unthrottled("lqr scenarios/paper_landing.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"\"K_delta\"", "\"K_dT\"", "\"eigenvalues\"", "\"re\"", "\"im\"",
                          "\"damping\"", "\"frequency\""})
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace unthrottled
