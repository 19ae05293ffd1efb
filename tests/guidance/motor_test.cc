// Solid-motor guidance on solid_landing_guided.yaml with the motor's truth set by hand
// (no other spreads): the ignition estimator against the known ignition delay and thrust
// scale, and guided landings against open-loop tracking of the same pre-flight plan.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include <gtest/gtest.h>

#include "test_support.h"

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/in_flight_guidance.h"
#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

MonteCarloJob solid_job() {
  Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) +
                             "/scenarios/solid_landing_guided.yaml");
  // Commanded at the nominal plan's ignition: the motor errors below are relative to it.
  s.guidance->design_thrust_scale = 1.0;
  MonteCarloJob job = montecarlo_job(s, std::nullopt, false);
  EXPECT_TRUE(job.ready());
  job.setup.dispersions = without_spreads(job.setup.dispersions);
  return job;
}

const MonteCarloJob& job() {
  static const MonteCarloJob j = solid_job();
  return j;
}

// The nominal draw (of `setup`: job()'s unless given) with the motor's thrust scaled, its
// ignition delayed and its burn time stretched.
RunOutcome fly_motor(double thrust_scale, double ignition_delay, InFlightGuidance* guidance,
                     const CampaignSetup* setup = nullptr, double stretch = 1.0) {
  const CampaignSetup& c = setup ? *setup : job().setup;
  RunRandom random(1, 0);
  RunDraw draw = draw_run(c, &random);
  draw.motor.thrust_scale = thrust_scale;
  draw.motor.ignition_delay = ignition_delay;
  draw.motor.burn_time_stretch = stretch;
  return fly_drawn(c, 0, draw, &random, guidance);
}

double planned_ignition() { return job().setup.law.motor->ignition_time(); }

TEST(RemainingCurve, IsTheCurveFromTau0OnWithTheMassBurntSoFar) {
  const Motor& motor = *job().setup.law.motor;
  const ThrustCurve& curve = motor.curve();
  const double tau0 = 0.4;
  const ThrustCurve rest = remaining_curve(curve, tau0);
  // Thrust and impulse of the rest against the original's, at the knots and between.
  for (double tau : {0.0, 0.01, 0.2, 0.5, 0.9, 1.3})
    EXPECT_NEAR(thrust_at(rest, tau), thrust_at(curve, tau0 + tau), 1e-12) << tau;
  EXPECT_NEAR(total_impulse(rest), total_impulse(curve) - impulse_at(curve, tau0), 1e-10);
  // m(tau) of the rest for the vehicle's mass at tau0 is the original's at tau0 + tau.
  const double loaded = 2.4;
  const double m0 = mass_at(curve, loaded, tau0);
  for (double tau : {0.0, 0.3, 1.0})
    EXPECT_NEAR(mass_at(rest, m0, tau), mass_at(curve, loaded, tau0 + tau), 1e-12) << tau;
}

// Ideal sensors, truth thrust +2 %, ignition 30 ms late. The ignition fit ends 50 ms after
// the burn departs from the coast by 0.15 m/s. Measured: ignition error 6.8e-6 s, kappa
// 1.01981 (from the first ~80 ms of burn), the filter's k at the last re-plan 1.01999.
TEST(GuidedMotor, EstimatesTheIgnitionTimeAndTheThrustScale) {
  InFlightGuidance g(job().guidance, job().setup.law, job().setup.options.step);
  fly_motor(1.02, 0.03, &g);
  ASSERT_TRUE(g.ignition() && g.ignition()->fitted());
  std::printf("ignition error %.3e s, kappa %.5f, k last %.5f, re-plans %zu\n",
              g.ignition()->ignition_time() - (planned_ignition() + 0.03),
              g.ignition()->thrust_scale(), g.replans().back().estimate.thrust_scale, g.replans().size());
  EXPECT_NEAR(g.ignition()->ignition_time(), planned_ignition() + 0.03, 3e-5);
  EXPECT_NEAR(g.ignition()->thrust_scale(), 1.02, 1e-3);
  ASSERT_GT(g.replans().size(), 2u);
  EXPECT_GT(g.replans().front().t, planned_ignition() + 0.03);  // no re-plan before ignition
  EXPECT_NEAR(g.replans().back().estimate.thrust_scale, 1.02, 5e-5);
}

// The first re-plan starts from the measurement the ignition fit ran at, not at start_time.
// Independent figure: the G25's thrust rises linearly from 0 to T1 = 30.499 N in the first
// tau1 = 35 ms, so the burn departs from the coast by dv = 0.5 k (T1 / tau1) tau^2 / m after
// tau; with k 1.02, m 2.4 kg and dv the detection speed 0.15 m/s, tau = 28.5 ms; the fit runs
// fit_delay = 50 ms later. Measured: 0.24 ms after that (the oscillation's mean cos(delta -
// theta) < 1 and the step grid of 0.625 ms delay the detection a little).
TEST(GuidedMotor, FirstReplanStartsAtTheIgnitionFit) {
  InFlightGuidance g(job().guidance, job().setup.law, job().setup.options.step);
  fly_motor(1.02, 0.03, &g);
  ASSERT_FALSE(g.replans().empty());
  const double lit = planned_ignition() + 0.03;
  const IgnitionSettings defaults;
  const double rise = 30.499 / 0.035 * 1.02 / 2.4;  // m/s^3, d(T/m)/dtau at the burn's start
  const double detected = lit + std::sqrt(2.0 * defaults.detection_speed / rise);
  const double first = g.replans().front().t;
  std::printf("first re-plan %.5f s, ignition + detection + fit delay %.5f s\n", first,
              detected + defaults.fit_delay);
  EXPECT_LT(first, job().guidance->settings.start_time);
  EXPECT_NEAR(first, detected + defaults.fit_delay, 1e-3);  // 4 x the measured 0.24 ms
  // Then every 1 / rate_hz.
  ASSERT_GT(g.replans().size(), 1u);
  EXPECT_NEAR(g.replans()[1].t - first, 1.0 / job().guidance->settings.rate_hz, 1e-9);
}

// The guidance.ignition section of a scenario file sets the fit: detection at 0.3 m/s from
// the coast (tau = sqrt(2 x 0.3 / rise) = 40.3 ms, against 28.5 ms at the default 0.15) and
// the fit 20 ms after it; the first re-plan starts there. Measured: 0.95 ms after that (the
// oscillation's mean cos(delta - theta) < 1 delays the detection more at the later tau; the
// default settings' re-plan is 18 ms later, far outside the tolerance).
TEST(GuidedMotor, IgnitionSectionOfTheScenarioSetsDetectionAndFitDelay) {
  const testing::TempDir temp;
  Scenario s = load_scenario(testing::scenario_with(temp, "solid_landing_guided.yaml", "guidance",
                                                    "ignition: {detection_speed_m_s: 0.3, fit_delay_s: 0.02}",
                                                    "ignition.yaml"));
  EXPECT_EQ(s.guidance->ignition.detection_speed, 0.3);
  EXPECT_EQ(s.guidance->ignition.fit_delay, 0.02);
  EXPECT_EQ(s.guidance->ignition.search_span, IgnitionSettings{}.search_span);
  s.guidance->design_thrust_scale = 1.0;
  MonteCarloJob fitted = montecarlo_job(s, std::nullopt, false);
  ASSERT_TRUE(fitted.ready());
  fitted.setup.dispersions = without_spreads(fitted.setup.dispersions);
  const CampaignSetup& c = fitted.setup;
  InFlightGuidance g(fitted.guidance, c.law, c.options.step);
  fly_motor(1.02, 0.03, &g, &c);
  ASSERT_FALSE(g.replans().empty());
  const double rise = 30.499 / 0.035 * 1.02 / 2.4;  // m/s^3, as above
  const double expected = c.law.motor->ignition_time() + 0.03 + std::sqrt(2.0 * 0.3 / rise) + 0.02;
  std::printf("first re-plan %.5f s, ignition + detection + fit delay %.5f s\n",
              g.replans().front().t, expected);
  EXPECT_NEAR(g.replans().front().t, expected, 2e-3);  // 2 x the measured 0.95 ms
}

// A motor stronger than planned (which the law can only partly throttle away with the
// oscillation amplitude), on time and lit 30 ms early. Measured: thrust +5 %: open loop
// touches down at 1.17 m/s (criterion 1 m/s), guided at 0.49 m/s, 0.006 m from the target;
// thrust +4 %, 30 ms early: open loop 1.75 m/s, guided 0.50 m/s, 0.005 m. Every re-plan
// solves.
// The same with the default dispersions' sensor noise (vz 5 mm/s 1-sigma per step) and a
// 10 ms control delay. Measured: ignition error 6.2e-4 s, kappa 1.02025; at the last
// re-plan (2.13 s after ignition, on the curve's falling tail) k 1.01853 and the burn-time
// stretch s 0.99857 (the noise leaves k and s a trade-off along k / s), the thrust they
// model there 0.108 % below the truth's.
TEST(GuidedMotor, EstimatesTheIgnitionTimeThroughSensorNoise) {
  CampaignSetup noisy = job().setup;
  noisy.dispersions.sensor_noise = Dispersions{}.sensor_noise;
  noisy.dispersions.delay_max = 0.01;
  InFlightGuidance g(job().guidance, noisy.law, noisy.options.step);
  fly_motor(1.02, 0.03, &g, &noisy);
  ASSERT_TRUE(g.ignition() && g.ignition()->fitted());
  const ModelEstimate& last = g.replans().back().estimate;
  // The thrust the last re-plan models at its start against the truth's, relative.
  const double lit = planned_ignition() + 0.03, tau = g.replans().back().t_active - lit;
  const ThrustCurve& curve = job().setup.law.motor->curve();
  const double thrust_error =
      last.thrust_scale / last.burn_time_stretch * thrust_at(curve, tau / last.burn_time_stretch) /
          (1.02 * thrust_at(curve, tau)) - 1.0;
  std::printf("noisy: ignition error %.3e s, kappa %.5f, last re-plan tau %.3f s: k %.5f, s %.5f, "
              "thrust %.2e\n", g.ignition()->ignition_time() - lit, g.ignition()->thrust_scale(), tau,
              last.thrust_scale, last.burn_time_stretch, thrust_error);
  EXPECT_NEAR(g.ignition()->ignition_time(), lit, 2e-3);
  EXPECT_NEAR(g.ignition()->thrust_scale(), 1.02, 1e-3);
  EXPECT_NEAR(last.thrust_scale, 1.02, 3e-3);
  EXPECT_NEAR(last.burn_time_stretch, 1.0, 3e-3);
  EXPECT_NEAR(thrust_error, 0.0, 2.5e-3);
}

TEST(GuidedMotor, StrongOrEarlyMotorFailsOpenLoopAndLandsGuided) {
  for (const auto& [scale, delay] : {std::pair{1.05, 0.0}, std::pair{1.04, -0.03}}) {
    const RunOutcome open = fly_motor(scale, delay, nullptr);
    InFlightGuidance g(job().guidance, job().setup.law, job().setup.options.step);
    const RunOutcome guided = fly_motor(scale, delay, &g);
    std::printf("thrust %.2f, ignition %+.2f s: open loop %.4f m/s, %.4f m; guided %.4f m/s, "
                "%.4f m, %d of %zu re-plans failed\n", scale, delay, open.speed,
                open.position_error, guided.speed, guided.position_error, g.failures(),
                g.replans().size());
    EXPECT_EQ(open.flight.stop_reason, StopReason::kTouchdown);
    EXPECT_FALSE(open.success);
    EXPECT_TRUE(guided.success);
    EXPECT_EQ(g.failures(), 0);
  }
}

// A motor 2 % weak, lit 20 ms early: the re-plans after ignition (ignition fixed there) find
// no touchdown in the plan's vz window [-0.5, -0.1] m/s and every one fails, so the flight
// keeps the pre-flight reference and lands too fast; the window widened to vz >= -0.9 x the
// criteria's 1 m/s solves. Measured: plan window 9 of 9 re-plans failed, touchdown
// 1.322 m/s; widened (all) the first 8 of 10 solve, the last two (2.40 and 2.65 s, horizons
// under 0.7 s) reach the 40-iteration cap below, 0.900 m/s, 0.011 m from the target. The
// band this saves is narrow (0.98 on time and 0.975 30 ms early fail with both windows, 0.99
// on time lands with both).
TEST(GuidedMotor, WeakMotorLandsWithTheWidenedTouchdownWindowOnly) {
  const CampaignSetup& c = job().setup;
  // Re-plans capped at 40 iterations keep the failing ones cheap (the test took 4.3 s CPU at the
  // scenario's 80).
  auto plan = std::make_shared<GuidancePlan>(*job().guidance);
  plan->settings.max_iterations = 40;
  InFlightGuidance plan_window(plan, c.law, c.options.step);
  const RunOutcome narrow = fly_motor(0.98, -0.02, &plan_window);
  InFlightGuidance widened(plan, c.law, c.options.step, c.dispersions.touchdown.speed_max);
  const RunOutcome wide = fly_motor(0.98, -0.02, &widened);
  const auto solved_widened = std::count_if(
      widened.replans().begin(), widened.replans().end(), [](const ReplanRecord& r) {
        return r.widened && r.status == PlanStatus::kSolved;
      });
  std::printf("thrust 0.98, 20 ms early: plan window %.4f m/s, %.4f m, %d of %zu re-plans failed; widened "
              "%.4f m/s, %.4f m, %d of %zu failed, %td solved widened\n",
              narrow.speed, narrow.position_error, plan_window.failures(),
              plan_window.replans().size(), wide.speed, wide.position_error, widened.failures(),
              widened.replans().size(), solved_widened);
  EXPECT_EQ(plan_window.failures(), static_cast<int>(plan_window.replans().size()));
  EXPECT_FALSE(narrow.success);
  EXPECT_GT(solved_widened, 0);
  ASSERT_FALSE(widened.replans().empty());
  EXPECT_EQ(widened.replans().front().status, PlanStatus::kSolved);
  EXPECT_LE(widened.failures(), 2);
  EXPECT_TRUE(wide.success);
}

// A burn 5 % short (s 0.95) whose early thrust ratio k / s is 1 % strong, lit on time: its
// thrust T = (k / s) T_nom(tau / s) falls below 1.01 T_nom(tau) where the tail falls, 3.5 %
// at tau = 2.0 s, 6.7 % at 2.4 s (the G25's knots), where the landing ends. Measured: with
// the stretch estimated (s 0.9537 at the last re-plan) 1 of 9 re-plans fails and it lands at
// 0.966 m/s; with s held at 1 (prior sigma 1e-9) every re-plan solves for the stronger tail
// it counts on and it touches down at 1.040 m/s (criterion 1 m/s).
TEST(GuidedMotor, ShortBurnLandsWithTheBurnTimeStretchEstimateOnly) {
  const CampaignSetup& c = job().setup;
  const double stretch = 0.95, scale = 1.01 * stretch;
  InFlightGuidance estimated(job().guidance, c.law, c.options.step, c.dispersions.touchdown.speed_max);
  const RunOutcome with = fly_motor(scale, 0.0, &estimated, nullptr, stretch);
  auto fixed = std::make_shared<GuidancePlan>(*job().guidance);
  fixed->settings.estimator.burn_time_stretch_sigma = 1e-9;
  InFlightGuidance nominal(fixed, c.law, c.options.step, c.dispersions.touchdown.speed_max);
  const RunOutcome without = fly_motor(scale, 0.0, &nominal, nullptr, stretch);
  ASSERT_FALSE(estimated.replans().empty());
  const double s_last = estimated.replans().back().estimate.burn_time_stretch;
  std::printf("s 0.95, k/s 1.01: stretch estimated %.4f m/s (s last %.4f, %d of %zu failed); s = 1 "
              "%.4f m/s (%d of %zu failed)\n", with.speed, s_last, estimated.failures(),
              estimated.replans().size(), without.speed, nominal.failures(), nominal.replans().size());
  EXPECT_NEAR(s_last, stretch, 8e-3);  // 2 x the measured 3.7e-3
  EXPECT_TRUE(with.success);
  EXPECT_EQ(without.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_FALSE(without.success);
}

// The scenario's guidance with a latency of 0.5 s and no time-to-go floor, nominal truth: the
// re-plan due at 2.65 s would start from the state predicted for 3.15 s, below the ground
// (touchdown at 3.00 s; without the guard the planner threw "the initial altitude must be
// >= 0" out of the flight, and `fly` stopped with an internal error). Re-planning stops
// there: 5 re-plans, the last measured at 2.40 s, and the flight touches down.
TEST(GuidedMotor, ReplanPredictedBelowTheGroundEndsReplanningAndTheFlightLands) {
  Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/solid_landing_guided.yaml");
  s.guidance->latency = 0.5;
  s.guidance->min_time_to_go = 0.0;
  MonteCarloJob late = montecarlo_job(s, std::nullopt, false);
  ASSERT_TRUE(late.ready());
  late.setup.dispersions = without_spreads(late.setup.dispersions);
  const CampaignSetup& c = late.setup;
  InFlightGuidance g(late.guidance, c.law, c.options.step, c.dispersions.touchdown.speed_max);
  RunOutcome flown;
  ASSERT_NO_THROW(flown = fly_motor(1.0, 0.0, &g, &c));
  EXPECT_EQ(flown.flight.stop_reason, StopReason::kTouchdown);
  ASSERT_FALSE(g.replans().empty());
  std::printf("re-plans %zu, last measured at %.3f s, touchdown %.3f s\n", g.replans().size(),
              g.replans().back().t, flown.flight.stop_time);
}

}  // namespace
}  // namespace unthrottled
