// Spatial solid-motor guidance (guidance/spatial_guidance.h with a motor) on
// scenarios/spatial_solid_landing_guided.yaml, its motor's truth set by hand (no other
// spreads): the ignition fit and the stretch estimate against the known truth, guided
// landings against open-loop tracking of the same plan, the oracles' truth plans, and the
// planar embedding (an in-plane spatial guided flight against the planar guided flight of
// solid_landing_guided.yaml's problem).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "test_support.h"
#include "unthrottled/campaign/random.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/spatial_guided_run.h"
#include "unthrottled/guidance/spatial_thrust_estimator.h"
#include "unthrottled/guidance/thrust_estimator.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/mission/spatial_montecarlo_run.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled {
namespace spatial_motor_guidance_test {

namespace st = spatial::state;

// The scenario's job for `oracle` (guided without), commanded at the nominal plan's
// ignition (design 1: the motor errors below are relative to it), no sensor noise or delay.
MonteCarloJob spatial_job(const std::string& yaml_text, std::optional<OracleKnowledge> oracle) {
  const Scenario s = [&] {
    Scenario loaded = parse_scenario(yaml_text, testing::kSource + "/scenarios/spatial_solid_landing_guided.yaml");
    loaded.guidance->design_thrust_scale = 1.0;
    return loaded;
  }();
  MonteCarloJob job = montecarlo_job(s, oracle, false);
  EXPECT_TRUE(job.ready());
  job.spatial->dispersions.sensor_noise = spatial::SensorNoise{};
  return job;
}

const std::string& scenario_text() {
  static const std::string text = testing::read_file(testing::kSource + "/scenarios/spatial_solid_landing_guided.yaml");
  return text;
}

const MonteCarloJob& guided_job() {
  static const MonteCarloJob j = spatial_job(scenario_text(), std::nullopt);
  return j;
}

double planned_ignition() { return guided_job().spatial->law.motor->ignition_time(); }

// The nominal draw of `setup` with the motor's thrust scaled, its burn stretched and its
// ignition delayed.
spatial::RunDraw motor_draw(const spatial::CampaignSetup& setup, double thrust_scale, double ignition_delay,
                            double stretch = 1.0) {
  spatial::RunDraw d;
  d.initial_state = setup.initial_state;
  d.motor = {thrust_scale, stretch, ignition_delay};
  return d;
}

spatial::RunOutcome fly_motor(const spatial::CampaignSetup& setup, const spatial::RunDraw& draw,
                              spatial::InFlightGuidance* guidance) {
  RunRandom random(1, 0);
  return spatial::fly_drawn(setup, 0, draw, &random, guidance);
}

spatial::InFlightGuidance guidance_of(const MonteCarloJob& job) {
  const spatial::CampaignSetup& c = *job.spatial;
  return spatial::InFlightGuidance(job.spatial_guidance, c.law, c.options.step, c.dispersions.touchdown.speed_max);
}

// Ideal sensors, truth thrust +2 %, ignition 30 ms late: the planar fit's figures
// (tests/guidance/motor_test.cc). Measured: ignition error -6.9e-6 s, kappa 1.01982, the
// filter's k at the last re-plan 1.02000 (the planar fit's 6.8e-6 s, 1.01981, 1.01999).
TEST(SpatialGuidedMotor, EstimatesTheIgnitionTimeAndTheThrustScale) {
  spatial::InFlightGuidance g = guidance_of(guided_job());
  fly_motor(*guided_job().spatial, motor_draw(*guided_job().spatial, 1.02, 0.03), &g);
  ASSERT_TRUE(g.ignition() && g.ignition()->fitted());
  ASSERT_GT(g.replans().size(), 2u);
  std::printf("ignition error %.3e s, kappa %.5f, k last %.5f, s last %.5f, re-plans %zu\n",
              g.ignition()->ignition_time() - (planned_ignition() + 0.03), g.ignition()->thrust_scale(),
              g.replans().back().estimate.thrust_scale, g.replans().back().estimate.burn_time_stretch,
              g.replans().size());
  EXPECT_NEAR(g.ignition()->ignition_time(), planned_ignition() + 0.03, 3e-5);
  EXPECT_NEAR(g.ignition()->thrust_scale(), 1.02, 1e-3);
  EXPECT_GT(g.replans().front().t, planned_ignition() + 0.03);  // no re-plan before ignition
  EXPECT_NEAR(g.replans().back().estimate.thrust_scale, 1.02, 1e-4);
  EXPECT_NEAR(g.replans().back().estimate.burn_time_stretch, 1.0, 1e-3);  // the truth burns unstretched
}

// The spatial estimator on the planar stretch test's synthetic vertical burn
// (tests/guidance/stretch_estimator_test.cc: the rocket equation of the curve dispersed by
// (k, s), not the estimator's quadrature), upright with no gimbal swing, and the planar
// estimator on the same measurements: the same k and s (the vertical regressors are the same
// integrals), both near the truth. Measured at tau = 2.2 s: as the planar test's, |s - truth|
// 1.0e-3 and 2.8e-3; spatial minus planar below 1e-9.
TEST(SpatialGuidedMotor, EstimatorRecoversTheStretchOfASyntheticBurnAsThePlanarOne) {
  const spatial::Law& law = guided_job().spatial->law;
  const Motor& nominal = *law.motor;
  OscillatoryLaw planar_law;
  planar_law.vehicle.mass = law.vehicle.mass;
  planar_law.vehicle.inertia = law.vehicle.inertia[1];
  planar_law.vehicle.gravity = law.vehicle.gravity;
  planar_law.vehicle.delta_max = law.vehicle.delta_max;
  planar_law.vehicle.thrust = law.vehicle.thrust;
  planar_law.omega = law.omega;
  planar_law.motor = law.motor;
  for (const auto& [k, s] : {std::pair{1.01, 0.97}, std::pair{0.99, 1.03}}) {
    const ThrustCurve truth = disperse(nominal.curve(), {k, s, 0.0});
    const CurveTable table(truth);
    const double loaded = law.vehicle.mass, propellant = truth.propellant_mass, g = law.vehicle.gravity;
    const double h = 2.0 * M_PI / law.omega / 200.0;
    spatial::ThrustEstimator spatial_estimator(EstimatorSettings{}, law);
    ThrustEstimator planar_estimator(EstimatorSettings{}, planar_law);
    const double t0 = nominal.ignition_time() - 0.1, v0 = -6.0, tau_end = 2.2;
    const int steps = static_cast<int>(std::lround((0.1 + tau_end) / h));
    for (int i = 0; i <= steps; ++i) {
      const double t = t0 + i * h;
      const double mass = loaded - propellant * table.impulse(t - nominal.ignition_time()) / table.total_impulse();
      const double vz = v0 - g * (t - t0) + table.total_impulse() / propellant * std::log(loaded / mass);
      spatial::State y = spatial::upright_at_rest(Eigen::Vector3d(0.0, 0.0, 10.0));
      y[st::kVz] = vz;
      State yp = State::Zero();
      yp[state::kPz] = 10.0;
      yp[state::kVz] = vz;
      spatial_estimator.measure(t, y);
      spatial_estimator.command(h, spatial::HeldCommand{});
      planar_estimator.measure(t, yp);
      planar_estimator.command(h, 0.0, 0.0);
    }
    const spatial::ForceEstimate e = spatial_estimator.estimate();
    const ModelEstimate p = planar_estimator.estimate(t0 + steps * h);
    std::printf("truth k %.3f s %.3f: spatial k %.6f s %.6f, planar k %.6f s %.6f\n", k, s, e.thrust_scale,
                e.burn_time_stretch, p.thrust_scale, p.burn_time_stretch);
    EXPECT_NEAR(e.burn_time_stretch, s, 5e-3);
    EXPECT_NEAR(e.thrust_scale, k, 5e-3);
    EXPECT_NEAR(e.burn_time_stretch, p.burn_time_stretch, 1e-9);
    EXPECT_NEAR(e.thrust_scale, p.thrust_scale, 1e-9);
  }
}

// A motor 2 % weak (thrust and impulse) lit 20 ms early: tracking the plan open loop it
// touches down at 1.41 m/s (measured); guided, the re-plans of the burn land it at 0.90 m/s,
// 0.010 m from the pad (measured; on time or 20 ms late no re-plan of this motor solves and
// both fly the plan to 1.41 and 2.66 m/s).
TEST(SpatialGuidedMotor, WeakMotorLandsGuidedWhereOpenLoopTrackingDoesNot) {
  const spatial::CampaignSetup& c = *guided_job().spatial;
  const spatial::RunDraw draw = motor_draw(c, 0.98, -0.02);
  const spatial::RunOutcome open = fly_motor(c, draw, nullptr);
  spatial::InFlightGuidance g = guidance_of(guided_job());
  const spatial::RunOutcome guided = fly_motor(c, draw, &g);
  std::printf("open: speed %.3f m/s, error %.3f m; guided: speed %.3f m/s, error %.3f m, tilt %.2f deg\n", open.speed,
              open.position_error, guided.speed, guided.position_error, guided.tilt * 180.0 / M_PI);
  ASSERT_EQ(open.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_FALSE(open.success);
  EXPECT_GT(open.speed, c.dispersions.touchdown.speed_max);
  ASSERT_EQ(guided.flight.stop_reason, StopReason::kTouchdown);
  EXPECT_TRUE(guided.success);
  EXPECT_LT(guided.speed, c.dispersions.touchdown.speed_max);
}

// The oracles' truth plans: after ignition the motor lights exactly the drawn delay after
// the commanded ignition; before the flight the planner chooses it (the nominal draw's body
// rates lie along the roll axis: the coast is exact and the plan solved once). Both land the
// weak motor lit early of the test above; the one before the flight also lit 20 ms
// late (it commands the ignition so that the motor lights where its plan says).
TEST(SpatialGuidedMotor, OraclesPlanTheTruthMotorAndLandTheWeakOne) {
  const MonteCarloJob after = spatial_job(scenario_text(), OracleKnowledge::kAfterIgnition);
  const MonteCarloJob before = spatial_job(scenario_text(), OracleKnowledge::kBeforeFlight);
  const spatial::CampaignSetup& c = *after.spatial;
  for (double delay : {-0.02}) {
    RunRandom random(1, 0);
    const spatial::OracleRun o = spatial::fly_oracle_drawn(c, *after.spatial_guidance, 0, motor_draw(c, 0.98, delay),
                                                           &random, OracleKnowledge::kAfterIgnition);
    ASSERT_TRUE(o.plan_solved) << delay << ": " << to_string(o.plan_status);
    EXPECT_EQ(o.ignition_time, c.law.motor->ignition_time() + delay);
    EXPECT_TRUE(o.outcome.success) << delay << ": speed " << o.outcome.speed;
  }
  RunRandom random(1, 0);
  const spatial::CampaignSetup& cb = *before.spatial;
  const spatial::OracleRun o = spatial::fly_oracle_drawn(cb, *before.spatial_guidance, 0, motor_draw(cb, 0.98, 0.02),
                                                         &random, OracleKnowledge::kBeforeFlight);
  ASSERT_TRUE(o.plan_solved);
  EXPECT_TRUE(o.outcome.success) << "speed " << o.outcome.speed;
  // A weak motor is lit earlier than the nominal plan's.
  EXPECT_LT(o.ignition_time, cb.law.motor->ignition_time());
}

// coast_flight (RK4 of the torque-free rigid body) against the exact coast of
// spatial_motor_phase.h for body rates along a principal axis (the roll axis): position,
// velocity and attitude after 0.8 s. Measured: 2e-14 m, 4e-15 m/s, quaternion 1e-15.
TEST(SpatialGuidedMotor, CoastFlightIsTheExactCoastAlongAPrincipalAxis) {
  const spatial::CampaignSetup& c = *guided_job().spatial;
  spatial::Vehicle v = c.vehicle;
  v.force = Eigen::Vector3d(0.1, -0.2, 0.05);
  spatial::State x = c.initial_state;
  x[st::kWz] = 0.3;
  const spatial::State flown = spatial::coast_flight(x, 0.8, v, c.options.step);
  const spatial::State exact = spatial::coast_state(x, 0.8, spatial::coast_acceleration(v));
  EXPECT_LT((flown.segment<3>(st::kPx) - exact.segment<3>(st::kPx)).norm(), 1e-10);
  EXPECT_LT((flown.segment<3>(st::kVx) - exact.segment<3>(st::kVx)).norm(), 1e-10);
  EXPECT_LT((flown.segment<4>(st::kQw) - exact.segment<4>(st::kQw)).norm(), 1e-10);
}

// The planar embedding: the spatial scenario started in the x-z plane (py = vy = 0, no roll
// rate) is the planar solid_landing_guided.yaml problem (same vehicle, motor, Q and R on the
// in-plane axes, planner and guidance settings); its guided flight on the weak motor lit
// early of the tests above (2 %, 20 ms) reproduces the planar guided flight of the same motor:
// the same plan and ignition fit (to rounding: 6e-11 s measured), the same 10 re-plans, and a
// touchdown 2.0e-5 s, 8.8e-6 m (px) and 2.5e-7 m/s (vz) from the planar one (measured). The
// touchdown differs by more than rounding because each re-plan is solved to Ipopt's tol of
// 1e-6 by two transcriptions (12 states against 6), so the flown references differ at that
// level; the bounds are 5 x the measured differences.
TEST(SpatialGuidedMotor, InPlaneGuidedFlightIsThePlanarOne) {
  std::string text = scenario_text();
  const std::string from = "initial_state: {px: -2, py: 1.5, pz: 20, vx: 1, vy: -0.5, vz: -10, wz_deg_s: 10}";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "initial_state: {px: -2, py: 0, pz: 20, vx: 1, vy: 0, vz: -10}");
  const MonteCarloJob sj = spatial_job(text, std::nullopt);
  const spatial::CampaignSetup& c = *sj.spatial;
  spatial::InFlightGuidance sg = guidance_of(sj);
  const spatial::RunOutcome so = fly_motor(c, motor_draw(c, 0.98, -0.02), &sg);

  Scenario ps = load_scenario(testing::kSource + "/scenarios/solid_landing_guided.yaml");
  ps.guidance->design_thrust_scale = 1.0;
  MonteCarloJob pj = montecarlo_job(ps, std::nullopt, false);
  ASSERT_TRUE(pj.ready());
  pj.setup.dispersions = without_spreads(pj.setup.dispersions);
  RunRandom random(1, 0);
  RunDraw pd = draw_run(pj.setup, &random);
  pd.motor = {0.98, 1.0, -0.02};
  InFlightGuidance pg(pj.guidance, pj.setup.law, pj.setup.options.step, pj.setup.dispersions.touchdown.speed_max);
  const RunOutcome po = fly_drawn(pj.setup, 0, pd, &random, &pg);

  ASSERT_EQ(so.flight.stop_reason, StopReason::kTouchdown);
  ASSERT_EQ(po.flight.stop_reason, StopReason::kTouchdown);
  ASSERT_TRUE(sg.ignition() && sg.ignition()->fitted() && pg.ignition() && pg.ignition()->fitted());
  const spatial::State& xs = so.flight.final_state;
  const State& xp = po.flight.final_state;
  std::printf("spatial - planar: planned ignition %.2e s, fit %.2e s, touchdown t %.2e s, px %.2e m, vz %.2e m/s; "
              "|py| %.2e m; re-plans %zu / %zu, touchdown vz %.4f m/s\n",
              c.law.motor->ignition_time() - pj.setup.law.motor->ignition_time(),
              sg.ignition()->ignition_time() - pg.ignition()->ignition_time(), so.flight.stop_time - po.flight.stop_time,
              xs[st::kPx] - xp[state::kPx], xs[st::kVz] - xp[state::kVz], std::abs(xs[st::kPy]), sg.replans().size(),
              pg.replans().size(), xs[st::kVz]);
  EXPECT_NEAR(c.law.motor->ignition_time(), pj.setup.law.motor->ignition_time(), 1e-9);
  EXPECT_NEAR(sg.ignition()->ignition_time(), pg.ignition()->ignition_time(), 1e-9);
  EXPECT_EQ(sg.replans().size(), pg.replans().size());
  EXPECT_TRUE(so.success && po.success);
  EXPECT_NEAR(so.flight.stop_time, po.flight.stop_time, 1e-4);
  EXPECT_NEAR(xs[st::kPx], xp[state::kPx], 5e-5);
  EXPECT_NEAR(xs[st::kVz], xp[state::kVz], 2e-6);
  EXPECT_LT(std::abs(xs[st::kPy]), 1e-9);
}

}  // namespace spatial_motor_guidance_test
}  // namespace unthrottled
