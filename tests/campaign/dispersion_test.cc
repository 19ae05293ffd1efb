// The dispersion physics of a Monte Carlo run (campaign/monte_carlo.h fly_run, the path
// `unthrottled montecarlo` takes) against analytic answers, one dispersion at a time with
// every other spread zero:
// - a constant wind force F on a vehicle whose thrust balances its weight, gimbal at 0:
//   p(t) = p0 + F t^2 / (2 m), v(t) = F t / m (RK4 integrates these polynomials exactly);
// - a gimbal misalignment b under the hover LQR law: the averaged model's equilibrium needs
//   a zero mean body gimbal angle, so the law settles at delta_sf = K_delta,px (px_ref - px)
//   = -b, a lateral offset px - px_ref = b / K_delta,px;
// - sensor noise: on a vehicle without lever arm, a law that feeds back only the measured
//   theta (theta stays 0) turns the first noise draw into vx(h) = h (T/m) sin(-sigma n):
//   the recovered draws have the configured standard deviation;
// - a control delay of d steps: with the measured pz moving linearly, the commands are those
//   of the undelayed law d steps late (the first state held before it exists), which gives
//   vx at the end in closed form;
// and the drawn spreads themselves (wind force, misalignment, delay) against their
// distributions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/sim/vehicle.h"
#include "campaign_test_support.h"

namespace unthrottled {
namespace {

constexpr double kStep = 1.0 / 600.0;  // s, the paper scenario's RK4 step

using testing::no_dispersions;

// The paper vehicle with thrust equal to its weight and no lever arm: with the gimbal at 0
// it neither accelerates nor turns, and a gimbal angle delta only tilts the thrust
// (vx' = g sin(delta - theta), q' = 0). The law has gains K (zero: gimbal at 0), no
// oscillation (dT_ref = 0 and K_dT = 0 give A(0) = 0) and regulates to `setpoint`.
CampaignSetup balanced_setup(const GainMatrix& K, const State& x0, double t_max) {
  CampaignSetup s;
  s.vehicle = paper_vehicle();
  s.vehicle.thrust = s.vehicle.weight();
  s.vehicle.lever_arm = 0.0;
  s.law = make_oscillatory_law(s.vehicle, K, 3.0, ThrustFactorModel::kPaper);
  s.reference = Reference{State::Zero(), Input::Zero()};
  s.initial_state = x0;
  s.options.step = kStep;
  s.options.t_max = t_max;
  s.options.stop_at_touchdown = false;
  s.options.keep_trajectory = false;
  s.dispersions = no_dispersions();
  return s;
}

// Root-mean-square of values (about 0).
double rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum / v.size());
}

// RMS of a standard normal clipped at 3 sigma: sqrt(E[min(|n|, 3)^2]) = sqrt(0.99501).
const double kClippedRms = std::sqrt(0.99501);

TEST(DispersionPhysics, ConstantWindGivesUniformAcceleration) {
  CampaignSetup setup = balanced_setup(GainMatrix::Zero(), (State() << 0.3, 5.0, 0.2, -0.1, 0, 0).finished(), 2.0);
  setup.dispersions.wind_force = Eigen::Vector2d(0.1, 0.05);
  const double m = setup.vehicle.mass, t = setup.options.t_max;
  int checked = 0;
  for (int run = 0; run < 5; ++run) {
    const RunOutcome o = fly_run(setup, 7, run);
    const Eigen::Vector2d f = o.draw.wind_force;
    ASSERT_GT(f.norm(), 0.0);
    const State& x = o.flight.final_state;
    ASSERT_EQ(o.flight.stop_reason, StopReason::kTMax);
    // Degree-2 polynomials: RK4 is exact; what is left is rounding over 1200 steps,
    // measured 1.5e-14 at most; bound 1e-13.
    EXPECT_NEAR(x[state::kVx], 0.2 + f[0] * t / m, 1e-13) << run;
    EXPECT_NEAR(x[state::kVz], -0.1 + f[1] * t / m, 1e-13) << run;
    EXPECT_NEAR(x[state::kPx], 0.3 + 0.2 * t + f[0] * t * t / (2 * m), 1e-13) << run;
    EXPECT_NEAR(x[state::kPz], 5.0 - 0.1 * t + f[1] * t * t / (2 * m), 1e-13) << run;
    EXPECT_EQ(x[state::kTheta], 0.0);
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST(DispersionPhysics, DrawnSpreadsHaveTheirStandardDeviations) {
  // 20000 runs of one step each: the RMS of n clipped normal draws has a relative standard
  // error of ~1/sqrt(2n) = 0.5 %; bound 2.5 % (5 standard errors; measured -1.2 % for the
  // x wind, +0.1 % for z, -0.1 % for the misalignment). The delay is uniform on
  // [0, delay_max] rounded to whole steps: mean delay_max / 2 (standard error
  // delay_max / sqrt(12 n) = 2e-5 s; bound 1e-4 s; measured 0.004993 s).
  CampaignSetup setup = balanced_setup(GainMatrix::Zero(), State::Zero(), kStep);
  setup.options.t_max = kStep;
  setup.dispersions.wind_force = Eigen::Vector2d(0.1, 0.05);
  setup.dispersions.misalignment = 0.2 * std::numbers::pi / 180;
  setup.dispersions.delay_max = 0.01;
  const int n = 20000;
  std::vector<double> fx, fz, b;
  double delay_sum = 0.0, max_abs_fx = 0.0;
  int max_steps = 0;
  for (int run = 0; run < n; ++run) {
    const RunDraw w = fly_run(setup, 3, run).draw;
    fx.push_back(w.wind_force[0]);
    fz.push_back(w.wind_force[1]);
    b.push_back(w.misalignment);
    delay_sum += w.delay;
    max_abs_fx = std::max(max_abs_fx, std::abs(w.wind_force[0]));
    max_steps = std::max(max_steps, w.delay_steps);
    EXPECT_EQ(w.delay, w.delay_steps * kStep);
  }
  EXPECT_NEAR(rms(fx) / (0.1 * kClippedRms), 1.0, 0.025);
  EXPECT_NEAR(rms(fz) / (0.05 * kClippedRms), 1.0, 0.025);
  EXPECT_NEAR(rms(b) / (setup.dispersions.misalignment * kClippedRms), 1.0, 0.025);
  EXPECT_LE(max_abs_fx, 3.0 * 0.1);  // clipped at 3 sigma
  EXPECT_NEAR(delay_sum / n, 0.005, 1e-4);
  EXPECT_EQ(max_steps, 6);  // 0.01 s / (1/600 s)
}

TEST(DispersionPhysics, MisalignmentGivesTheSteadyLateralOffset) {
  // The paper's lander and hover LQR law (3 Hz oscillation) holding a hover 5 m up; after
  // 30 s the lateral modes (slowest -1 1/s) have settled to e^-30. The flight with a drawn
  // bias b is compared with the same flight without one, which removes the periodic orbit's
  // own mean offset. Measured: the offset is b / K_px to 5.5e-8 relative (what the 3 Hz
  // oscillation of the law's feedback leaves); bound 3e-7.
  const Vehicle v = paper_vehicle();
  const LqrResult lqr = hover_lqr(v, (State() << 1, 1, 1, 100, 1, 0.1).finished(), Input(10, 1));
  CampaignSetup setup;
  setup.vehicle = v;
  setup.law = make_oscillatory_law(v, gain_matrix(lqr), 3.0, ThrustFactorModel::kPaper);
  const State hover = (State() << 0, 5, 0, 0, 0, 0).finished();
  setup.reference = hover_reference(v, hover);
  setup.initial_state = hover;
  setup.options.step = kStep;
  setup.options.t_max = 30.0;
  setup.options.stop_at_touchdown = false;
  setup.options.keep_trajectory = false;
  setup.dispersions = no_dispersions();
  const RunOutcome aligned = fly_run(setup, 1, 0);
  setup.dispersions.misalignment = 0.2 * std::numbers::pi / 180;
  const double k_px = lqr.K(input::kDeltaBar, state::kPx);
  for (int run = 0; run < 3; ++run) {
    const RunOutcome o = fly_run(setup, 1, run);
    const double b = o.draw.misalignment;
    const double offset = o.flight.final_state[state::kPx] - aligned.flight.final_state[state::kPx];
    EXPECT_NEAR(offset / (b / k_px), 1.0, 3e-7) << run;
  }
}

TEST(DispersionPhysics, SensorNoiseHasTheConfiguredStandardDeviation) {
  // delta = K_theta (0 - theta_measured) = -sigma n with K_theta = 1; over one step of h,
  // vx(h) = h g sin(-sigma n) exactly (the thrust balances the weight), so
  // sigma n = -asin(vx / (h g)). Same statistics as DrawnSpreads: bound 2.5 % on the RMS
  // (measured -0.9 %), and the mean within 5 standard errors, 5 sigma / sqrt(n) = 0.035 sigma
  // (measured -0.006 sigma).
  for (int component : {state::kTheta, state::kPx}) {
    GainMatrix K = GainMatrix::Zero();
    K(input::kDeltaBar, component) = 1.0;
    CampaignSetup setup = balanced_setup(K, State::Zero(), kStep);
    const double sigma = component == state::kTheta ? 0.0017453292519943296 : 0.005;
    setup.dispersions.sensor_noise.setZero();
    setup.dispersions.sensor_noise[component] = sigma;
    const double g = setup.vehicle.gravity;
    const int n = 20000;
    std::vector<double> noise;
    double sum = 0.0;
    for (int run = 0; run < n; ++run) {
      const RunOutcome o = fly_run(setup, 11, run);
      noise.push_back(-std::asin(o.flight.final_state[state::kVx] / (kStep * g)));
      sum += noise.back();
    }
    EXPECT_NEAR(rms(noise) / sigma, 1.0, 0.025) << kStateNames[component];
    EXPECT_NEAR(sum / n, 0.0, 5.0 * sigma / std::sqrt(n)) << kStateNames[component];
  }
}

TEST(DispersionPhysics, DelayLagsTheMeasurementByWholeSteps) {
  // delta_k = eps (pz_ref - pz_measured,k) with pz_measured,k = pz(t_max(0, k - d)), a
  // probe gain eps = 1e-6 rad/m so small that the tilt (|delta| <= 1e-5 rad) changes vz by
  // g delta^2 / 2 ~ 5e-10 m/s^2 only: pz(t) = pz0 + vz0 t stays linear to ~6e-11 m (6e-12 of
  // pz), and vx_N = sum_k h g sin(delta_k) in closed form. Measured 2.0e-12 relative; bound
  // 1e-11.
  const double eps = 1e-6, pz0 = 10.0, vz0 = -2.0;
  const int steps = 300;
  GainMatrix K = GainMatrix::Zero();
  K(input::kDeltaBar, state::kPz) = eps;
  CampaignSetup setup = balanced_setup(K, (State() << 0, pz0, 0, vz0, 0, 0).finished(), steps * kStep);
  setup.dispersions.delay_max = 0.01;  // 0..6 steps
  const double g = setup.vehicle.gravity;
  const auto closed_form_vx = [&](int d) {
    double vx = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double measured_pz = pz0 + vz0 * kStep * std::max(0, k - d);
      vx += kStep * g * std::sin(eps * (0.0 - measured_pz));
    }
    return vx;
  };
  std::vector<int> seen;
  for (int run = 0; run < 40 && seen.size() < 4; ++run) {
    const RunOutcome o = fly_run(setup, 2, run);
    const int d = o.draw.delay_steps;
    if (std::find(seen.begin(), seen.end(), d) != seen.end()) continue;
    seen.push_back(d);
    EXPECT_NEAR(o.flight.final_state[state::kVx] / closed_form_vx(d), 1.0, 1e-11) << "delay " << d;
    // Each step of delay moves vx by |vz0| h / mean(pz) = 3.5e-4 of it, 3e7 times the bound.
    if (d > 0) {
      EXPECT_GT(std::abs(closed_form_vx(d) / closed_form_vx(0) - 1.0), 3e-4 * d) << d;
    }
  }
  ASSERT_GE(seen.size(), 3u);
}

}  // namespace
}  // namespace unthrottled
