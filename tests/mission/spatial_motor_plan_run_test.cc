// A spatial scenario with a solid motor planned through the library (mission/spatial_plan_run.h,
// scenario_spatial_plan_problem): the scenario file cannot carry both sections yet, so the
// planar solid_landing.yaml is given a spatial section in the x-z plane here. Its plan is the
// planar scenario's (the planar embedding, independently solved from each planner's own
// ignition guess), and its outputs carry the coast.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "unthrottled/mission/plan_run.h"
#include "unthrottled/mission/spatial_plan_run.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/attitude.h"
#include "spatial_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {

// solid_landing.yaml (G25, objective centered) with the spatial lander in the x-z plane.
Scenario spatial_solid_landing() {
  Scenario s = load_scenario(testing::kSource + "/scenarios/solid_landing.yaml");
  SpatialSettings spatial;
  spatial.vehicle = spatial::axisymmetric(s.vehicle, testing::kRollInertia);
  spatial.initial_state = spatial::from_planar(s.initial_state);
  s.spatial = spatial;
  return s;
}

// The spatial problem holds the scenario's motor, and `plan` on it returns the planar
// scenario's plan: objective within 1e-8 relative, ignition time within 1e-6 s (measured
// 3.5e-9 and 2.3e-10 s; the two solves start from different guesses). reference.csv starts at
// t = 0 on the initial state, with no thrust increment and no oscillation on the coast, and
// plan.json reports the ignition.
TEST(SpatialMotorPlanRun, PlansTheSpatialScenarioWithItsMotorAsThePlanarOne) {
  const Scenario s = spatial_solid_landing();
  const spatial::PlanProblem problem = scenario_spatial_plan_problem(s);
  ASSERT_TRUE(problem.motor.has_value());
  EXPECT_EQ(problem.motor->curve().name, s.motor->curve().name);
  const SpatialPlanRun run = plan_spatial_scenario(s);
  ASSERT_TRUE(run.solved()) << run.result.final_attempt().message << " " << run.result.most_violated;
  Scenario planar_scenario = s;
  planar_scenario.spatial.reset();
  const PlanRun planar = plan_scenario(planar_scenario);
  ASSERT_EQ(planar.result.status, PlanStatus::kSolved);
  const double objective = std::abs(run.result.objective / planar.result.objective - 1.0);
  const double ignition = std::abs(run.result.trajectory.ignition_time - planar.result.ignition_time());
  RecordProperty("differences", testing::scientific(objective) + " " + testing::scientific(ignition));
  EXPECT_LT(objective, 1e-8);
  EXPECT_LT(ignition, 1e-6);

  const SpatialPlannedSamples samples = spatial_planned_samples(run);
  ASSERT_GT(samples.t.size(), 2u);
  EXPECT_EQ(samples.t.front(), 0.0);
  EXPECT_LT((samples.x.front() - s.spatial->initial_state).cwiseAbs().maxCoeff(), 1e-9);
  int coast_rows = 0;
  for (std::size_t i = 0; i < samples.t.size() && samples.t[i] < run.result.trajectory.ignition_time; ++i) {
    EXPECT_EQ(samples.u[i][spatial::input::kThrustIncrement], 0.0);
    EXPECT_EQ(samples.amplitude[i], 0.0);
    ++coast_rows;
  }
  EXPECT_GT(coast_rows, 0);
  const nlohmann::ordered_json j = spatial_plan_json(s, run);
  EXPECT_EQ(j["motor"], s.motor->curve().name);
  EXPECT_EQ(j["ignition_time"].get<double>(), run.result.trajectory.ignition_time);
  EXPECT_LE(j["powered_duration"].get<double>(), s.motor->burn_time() - s.planner->burnout_margin + 1e-9);
}

}  // namespace
}  // namespace unthrottled
