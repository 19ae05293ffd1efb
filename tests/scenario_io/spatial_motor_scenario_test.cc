// A spatial scenario with a motor: section: the loaded vehicle at the motor's average thrust
// in all three axes, the hover LQR designed there, the law and the truth plant flying the
// file's motor; a planner section read into the spatial motor problem, a guidance section
// read (the spatial guidance re-plans the burn in flight), and a window section read as a
// planar scenario's (its bad ranges refused at their line).
#include <gtest/gtest.h>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

TEST(SpatialMotorScenario, LoadedVehicleAtTheAverageThrustCarriesTheMotorToLawAndPlant) {
  const Scenario s = parse_scenario(testing::spatial_motor_scenario_yaml(), "s.yaml");
  ASSERT_TRUE(s.spatial);
  ASSERT_TRUE(s.motor);
  const spatial::Vehicle& v = s.spatial->vehicle;
  EXPECT_EQ(v.mass, 2.4);
  EXPECT_EQ(v.inertia, Eigen::Vector3d(0.096, 0.096, 0.003));
  EXPECT_EQ(v.thrust, total_impulse(s.motor->curve()) / burn_time(s.motor->curve()));
  // The hover LQR of the spatial model at that vehicle, built here from the keys.
  spatial::Vehicle expected;
  expected.mass = 2.4;
  expected.inertia = Eigen::Vector3d(0.096, 0.096, 0.003);
  expected.lever_arm = 0.45;
  expected.thrust = v.thrust;
  expected.delta_max = 30.0 * testing::kDeg;
  const LqrResult lqr = scenario_spatial_lqr(s);
  const LqrResult direct = spatial::hover_lqr(expected, s.spatial->q_diag, s.spatial->r_diag);
  EXPECT_LT((lqr.K - direct.K).cwiseAbs().maxCoeff(), 1e-12);
  for (PlantModel model : {PlantModel::kFull, PlantModel::kAveraged, PlantModel::kActuator}) {
    const spatial::FlightSetup f = scenario_spatial_flight(s, model);
    ASSERT_TRUE(f.law.motor);
    EXPECT_EQ(f.plant_motor, f.law.motor);
    EXPECT_EQ(f.law.motor->ignition_time(), 0.3);
    EXPECT_EQ(f.law.motor->curve().name, "G25");
    EXPECT_EQ(f.plant.mass, 2.4);  // loaded: the motor burns from it
  }
  EXPECT_TRUE(scenario_spatial_campaign(s).law.motor);
}

TEST(SpatialMotorScenario, PlannerSectionPlansTheMotorAndGuidanceSectionIsRead) {
  const Scenario s = parse_scenario(testing::spatial_motor_scenario_yaml("planner:\n  segments: 30\n"), "s.yaml");
  const spatial::PlanProblem p = scenario_spatial_plan_problem(s);
  ASSERT_TRUE(p.motor);
  EXPECT_EQ(p.motor->curve().name, "G25");
  const std::string guided =
      testing::spatial_motor_scenario_yaml("planner:\n  segments: 30\nguidance:\n  rate_hz: 2\n");
  const Scenario g = parse_scenario(guided, "s.yaml");
  ASSERT_TRUE(g.guidance);
  EXPECT_EQ(g.guidance->rate_hz, 2.0);
}

// The window section beside a motor and a spatial section: its grid and criteria as given
// (the degree key converted to rad), and a range given backwards refused at its line.
TEST(SpatialMotorScenario, WindowSectionIsReadAndABackwardsRangeIsRefusedAtItsLine) {
  const Scenario s = parse_scenario(
      testing::spatial_motor_scenario_yaml("planner:\n  segments: 30\n"
                                           "window:\n  ignition_error_s: [-0.05, 0.1]\n  ignition_points: 3\n"
                                           "  thrust_scale: [0.97, 1.02]\n  thrust_points: 4\n"
                                           "  touchdown: {position_error_max_m: 0.4, speed_max_m_s: 0.8, tilt_max_deg: 5}\n"),
      "s.yaml");
  ASSERT_TRUE(s.window);
  const WindowGrid& g = s.window->grid;
  EXPECT_EQ(g.ignition_error_min, -0.05);
  EXPECT_EQ(g.ignition_error_max, 0.1);
  EXPECT_EQ(g.ignition_points, 3);
  EXPECT_EQ(g.thrust_scale_min, 0.97);
  EXPECT_EQ(g.thrust_scale_max, 1.02);
  EXPECT_EQ(g.thrust_points, 4);
  EXPECT_EQ(s.window->criteria.position_error_max, 0.4);
  EXPECT_EQ(s.window->criteria.speed_max, 0.8);
  EXPECT_NEAR(s.window->criteria.tilt_max, 5.0 * testing::kDeg, 1e-15);
  const std::string backwards =
      testing::spatial_motor_scenario_yaml("planner:\n  segments: 30\nwindow:\n  thrust_scale: [1.02, 0.97]\n");
  testing::expect_load_error([&](const std::string&) { return parse_scenario(backwards, "s.yaml"); }, "",
                             "s.yaml:25: window.thrust_scale", "the first below the second");
}

}  // namespace
}  // namespace unthrottled
