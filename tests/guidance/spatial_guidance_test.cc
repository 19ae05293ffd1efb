// Spatial in-flight guidance (guidance/spatial_guidance.h): the spatial_divert plan flown
// against a truth with a thrust deficit and an unplanned crosswind, tracked open loop and
// re-planned in flight; and the spatial estimator against the known truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "test_support.h"
#include "unthrottled/campaign/random.h"
#include "unthrottled/guidance/spatial_thrust_estimator.h"
#include "unthrottled/mission/spatial_guided_fly.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

// The spatial_divert plan, solved once for the whole file.
struct DivertPlan {
  Scenario scenario;
  std::shared_ptr<const spatial::GuidancePlan> plan;
};
const DivertPlan& divert_plan() {
  static const DivertPlan p = [] {
    DivertPlan d;
    d.scenario = load_scenario(testing::kSource + "/scenarios/spatial_divert.yaml");
    d.plan = spatial_guidance_plan(d.scenario, plan_spatial_scenario(d.scenario));
    return d;
  }();
  return p;
}

// The truth: 3 % less thrust than the plan's (T / W = 0.999: it cannot hover, so no landing
// in the plan's vz window of [-0.5, -0.1] m/s is left and the re-plans widen it for the
// criteria's 1 m/s) and an unplanned crosswind of (1.5, 1.0, 0) N (6 % of the weight) on top
// of the planned (0, -0.3, 0) N.
const Eigen::Vector3d kDivertExtraWind(1.5, 1.0, 0.0);
constexpr double kDivertSpeedMax = 1.0;  // m/s, the criteria's bound
constexpr double kDivertDistanceMax = 0.1;  // m
constexpr double kDivertThrustScale = 0.97;

spatial::Vehicle deficit_truth(const Scenario& s) {
  spatial::Vehicle truth = s.spatial->vehicle;
  truth.thrust *= kDivertThrustScale;
  truth.force += kDivertExtraWind;
  return truth;
}

TEST(SpatialGuidance, ThrustDeficitAndCrosswindLandOnlyWithGuidance) {
  const DivertPlan& d = divert_plan();
  const spatial::Vehicle truth = deficit_truth(d.scenario);
  const SpatialGuidedFlight open = fly_spatial_guided(d.scenario, d.plan, truth, false);
  const SpatialGuidedFlight guided = fly_spatial_guided(d.scenario, d.plan, truth, true, kDivertSpeedMax);
  // Open loop the TVLQR tracker lands 0.15 m off the pad; guided 0.0095 m at 0.86 m/s
  // (measured), every re-plan after the first warm-started from the previous iterate.
  ASSERT_EQ(open.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_GT(open.position_error, kDivertDistanceMax);
  ASSERT_EQ(guided.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_LT(guided.position_error, kDivertDistanceMax);
  EXPECT_LT(guided.speed, kDivertSpeedMax);
  ASSERT_GE(guided.replans.size(), 2u);
  EXPECT_TRUE(guided.replans.front().widened) << "T < W leaves no landing in the plan's vz window";
  int applied = 0;
  for (std::size_t i = 0; i < guided.replans.size(); ++i) {
    applied += guided.replans[i].applied;
    if (i > 0) EXPECT_TRUE(guided.replans[i].warm_iterate) << "re-plan " << i;
  }
  EXPECT_GE(applied, 1);
}

// Feeds a spatial estimator the flight's measurements and held commands, and keeps its
// estimate at `at` s.
class EstimatorProbe : public spatial::StepSupervisor {
 public:
  EstimatorProbe(const spatial::Law& law, double step, double at)
      : estimator_(EstimatorSettings{}, law), step_(step), at_(at) {}
  void sample(double t, const spatial::State& y, spatial::DispersedClosedLoop* loop) override {
    estimator_.measure(t, y);
    spatial::HeldCommand held;
    loop->command(t, y, &held);
    estimator_.command(step_, held);
    if (t <= at_) kept = estimator_.estimate();
  }
  spatial::ForceEstimate kept;

 private:
  spatial::ThrustEstimator estimator_;
  double step_, at_;
};

TEST(SpatialGuidance, EstimatorRecoversThrustScaleAndWindVector) {
  const DivertPlan& d = divert_plan();
  const spatial::Vehicle truth = deficit_truth(d.scenario);
  const spatial::DispersedClosedLoop loop = spatial_guided_loop(d.scenario, *d.plan, truth);
  const spatial::FlightSetup setup = scenario_spatial_flight(d.scenario, PlantModel::kFull);
  EstimatorProbe probe(loop.law, setup.options.step, 3.0);
  RunRandom random(0, 0);
  spatial::fly_dispersed(loop, setup.initial_state, setup.options, spatial::SensorNoise{}, 0, &random, &probe);
  // After 3 s (about 9 windows) k is within 1.2e-4 of the truth and each horizontal force
  // component within 0.002 N (measured); k and F_z trade along the upright thrust axis (an
  // offset of 1.6e-3 in k seen with a weaker wind), while the vertical k T + F_z, what the
  // motion measures, is within 1e-3 N.
  const double thrust = d.scenario.spatial->vehicle.thrust;
  EXPECT_NEAR(probe.kept.thrust_scale, kDivertThrustScale, 3e-3);
  EXPECT_NEAR(probe.kept.force[0], truth.force[0], 0.01);
  EXPECT_NEAR(probe.kept.force[1], truth.force[1], 0.01);
  EXPECT_NEAR(probe.kept.thrust_scale * thrust + probe.kept.force[2], kDivertThrustScale * thrust + truth.force[2], 0.01);
  EXPECT_GT(probe.kept.thrust_scale_sigma, 0.0);
}

}  // namespace
}  // namespace unthrottled
