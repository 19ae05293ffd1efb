// Monte Carlo of a solid-motor landing: the motor draws (thrust scale, burn-time
// stretch, ignition delay) follow their spreads and are what the dispersed truth motor
// flies (against the continuous closed loop with the motor dispersed by hand), and
// campaigns without a motor draw nothing new.
#include <gtest/gtest.h>

#include <cmath>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/controller/flight.h"
#include "campaign_test_support.h"

namespace unthrottled {
namespace {

// solid_landing's vehicle and motor regulating from a hover-ish start, every spread zero
// except the motor's: the only randomness left is the motor.
CampaignSetup motor_campaign(double thrust_sigma, double stretch_sigma, double delay_sigma) {
  const Scenario s = load_scenario(UNTHROTTLED_SOURCE_DIR "/scenarios/solid_landing.yaml");
  CampaignSetup setup = scenario_campaign(s, gain_matrix(scenario_lqr(s)));
  Dispersions& d = setup.dispersions;
  d = without_spreads(Dispersions{});
  d.motor_thrust_scale = thrust_sigma;
  d.burn_time_stretch = stretch_sigma;
  d.ignition_delay = delay_sigma;
  setup.options.t_max = 3.0;
  return setup;
}

TEST(MotorMonteCarlo, DrawsFollowTheirSpreads) {
  const CampaignSetup setup = motor_campaign(0.02, 0.03, 0.05);
  double s1 = 0, s2 = 0, d2 = 0;
  const int n = 400;
  for (int run = 0; run < n; ++run) {
    const RunDraw w = fly_run(setup, 5, run).draw;
    s1 += std::pow(w.motor.thrust_scale - 1.0, 2);
    s2 += std::pow(w.motor.burn_time_stretch - 1.0, 2);
    d2 += std::pow(w.motor.ignition_delay, 2);
  }
  // RMS of 400 draws of a normal clipped at 3 sigma: sigma (0.9975 +/- 0.035 at 1 sd); 15 %.
  EXPECT_NEAR(std::sqrt(s1 / n), 0.02, 0.003);
  EXPECT_NEAR(std::sqrt(s2 / n), 0.03, 0.0045);
  EXPECT_NEAR(std::sqrt(d2 / n), 0.05, 0.0075);
}

// A run's drawn motor is what its truth vehicle flies: the dispersed (sampled-data) loop of
// run 0 against the continuous full closed loop (controller/flight.h) with the same motor
// dispersed by hand (sim/motor.h `disperse`, ignition shifted by the drawn delay) and the
// law's nominal motor. The two differ only by the law's command held over each 0.625 ms
// step: measured 4.0e-7 s, 2.4e-5 m/s, 5.6e-5 m; bounds 2e-6 s, 1e-4 m/s, 2.5e-4 m, while
// a wrong motor (the nominal one) is off by > 0.1 m/s.
TEST(MotorMonteCarlo, DrawnMotorIsTheTruthMotor) {
  const Scenario s = load_scenario(UNTHROTTLED_SOURCE_DIR "/scenarios/solid_landing.yaml");
  const CampaignSetup setup = motor_campaign(0.02, 0.03, 0.05);
  const RunOutcome run = fly_run(setup, 11, 0);
  ASSERT_NE(run.draw.motor.ignition_delay, 0.0);
  FlightSetup f = scenario_flight(s, PlantModel::kFull, setup.law);
  f.options = setup.options;
  f.plant_motor = std::make_shared<const Motor>(
      disperse(s.motor->curve(), run.draw.motor),
      setup.law.motor->ignition_time() + run.draw.motor.ignition_delay);
  const FlightRecord flight = fly(f);
  ASSERT_EQ(flight.stop_reason, run.flight.stop_reason);
  EXPECT_NEAR(run.flight.stop_time, flight.t.back(), 2e-6);
  EXPECT_NEAR(run.flight.final_state[state::kVz], flight.x.back()[state::kVz], 1e-4);
  EXPECT_NEAR(run.flight.final_state[state::kPx], flight.x.back()[state::kPx], 2.5e-4);
  // And the nominal motor would have flown differently (the draw matters).
  FlightSetup nominal = f;
  nominal.plant_motor = setup.law.motor;
  EXPECT_GT(std::abs(fly(nominal).x.back()[state::kVz] - flight.x.back()[state::kVz]), 0.1);
}

TEST(MotorMonteCarlo, CampaignsWithoutAMotorDrawNoMotor) {
  const Scenario s = load_scenario(UNTHROTTLED_SOURCE_DIR "/scenarios/paper_landing_dispersed.yaml");
  const CampaignSetup setup = scenario_campaign(s, gain_matrix(scenario_lqr(s)));
  const RunDraw w = fly_run(setup, 42, 3).draw;
  EXPECT_EQ(w.motor.thrust_scale, 1.0);
  EXPECT_EQ(w.motor.burn_time_stretch, 1.0);
  EXPECT_EQ(w.motor.ignition_delay, 0.0);
}

}  // namespace
}  // namespace unthrottled
