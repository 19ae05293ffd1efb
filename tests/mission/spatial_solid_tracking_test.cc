// Tracking a spatial solid-motor plan against the planar toolkit: solid_landing.yaml's plan
// lifted into the x-z plane (its motor lit at the planned ignition) and flown by the spatial
// tracking law in every plant model is the planar tracked flight; and the spatial plan of the
// same scenario, planned and flown by the spatial mission path alone, lands where the
// planar one does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/mission/spatial_plan_run.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled {
namespace {

constexpr PlantModel kModels[] = {PlantModel::kFull, PlantModel::kAveraged, PlantModel::kActuator};

// solid_landing.yaml with an actuator (the actuator model flies too) and, for the spatial
// flights, the lander made axisymmetric in the x-z plane with the planar weights in their
// spatial layout (the section's defaults).
Scenario planar_solid_landing() {
  Scenario s = load_scenario(testing::kSource + "/scenarios/solid_landing.yaml");
  s.actuator = Actuator{};
  return s;
}

Scenario in_plane(const Scenario& planar) {
  Scenario s = planar;
  SpatialSettings spatial;
  spatial.vehicle = spatial::axisymmetric(planar.vehicle, testing::kRollInertia);
  spatial.initial_state = spatial::from_planar(planar.initial_state);
  s.spatial = spatial;
  return s;
}

const PlanRun& planar_plan() {
  static const PlanRun run = [] {
    PlanRun r = plan_scenario(planar_solid_landing());
    if (!r.solved()) throw std::runtime_error("solid_landing did not plan");
    return r;
  }();
  return run;
}

// The lifted plan's reference (the coast, ignition, the burn with T(t), m(t), J(t)) with its
// TVLQR gains flies the planar tracked flight step for step in every model: measured full
// 1.9e-13, averaged 9.9e-14, actuator 3.8e-12 (m, m/s, rad, rad/s); bound 1e-10. (Tighter
// than the paper landing's 5.9e-9, SpatialTvlqr.PlanarEmbedding*, whose pitch swings far
// more between samples, where the quaternion and theta interpolants part.)
TEST(SpatialSolidTracking, PlanarEmbeddingOfTheMotorPlanIsThePlanarTrackedFlightInEveryModel) {
  const Scenario planar = planar_solid_landing();
  const Scenario spatial_scenario = in_plane(planar);
  const ReferenceTrajectory reference = planned_reference(planar, planar_plan());
  ASSERT_TRUE(reference.motor);
  const std::vector<PlantModel> models(std::begin(kModels), std::end(kModels));
  std::vector<FlightSetup> planar_setups = tracking_setups(planar, reference, models);
  std::vector<spatial::FlightSetup> spatial_setups =
      spatial_tracking_setups(spatial_scenario, testing::lifted_reference(reference, spatial_scenario.spatial->vehicle),
                              models);
  for (std::size_t m = 0; m < models.size(); ++m) {
    const std::string model = to_string(models[m]);
    ASSERT_TRUE(spatial_setups[m].law.motor && spatial_setups[m].plant_motor) << model;
    EXPECT_EQ(spatial_setups[m].law.motor->ignition_time(), reference.motor->ignition_time()) << model;
    const FlightRecord p = fly(planar_setups[m]);
    const spatial::FlightRecord s = spatial::fly(spatial_setups[m]);
    ASSERT_EQ(p.stop_reason, StopReason::kTouchdown) << model;
    ASSERT_EQ(p.x.size(), s.x.size()) << model;
    ASSERT_GT(p.t.back(), reference.motor->ignition_time() + 1.0) << model << ": the flight ends early in the burn";
    double worst = 0.0;
    for (std::size_t k = 0; k < p.x.size(); ++k) {
      worst = std::max(worst, (spatial::to_planar(s.x[k]) - p.x[k]).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(s.control[k].delta[1] - p.control[k].delta));
      worst = std::max(worst, std::abs(s.control[k].amplitude - p.control[k].amplitude));
    }
    std::printf("planar embedding of the tracked motor plan, %s: max difference %.3e over %zu steps\n",
                model.c_str(), worst, p.x.size());
    RecordProperty(model + "_max_difference", testing::scientific(worst));
    EXPECT_LT(worst, 1e-10) << model;
  }
}

// The spatial mission path alone (plan_spatial_scenario, spatial_planned_reference,
// fly_spatial_plan) on the in-plane scenario lands where the planar fly_plan does. The two
// plans agree at their points (states 3.1e-8, SpatialMotorPlanner.PlanarEmbedding*), but
// their references part between them: the planar planner's thrust input is dT, quadratic per
// segment, the spatial one's A^2 (dT = T(t) (a(A) - 1)); measured 2.2e-2 N apart in dT at the
// reference samples, in the first 0.1 s of the burn where the G25's T(t) rises steeply, and
// at touchdown 2.2e-5 m in px, 6.3e-6 m/s in vz, 6.4e-5 s in time (full model); bounds
// 1e-4 m, 3e-5 m/s, 3e-4 s (about 4x).
TEST(SpatialSolidTracking, SpatialPlanFlownLandsWhereThePlanarPlanFlownDoes) {
  Scenario planar = planar_solid_landing();
  planar.tracking.models = {PlantModel::kFull};
  const Scenario spatial_scenario = in_plane(planar);
  const SpatialPlanRun run = plan_spatial_scenario(spatial_scenario);
  ASSERT_TRUE(run.solved()) << run.result.most_violated;
  const std::vector<SpatialTrackedFlight> flights = fly_spatial_plan(spatial_scenario, run);
  const std::vector<TrackedFlight> planar_flights = fly_plan(planar, planar_plan());
  ASSERT_EQ(flights.size(), 1u);
  ASSERT_EQ(planar_flights.size(), 1u);
  const spatial::FlightRecord& s = flights[0].flight.record;
  const FlightRecord& p = planar_flights[0].flight.record;
  ASSERT_EQ(s.stop_reason, StopReason::kTouchdown);
  ASSERT_EQ(p.stop_reason, StopReason::kTouchdown);
  const ReferenceTrajectory planar_reference = planned_reference(planar, planar_plan());
  const spatial::ReferenceTrajectory reference = spatial_planned_reference(spatial_scenario, run);
  double input_apart = 0.0;
  for (std::size_t k = 0; k < reference.t.size(); ++k)
    input_apart = std::max(input_apart, std::abs(reference.u[k][spatial::input::kThrustIncrement] -
                                                 reference_at(planar_reference, reference.t[k]).u[input::kThrustIncrement]));
  const State end = spatial::to_planar(s.x.back());
  const double position = std::abs(end[state::kPx] - p.x.back()[state::kPx]);
  const double vz = std::abs(end[state::kVz] - p.x.back()[state::kVz]);
  const double time = std::abs(s.t.back() - p.t.back());
  std::printf("spatial vs planar plan flown: references' dT %.3e N apart; touchdown px %.3e m, vz %.3e m/s, "
              "t %.3e s apart; out of plane %.1e m\n",
              input_apart, position, vz, time, std::abs(s.x.back()[spatial::state::kPy]));
  RecordProperty("touchdown_differences", testing::scientific(position) + " " + testing::scientific(vz) + " " +
                                              testing::scientific(time));
  EXPECT_LT(position, 1e-4);
  EXPECT_LT(vz, 3e-5);
  EXPECT_LT(time, 3e-4);
  EXPECT_LT(std::abs(s.x.back()[spatial::state::kPy]), 1e-12);
  EXPECT_LT(flights[0].comparison.touchdown_position_error_m, 0.1);
}

}  // namespace
}  // namespace unthrottled
