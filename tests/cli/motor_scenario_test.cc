// The scenario's motor: and window: sections through the program: a solid-motor scenario
// loads and flies; every broken variant gives one line `FILE:LINE: key: what`, exit 2, and
// no output files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::run_unthrottled;

// Line numbers below refer to this text (line 1 = "name: ...").
const std::vector<std::string> kMotorBase = {
    "name: solid",                                                          // 1
    "vehicle:",                                                             // 2
    "  mass: 2.4",                                                          // 3
    "  inertia: 0.096",                                                     // 4
    "  lever_arm: 0.45",                                                    // 5
    "  delta_max_deg: 30",                                                  // 6
    "motor:",                                                               // 7
    "  file: " UNTHROTTLED_SOURCE_DIR "/data/motors/AeroTech_G25.eng",      // 8
    "  name: G25",                                                          // 9
    "  ignition_time_s: 0.9",                                               // 10
    "controller:",                                                          // 11
    "  nu_hz: 8",                                                           // 12
    "initial_state: {px: -2, pz: 20, vx: 1, vz: -10, theta_deg: 0, q_deg_s: 0}",  // 13
    "setpoint: {px: 0, pz: 0, vx: 0, vz: -0.3, theta_deg: 0, q_deg_s: 0}",  // 14
    "simulation:",                                                          // 15
    "  steps_per_period: 200",                                              // 16
    "  t_max_s: 10",                                                        // 17
};

class MotorScenario : public ::testing::Test {
 protected:

  // kMotorBase with line `line` (1-based) replaced by `text` ("" deletes; 0 appends).
  std::string write(int line, const std::string& text) {
    std::vector<std::string> lines = kMotorBase;
    if (line == 0) lines.push_back(text);
    else if (text.empty()) lines.erase(lines.begin() + (line - 1));
    else lines[line - 1] = text;
    const std::string path = (dir_ / "s.yaml").string();
    std::ofstream out(path);
    for (const auto& l : lines) out << l << "\n";
    return path;
  }

  void expect_error(const std::string& path, const std::string& expected) {
    const std::string out_dir = (dir_ / "out").string();
    const auto r = run_unthrottled("simulate " + path + " --out " + out_dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(out_dir));
  }

  const testing::TempDir dir_;  // this test's own folder
};

TEST_F(MotorScenario, ShippedSolidLandingLoadsAndFlies) {
  const std::string out_dir = (dir_ / "out").string();
  const auto r = run_unthrottled("simulate scenarios/solid_landing.yaml --out " + out_dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out_dir + "/trajectory.csv")) << r.output;
}

TEST_F(MotorScenario, ConstantThrustKeysAreRejectedWithAMotor) {
  expect_error(write(6, "  delta_max_deg: 30\n  thrust_to_weight: 1.03"),
               "s.yaml:7: vehicle.thrust_to_weight: is not used with a motor section");
}

TEST_F(MotorScenario, MissingMotorFileNamesTheKey) {
  expect_error(write(8, "  file: nowhere.eng"), "s.yaml:8: motor.file: cannot open '");
}

TEST_F(MotorScenario, RelativeMotorFileIsFoundBesideTheScenario) {
  fs::copy_file(UNTHROTTLED_SOURCE_DIR "/data/motors/AeroTech_G25.eng", dir_ / "g.eng");
  const std::string out_dir = (dir_ / "out").string();
  const auto r = run_unthrottled("simulate " + write(8, "  file: g.eng") + " --out " + out_dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(MotorScenario, UnknownMotorNameListsTheFilesMotors) {
  expect_error(write(9, "  name: H128"), "s.yaml:9: motor.name: no motor named 'H128' in ");
}

TEST_F(MotorScenario, MotorTooWeakForTheVehicle) {
  // G25 peaks at 41.18 N: T/W < 1 for 5 kg.
  expect_error(write(3, "  mass: 5.0"), "s.yaml:8: motor.file: motor G25 gives T/W at most 0.8");
}

TEST_F(MotorScenario, VehicleLighterThanThePropellant) {
  expect_error(write(3, "  mass: 0.05"), "s.yaml:8: motor.file: motor G25 burns 0.0625 kg");
}

TEST_F(MotorScenario, MalformedMotorFileNamesItsOwnLine) {
  std::ofstream(dir_ / "bad.eng") << "X 29 124 P 0.06 0.12 Maker\n0.1 30\n0.05 20\n1.0 0\n";
  expect_error(write(8, "  file: bad.eng"), "bad.eng:3: ");
}

TEST_F(MotorScenario, IntegralActionIsRefusedWithAMotor) {
  expect_error(write(12, "  nu_hz: 8\n  integral: {enabled: true, weights: [1, 1]}"),
               "s.yaml:11: controller: integral action is not available with a motor section");
}

TEST_F(MotorScenario, WindowSectionIsValidated) {
  expect_error(write(0, "window:\n  thrust_scale: [1.05, 0.95]"),
               "s.yaml:19: window.thrust_scale: = [1.05, 0.95] must be two finite numbers");
  expect_error(write(0, "window:\n  ignition_points: 1"),
               "s.yaml:19: window.ignition_points: = 1 must be a whole number in [2, 1000]");
  expect_error(write(0, "window:\n  touchdown: {speed_max_m_s: -1}"),
               "window.touchdown.speed_max_m_s: = -1 must be greater than 0");
}

}  // namespace
}  // namespace unthrottled
