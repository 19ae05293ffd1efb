// The spatial dispersed flight against the planar one (embedding: a truth vehicle dispersed
// in the x-z plane, the law's delay and the actuator model), and the spatial campaign's
// runs independent of the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/campaign/dispersed_closed_loop.h"
#include "unthrottled/campaign/spatial_dispersed_loop.h"
#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled::spatial {
namespace {

using testing::scientific;

// A truth vehicle off the nominal one in every in-plane way: thrust, mass, pitch inertia,
// lever arm, wind along x and z, misalignment of the pitch gimbal, a control delay.
struct InPlaneDraw {
  double thrust = 1.02, mass = 0.99, inertia = 1.03, lever_arm = 0.98;
  double wind_x = 0.08, wind_z = -0.05, misalignment = 0.003;
  int delay_steps = 3;
};

unthrottled::DispersedClosedLoop planar_loop(const unthrottled::FlightSetup& p, const InPlaneDraw& d,
                                             bool with_actuator) {
  unthrottled::DispersedClosedLoop loop;
  loop.plant = p.plant;
  loop.plant.thrust *= d.thrust;
  loop.plant.mass *= d.mass;
  loop.plant.inertia *= d.inertia;
  loop.plant.lever_arm *= d.lever_arm;
  loop.plant.force_x = d.wind_x;
  loop.plant.force_z = d.wind_z;
  loop.law = p.law;
  loop.reference = p.reference;
  loop.misalignment = d.misalignment;
  if (with_actuator) loop.actuator = p.actuator;
  return loop;
}

DispersedClosedLoop spatial_loop(const FlightSetup& s, const InPlaneDraw& d, bool with_actuator) {
  DispersedClosedLoop loop;
  loop.plant = s.plant;
  loop.plant.thrust *= d.thrust;
  loop.plant.mass *= d.mass;
  loop.plant.inertia.head<2>() *= d.inertia;
  loop.plant.lever_arm *= d.lever_arm;
  loop.plant.force = Eigen::Vector3d(d.wind_x, 0.0, d.wind_z);
  loop.plant.misalignment = Eigen::Vector2d(0.0, d.misalignment);  // the planar gimbal is delta_2
  loop.law = s.law;
  loop.reference = s.reference;
  if (with_actuator) loop.actuator = s.actuator;
  return loop;
}

// Started in the x-z plane with the planar gains, the dispersed spatial flight is the
// dispersed planar flight at every step start, with and without the actuator (the bound is
// the embedding's of the undispersed closed loops, SpatialLaw.PlanarEmbedding*).
TEST(SpatialDispersedFlight, PlanarEmbeddingReproducesTheDispersedPlanarFlight) {
  for (bool with_actuator : {false, true}) {
    const PlantModel model = with_actuator ? PlantModel::kActuator : PlantModel::kFull;
    const unthrottled::FlightSetup p = testing::planar_setup(model);
    FlightSetup s = testing::spatial_setup(model);
    s.law.gains = gains_from_planar(p.law.gains);
    const InPlaneDraw draw;
    RunRandom unused_planar(1, 0), unused_spatial(1, 0);  // no noise: nothing is drawn
    std::vector<unthrottled::DispersedSample> planar_trace;
    std::vector<DispersedSample> spatial_trace;
    const unthrottled::DispersedFlight planar = unthrottled::fly_dispersed(
        planar_loop(p, draw, with_actuator), p.initial_state, p.options, unthrottled::State::Zero(),
        draw.delay_steps, &unused_planar, nullptr, &planar_trace);
    const DispersedFlight spatial = fly_dispersed(
        spatial_loop(s, draw, with_actuator), from_planar(p.initial_state), s.options, SensorNoise{},
        draw.delay_steps, &unused_spatial, nullptr, &spatial_trace);
    ASSERT_EQ(planar.stop_reason, spatial.stop_reason);
    ASSERT_EQ(planar_trace.size(), spatial_trace.size());
    double worst = std::abs(planar.stop_time - spatial.stop_time);
    for (std::size_t k = 0; k < planar_trace.size(); ++k) {
      worst = std::max(worst, (to_planar(spatial_trace[k].x) - planar_trace[k].x).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(spatial_trace[k].command.delta_bar[1] - planar_trace[k].command.delta_bar));
      worst = std::max(worst, std::abs(spatial_trace[k].command.amplitude - planar_trace[k].command.amplitude));
    }
    RecordProperty(std::string(with_actuator ? "actuator" : "full") + "_max_difference", scientific(worst));
    EXPECT_LT(worst, 1e-9) << (with_actuator ? "actuator" : "full");
    EXPECT_NEAR(planar.max_tilt, spatial.max_tilt, 1e-9);
  }
}

CampaignSetup paper_campaign() {
  const FlightSetup s = testing::spatial_setup(PlantModel::kFull);
  CampaignSetup c;
  c.vehicle = s.plant;
  c.law = s.law;
  // scenarios/spatial_landing.yaml's start and setpoint: descend onto the origin at 0.3 m/s.
  c.reference = hover_reference(s.plant, Eigen::Vector3d(0.0, 0.0, 0.0));
  c.reference.r[error::kVx + 2] = -0.3;  // vz
  c.initial_state = upright_at_rest(Eigen::Vector3d(-2.0, 1.0, 2.0));
  c.initial_state[state::kVy] = -0.3;
  c.options = s.options;
  c.options.t_max = 10.0;
  c.dispersions = matched(unthrottled::Dispersions{});
  c.dispersions.rate[2] = 0.1;          // rad/s of initial roll rate
  c.dispersions.roll_torque = 1e-4;     // N m
  return c;
}

// A run's draws and flight depend only on (seed, run): two threads give the outcomes of one.
TEST(SpatialCampaign, RunsDoNotDependOnTheThreadCount) {
  const CampaignSetup c = paper_campaign();
  const std::vector<RunOutcome> one = run_campaign(c, 7, 6, 1), two = run_campaign(c, 7, 6, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].flight.final_state, two[i].flight.final_state) << i;
    EXPECT_EQ(one[i].flight.stop_time, two[i].flight.stop_time) << i;
    EXPECT_EQ(one[i].draw.initial_state, two[i].draw.initial_state) << i;
  }
  const CampaignSummary sum = summarize(one);
  RecordProperty("success_rate", scientific(sum.success_rate));
  for (const RunOutcome& o : one)
    EXPECT_EQ(o.flight.stop_reason, StopReason::kTouchdown)
        << "run " << o.run << " " << to_string(o.flight.stop_reason) << " at " << o.flight.stop_time
        << " s, final pz " << o.flight.final_state[state::kPz] << " m, vz "
        << o.flight.final_state[state::kVz] << " m/s";
}

}  // namespace
}  // namespace unthrottled::spatial
