// The spatial campaign with a solid motor: the dispersed flight in the x-z plane against the
// planar dispersed motor flight, each run's truth motor against its draws (impulse, burn
// time and ignition by the curve's closed forms), and the runs independent of the thread
// count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "motor_test_support.h"
#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/campaign/dispersed_closed_loop.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled::spatial {
namespace {

using testing::g_like;
using testing::g_like_lander;
using testing::scientific;

const unthrottled::State kPlanarStart = (unthrottled::State() << -2.0, 80.0, 1.0, -10.0, 0.0, 0.0).finished();

// The spatial campaign of solid_landing.yaml without a plan, from 80 m (7 s in the air
// cover the burn): the motor lit at 0.9 s, regulation to a 0.3 m/s descent onto the origin,
// the planar spreads on both axes.
CampaignSetup motor_campaign() {
  const unthrottled::Vehicle p = g_like_lander();
  const Vehicle v = axisymmetric(p, testing::kRollInertia);
  CampaignSetup c;
  c.vehicle = v;
  c.law = make_law(v, gains_from_planar(unthrottled::gain_matrix(unthrottled::hover_lqr(p, testing::planar_q(), testing::planar_r()))),
                   8.0, ThrustFactorModel::kPaper, Oscillation::kInnerAxis);
  c.law.motor = std::make_shared<const Motor>(g_like(), 0.9);
  c.reference = hover_reference(v, Eigen::Vector3d::Zero());
  c.reference.r[error::kVx + 2] = -0.3;
  c.initial_state = from_planar(kPlanarStart);
  c.options.step = 1.0 / 1600.0;
  c.options.t_max = 7.0;
  c.dispersions = matched(unthrottled::Dispersions{});
  return c;
}

// Each run's truth motor is the nominal one with its draws applied: impulse I_nom k (the
// thrust scale), burn time t_b s (the stretch keeps the impulse), lit at t_ign + delay; the
// draws are spread (a campaign that skipped them would give 1, 1, 0).
TEST(SpatialMotorCampaign, EachRunFliesTheNominalMotorDispersedByItsDraws) {
  const CampaignSetup c = motor_campaign();
  const Motor& nominal = *c.law.motor;
  int spread = 0;
  for (int run = 0; run < 8; ++run) {
    RunRandom random(11, static_cast<std::uint64_t>(run));
    const RunDraw d = draw_run(c, &random);
    const DispersedClosedLoop loop = dispersed_loop(c, d);
    ASSERT_TRUE(loop.plant_motor) << run;
    EXPECT_NEAR(loop.plant_motor->total_impulse(), nominal.total_impulse() * d.motor.thrust_scale, 1e-12) << run;
    EXPECT_NEAR(loop.plant_motor->burn_time(), nominal.burn_time() * d.motor.burn_time_stretch, 1e-12) << run;
    EXPECT_EQ(loop.plant_motor->ignition_time(), nominal.ignition_time() + d.motor.ignition_delay) << run;
    EXPECT_EQ(loop.law.motor, c.law.motor) << run;  // the law keeps the nominal motor
    spread += d.motor.thrust_scale != 1.0 && d.motor.burn_time_stretch != 1.0 && d.motor.ignition_delay != 0.0;
  }
  EXPECT_EQ(spread, 8);
  // Without a motor nothing is drawn for it.
  CampaignSetup constant = c;
  constant.law.motor = nullptr;
  RunRandom random(11, 0);
  const RunDraw d = draw_run(constant, &random);
  EXPECT_EQ(d.motor.thrust_scale, 1.0);
  EXPECT_EQ(d.motor.ignition_delay, 0.0);
  EXPECT_FALSE(dispersed_loop(constant, d).plant_motor);
}

// A truth motor 3 % strong, 2 % long and 15 ms late, with an in-plane truth vehicle and a
// control delay: the spatial dispersed flight is the planar dispersed one at every step start
// (the bound is the constant-thrust embedding's, SpatialDispersedFlight.PlanarEmbedding*;
// measured 1.8e-15).
TEST(SpatialMotorCampaign, PlanarEmbeddingReproducesTheDispersedPlanarMotorFlight) {
  const CampaignSetup c = motor_campaign();
  const MotorDispersion drawn{1.03, 1.02, 0.015};
  const auto truth = std::make_shared<const Motor>(disperse(g_like(), drawn), 0.9 + drawn.ignition_delay);
  const int delay_steps = 3;
  unthrottled::DispersedClosedLoop planar;
  planar.plant = g_like_lander();
  planar.plant.mass *= 0.99;
  planar.plant.force_x = 0.08;
  planar.plant.force_z = -0.05;
  planar.plant_motor = truth;
  planar.law = make_oscillatory_law(g_like_lander(), planar_gains(c.law.gains, Oscillation::kInnerAxis), 8.0,
                                    ThrustFactorModel::kPaper);
  planar.law.motor = c.law.motor;
  planar.reference = unthrottled::hover_reference(g_like_lander(), unthrottled::State::Zero());
  planar.reference.x[unthrottled::state::kVz] = -0.3;
  planar.misalignment = 0.003;
  DispersedClosedLoop spatial;
  spatial.plant = c.vehicle;
  spatial.plant.mass *= 0.99;
  spatial.plant.force = Eigen::Vector3d(0.08, 0.0, -0.05);
  spatial.plant.misalignment = Eigen::Vector2d(0.0, 0.003);  // the planar gimbal is delta_2
  spatial.plant_motor = truth;
  spatial.law = c.law;
  spatial.reference = c.reference;
  RunRandom unused_planar(1, 0), unused_spatial(1, 0);  // no noise: nothing is drawn
  std::vector<unthrottled::DispersedSample> planar_trace;
  std::vector<DispersedSample> spatial_trace;
  const unthrottled::DispersedFlight p = unthrottled::fly_dispersed(
      planar, kPlanarStart, c.options, unthrottled::State::Zero(), delay_steps, &unused_planar, nullptr, &planar_trace);
  const DispersedFlight s = fly_dispersed(spatial, c.initial_state, c.options, SensorNoise{}, delay_steps,
                                          &unused_spatial, nullptr, &spatial_trace);
  ASSERT_EQ(p.stop_reason, s.stop_reason);
  ASSERT_EQ(planar_trace.size(), spatial_trace.size());
  ASSERT_GT(planar_trace.back().t, truth->burnout_time());
  double worst = std::abs(p.stop_time - s.stop_time);
  for (std::size_t k = 0; k < planar_trace.size(); ++k) {
    worst = std::max(worst, (to_planar(spatial_trace[k].x) - planar_trace[k].x).cwiseAbs().maxCoeff());
    worst = std::max(worst, std::abs(spatial_trace[k].command.delta_bar[1] - planar_trace[k].command.delta_bar));
    worst = std::max(worst, std::abs(spatial_trace[k].command.amplitude - planar_trace[k].command.amplitude));
  }
  RecordProperty("max_difference", scientific(worst));
  EXPECT_LT(worst, 1e-9);
}

// A run's draws and flight depend only on (seed, run): two threads give the outcomes of one,
// motor draws included.
TEST(SpatialMotorCampaign, RunsDoNotDependOnTheThreadCount) {
  const CampaignSetup c = motor_campaign();
  const std::vector<RunOutcome> one = run_campaign(c, 5, 4, 1), two = run_campaign(c, 5, 4, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].flight.final_state, two[i].flight.final_state) << i;
    EXPECT_EQ(one[i].flight.stop_time, two[i].flight.stop_time) << i;
    EXPECT_EQ(one[i].draw.motor.thrust_scale, two[i].draw.motor.thrust_scale) << i;
    EXPECT_EQ(one[i].draw.motor.burn_time_stretch, two[i].draw.motor.burn_time_stretch) << i;
    EXPECT_EQ(one[i].draw.motor.ignition_delay, two[i].draw.motor.ignition_delay) << i;
  }
}

}  // namespace
}  // namespace unthrottled::spatial
