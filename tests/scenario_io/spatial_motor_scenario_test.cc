// A spatial scenario with a motor: section: the loaded vehicle at the motor's average thrust
// in all three axes, the hover LQR designed there, the law and the truth plant flying the
// file's motor; a planner section read into the spatial motor problem, and a guidance
// section read (the spatial guidance re-plans the burn in flight).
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

}  // namespace
}  // namespace unthrottled
