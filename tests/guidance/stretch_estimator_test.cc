// The burn-time stretch s of a solid motor in the thrust estimator (an EKF state) against
// a synthetic vertical burn whose velocity is the rocket equation of the stretched curve,
// not the estimator's quadrature; and the re-plans' motor model against the dispersion's.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/guidance/thrust_estimator.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

// The guided solid scenario's law: the G25 lit at the pre-flight plan's ignition.
const OscillatoryLaw& solid_law() {
  static const OscillatoryLaw law = [] {
    const Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) +
                                     "/scenarios/solid_landing_guided.yaml");
    const MonteCarloJob job = montecarlo_job(s, std::nullopt, false);
    EXPECT_TRUE(job.ready());
    return job.setup.law;
  }();
  return law;
}

struct StretchFit {
  double thrust_scale = 0.0;  ///< k at tau_end
  double stretch = 0.0;       ///< s at tau_end
  double stretch_sigma = 0.0;
};

// A vertical fall (theta = q = 0, no gimbal swing: A = delta_bar = 0) through the burn of
// the nominal curve dispersed by (k, s), lit at the law's ignition time, measured every
// control step until tau_end after ignition (vz with white noise of `noise` m/s). The
// truth velocity is closed form: with m(tau) = m_L - m_p I(tau) / I_total (dm = -m_p / I_total
// dI), the burn adds dv = (I_total / m_p) ln(m_L / m(tau)) for the dispersed curve's I.
StretchFit fly_stretched(double k, double s, double tau_end, double noise) {
  const OscillatoryLaw& law = solid_law();
  const Motor& nominal = *law.motor;
  const ThrustCurve truth = disperse(nominal.curve(), {k, s, 0.0});
  const CurveTable table(truth);
  const double loaded = law.vehicle.mass, propellant = truth.propellant_mass;
  const double g = law.vehicle.gravity, h = 1.0 / (law.omega / (2.0 * M_PI)) / 200.0;
  ThrustEstimator estimator(EstimatorSettings{}, law);
  std::mt19937_64 random(7);
  std::normal_distribution<double> white(0.0, noise);
  const double t0 = nominal.ignition_time() - 0.1, v0 = -6.0;
  const int steps = static_cast<int>(std::lround((0.1 + tau_end) / h));
  for (int i = 0; i <= steps; ++i) {
    const double t = t0 + i * h;
    const double tau = t - nominal.ignition_time();
    const double mass = loaded - propellant * table.impulse(tau) / table.total_impulse();
    State y = State::Zero();
    y[state::kPz] = 10.0;
    y[state::kVz] = v0 - g * (t - t0) + table.total_impulse() / propellant * std::log(loaded / mass);
    y[state::kVz] += noise > 0.0 ? white(random) : 0.0;
    estimator.measure(t, y);
    estimator.command(h, 0.0, 0.0);
  }
  const ModelEstimate e = estimator.estimate(t0 + steps * h);
  return {e.thrust_scale, e.burn_time_stretch, e.burn_time_stretch_sigma};
}

// A 3 % shorter burn of a 1 % stronger motor, and a 3 % longer one of a 1 % weaker motor
// (1.5 sigma of the default dispersions each), with ideal measurements. Over the flat part
// of the curve mostly k / s is seen (measured at tau = 1.0 s: s 0.987 and 1.013 for the
// truths 0.97 and 1.03, k / s within 0.2 % of the truth); the ripples and the tail, which
// falls from tau ~1.8 s on, separate them. Measured at tau = 2.2 s (where the guided
// landings' last re-plans are): |s - truth| 1.0e-3 and 2.8e-3, |k - truth| 4.5e-4 and
// 2.3e-3, the filter's sigma of s 0.0043 and 0.0057.
TEST(StretchEstimator, ConvergesToTheStretchOfASyntheticBurn) {
  for (const auto& [k, s] : {std::pair{1.01, 0.97}, std::pair{0.99, 1.03}}) {
    const StretchFit early = fly_stretched(k, s, 1.0, 0.0);
    const StretchFit fit = fly_stretched(k, s, 2.2, 0.0);
    std::printf("truth k %.3f s %.3f: tau 1.0 s k %.5f s %.5f; tau 2.2 s k %.5f s %.5f (sigma %.4f)\n",
                k, s, early.thrust_scale, early.stretch, fit.thrust_scale, fit.stretch,
                fit.stretch_sigma);
    EXPECT_NEAR(fit.stretch, s, 5e-3);
    EXPECT_NEAR(fit.thrust_scale, k, 5e-3);
    // Closer than the prior's 2 % and than at 1 s: the tail carries the information.
    EXPECT_LT(std::abs(fit.stretch - s), std::abs(early.stretch - s));
    EXPECT_LT(fit.stretch_sigma, 0.01);
  }
}

// The same burns through the default dispersions' velocity noise (5 mm/s 1-sigma per step).
// Measured at tau = 2.2 s: |s - truth| 4.3e-3 and 1.3e-3, |k - truth| 3.2e-3 and 1.7e-3.
TEST(StretchEstimator, ConvergesThroughSensorNoise) {
  for (const auto& [k, s] : {std::pair{1.01, 0.97}, std::pair{0.99, 1.03}}) {
    const StretchFit fit = fly_stretched(k, s, 2.2, 0.005);
    std::printf("noisy: truth k %.3f s %.3f: k %.5f s %.5f (sigma %.4f)\n", k, s, fit.thrust_scale,
                fit.stretch, fit.stretch_sigma);
    EXPECT_NEAR(fit.stretch, s, 1e-2);
    EXPECT_NEAR(fit.thrust_scale, k, 1e-2);
  }
}

// A motor without stretch keeps s = 1: no drift from the trade-off with k. Measured at
// tau = 2.2 s: s 0.99997, k 1.01967 for the truth 1.02.
TEST(StretchEstimator, KeepsTheNominalBurnTimeOfAnUnstretchedMotor) {
  const StretchFit fit = fly_stretched(1.02, 1.0, 2.2, 0.0);
  std::printf("unstretched: k %.6f s %.6f\n", fit.thrust_scale, fit.stretch);
  EXPECT_NEAR(fit.stretch, 1.0, 1e-3);
  EXPECT_NEAR(fit.thrust_scale, 1.02, 1e-3);
}

// The re-plans' motor: T(t) = (k / s) T_nom((t - t_ign) / s), the motor's mass at t the
// nominal one's at t_ign + (t - t_ign) / s (same propellant, impulse k I_nom).
TEST(StretchEstimator, ReplanMotorIsTheCurveScaledAndStretchedAsDrawn) {
  const Motor& nominal = *solid_law().motor;
  ModelEstimate e;
  e.thrust_scale = 1.013;
  e.burn_time_stretch = 0.972;
  const double ignition = 0.41;
  const auto motor = estimated_motor(nominal, e, ignition);
  const Vehicle loaded = solid_law().vehicle;
  for (double tau : {0.01, 0.05, 0.3, 1.0, 1.9, 2.5, 3.2, 5.0}) {
    const double t = ignition + tau, w = tau / e.burn_time_stretch;
    EXPECT_NEAR(motor->thrust(t), e.thrust_scale / e.burn_time_stretch * thrust_at(nominal.curve(), w),
                1e-12) << tau;
    EXPECT_NEAR(motor->vehicle_at(loaded, t).mass, mass_at(nominal.curve(), loaded.mass, w), 1e-12)
        << tau;
  }
  EXPECT_NEAR(motor->burn_time(), e.burn_time_stretch * nominal.burn_time(), 1e-12);
}

}  // namespace
}  // namespace unthrottled
