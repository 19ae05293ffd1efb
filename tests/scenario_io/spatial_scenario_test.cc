// Spatial scenarios from the file to the flight: the shipped ones land (regulation law,
// full and actuator models; the conical law in every model), and bad spatial sections are
// refused at their line (through the program: tests/cli/spatial_scenario_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled {
namespace {
using testing::kSource;

// The shipped spatial landing touches down within 0.1 m of the pad and below 1 m/s in the
// full and the actuator models (measured: 0.019 m at 0.34 m/s and 0.053 m at 0.40 m/s).
TEST(SpatialScenario, ShippedLandingTouchesDownOnThePadSoftlyInTheFullAndActuatorModels) {
  const Scenario s = load_scenario(kSource + "/scenarios/spatial_landing.yaml");
  ASSERT_TRUE(s.spatial);
  for (const SpatialModelFlight& f : simulate_spatial_scenario(s, {PlantModel::kFull, PlantModel::kActuator})) {
    ASSERT_EQ(f.record.stop_reason, StopReason::kTouchdown) << to_string(f.record.model);
    const spatial::State& x = f.record.x.back();
    const double miss = x.head<2>().norm();
    const double speed = x.segment<3>(spatial::state::kVx).norm();
    EXPECT_LT(miss, 0.1) << to_string(f.record.model);
    EXPECT_LT(speed, 1.0) << to_string(f.record.model);
    // It started 1 m out of the plane of its 2 m approach: both axes were steered.
    EXPECT_GT(std::abs(f.record.x.front()[spatial::state::kPy]), 0.9);
  }
}

// The conical law shares the gimbal cone between the mean deflection and the amplitude:
// the same landing lands in every model (measured: full 0.027 m at 0.34 m/s, actuator
// 0.047 m at 0.39 m/s; clipping the whole command instead crashed the actuator model at
// 1.1 m/s, 0.51 m off).
TEST(SpatialScenario, ConicalLawLandsInEveryModel) {
  const testing::TempDir dir;
  std::string text = testing::read_file(kSource + "/scenarios/spatial_landing.yaml");
  const std::string word = "oscillation: inner_axis";
  ASSERT_NE(text.find(word), std::string::npos);
  text.replace(text.find(word), word.size(), "oscillation: conical");
  std::ofstream(dir / "conical.yaml") << text;
  const Scenario s = load_scenario((dir / "conical.yaml").string());
  for (const SpatialModelFlight& f : simulate_spatial_scenario(s)) {
    ASSERT_EQ(f.record.stop_reason, StopReason::kTouchdown) << to_string(f.record.model);
    const spatial::State& x = f.record.x.back();
    EXPECT_LT(x.head<2>().norm(), 0.1) << to_string(f.record.model);
    EXPECT_LT(x.segment<3>(spatial::state::kVx).norm(), 1.0) << to_string(f.record.model);
  }
}

std::string spatial_with(const testing::TempDir& dir, const std::string& line) {
  return testing::scenario_with(dir, "spatial_landing.yaml", "spatial", line, "bad.yaml");
}

TEST(SpatialScenario, BadSpatialSectionsAreRefusedAtTheirLine) {
  const testing::TempDir dir;
  auto load = [](const std::string& p) { return load_scenario(p); };
  testing::expect_load_error(load, spatial_with(dir, "oscillation: spiral"), ":18: spatial.oscillation",
                             "'spiral' is not one of inner_axis, outer_axis, conical");
  testing::expect_load_error(load, spatial_with(dir, "roll_torque_max_n_m: -1"), ":18: spatial.roll_torque_max_n_m",
                             "must be greater than 0");
  testing::expect_load_error(load, spatial_with(dir, "misalignment_deg: [0, 20]"), ":18: spatial.misalignment_deg",
                             "10");
  // A planar initial_state beside the spatial section, and a tilt of 90 deg.
  std::string text = testing::read_file(kSource + "/scenarios/spatial_landing.yaml");
  std::ofstream(dir / "both.yaml") << text << "initial_state: {px: 0, pz: 1, vx: 0, vz: 0, theta_deg: 0, q_deg_s: 0}\n";
  testing::expect_load_error(load, (dir / "both.yaml").string(), "initial_state",
                             "is not used with a spatial section");
  const std::string tilted = "{px: -2, py: 1, pz: 2, vx: 0, vy: -0.3, vz: 0, wz_deg_s: 10}";
  text.replace(text.find(tilted), tilted.size(), "{px: -2, py: 1, pz: 2, tilt_x_deg: 70, tilt_y_deg: 70}");
  std::ofstream(dir / "tilted.yaml") << text;
  testing::expect_load_error(load, (dir / "tilted.yaml").string(), "spatial.initial_state.tilt_x_deg",
                             "below 90 deg");
  // A bad value amid a state's vector components is an error, not a half-filled vector
  // (an Eigen comma initializer left unfinished asserts; found by fuzz_loaders).
  text.replace(text.find("tilt_x_deg: 70, tilt_y_deg: 70}"), 31, "vy: fast, wy_deg_s: 1}");
  std::ofstream(dir / "word.yaml") << text;
  testing::expect_load_error(load, (dir / "word.yaml").string(), "spatial.initial_state.vy", "number");
  std::string setpoint = testing::read_file(kSource + "/scenarios/spatial_landing.yaml");
  setpoint.replace(setpoint.find("vz: -0.3}"), 9, "vz: down}");
  std::ofstream(dir / "setpoint.yaml") << setpoint;
  testing::expect_load_error(load, (dir / "setpoint.yaml").string(), "spatial.setpoint.vz", "number");
}

// controller.pitch_swing on a spatial scenario: the single-axis oscillation swings the body in
// one plane, so g is the planar loop's of that plane. The axisymmetric vehicle's g equals the
// planar paper vehicle's from its own 6-state LQR (paper_landing_dispersed.yaml: the same
// vehicle, weights and actuator) for the inner axis, and for the outer axis by the mirror
// symmetry of the y-z plane; the conical oscillation is refused.
TEST(SpatialScenario, PitchSwingGainIsThePlanarLoopsOfTheOscillationsPlane) {
  const testing::TempDir dir;
  const double planar = load_scenario(kSource + "/scenarios/paper_landing_dispersed.yaml")
                            .controller.thrust_factor_model.amplitude_gain;
  ASSERT_GT(planar, 1.5);  // behind the 50 rad/s actuator (controller/pitch_swing.h)
  std::string text = testing::read_file(kSource + "/scenarios/spatial_landing.yaml");
  text.replace(text.find("controller:\n"), 12, "controller:\n  pitch_swing: true\n");
  for (const char* oscillation : {"inner_axis", "outer_axis"}) {
    std::string variant = text;
    variant.replace(variant.find("oscillation: inner_axis"), 23, std::string("oscillation: ") + oscillation);
    const std::string path = (dir / (std::string(oscillation) + ".yaml")).string();
    std::ofstream(path) << variant;
    const double g = load_scenario(path).controller.thrust_factor_model.amplitude_gain;
    RecordProperty(std::string(oscillation) + "_gain", std::to_string(g));
    EXPECT_NEAR(g, planar, 1e-9) << oscillation;
  }
  text.replace(text.find("oscillation: inner_axis"), 23, "oscillation: conical");
  std::ofstream(dir / "conical.yaml") << text;
  testing::expect_load_error([](const std::string& p) { return load_scenario(p); },
                             (dir / "conical.yaml").string(), "controller",
                             "not available with the conical oscillation");
}

}  // namespace
}  // namespace unthrottled
