// Tracking pieces: the reference interpolant, TVLQR against the constant LQR and against a
// discrete-time Riccati recursion, and tracking a reference the averaged model can fly.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/controller/tvlqr.h"
#include "unthrottled/sim/dynamics.h"
#include "controller_test_support.h"

namespace unthrottled {
namespace {

using testing::kQ;
using testing::kR;

// A smooth, dynamically consistent reference: the averaged closed-loop hover-LQR flight of
// the paper landing, sampled every `every` RK4 steps.
ReferenceTrajectory averaged_landing_reference(int every = 1) {
  const Vehicle v = paper_vehicle();
  FlightSetup f;
  f.model = PlantModel::kAveraged;
  f.plant = v;
  f.law = make_oscillatory_law(v, gain_matrix(hover_lqr(v, kQ, kR)), 3.0, ThrustFactorModel::kPaper);
  f.reference = hover_reference(v, (State() << 0, 0, 0, -0.3, 0, 0).finished());
  f.initial_state << -2, 2, 0, 0, 0, 0;
  f.options.step = 1.0 / 600.0;
  f.options.t_max = 30.0;
  const FlightRecord r = fly(f);
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  for (std::size_t i = 0; i + 1 < r.t.size(); i += every) {  // drop the touchdown sample
    t.push_back(r.t[i]);
    x.push_back(r.x[i]);
    u.push_back(Input(r.control[i].delta_bar, r.control[i].thrust_increment));
  }
  return make_reference_trajectory(t, x, u, v);
}

TEST(ReferenceTrajectory, RejectsBadSamples) {
  const Vehicle v = paper_vehicle();
  std::vector<State> x(2, State::Zero());
  std::vector<Input> u(2, hover_input(v));
  EXPECT_THROW(make_reference_trajectory({0.0, 0.0}, x, u, v), std::invalid_argument);
  EXPECT_THROW(make_reference_trajectory({0.0}, {x[0]}, {u[0]}, v), std::invalid_argument);
  EXPECT_THROW(make_reference_trajectory({0.0, 1.0, 2.0}, x, u, v), std::invalid_argument);
}

TEST(ReferenceTrajectory, InterpolatesAtSamplesExactlyAndHoldsAfterTheEnd) {
  const ReferenceTrajectory ref = averaged_landing_reference(10);
  for (std::size_t k = 0; k < ref.t.size(); k += 17) {
    EXPECT_LT((reference_at(ref, ref.t[k]).x - ref.x[k]).norm(), 1e-12);
  }
  const Reference after = reference_at(ref, ref.final_time() + 1.0);
  EXPECT_EQ(after.x, ref.x.back());
  EXPECT_EQ(after.u, hover_input(ref.vehicle));
}

TEST(ReferenceTrajectory, HermiteInterpolantIsFourthOrderInTheSampleSpacing) {
  // Away from the saturated start (t > 1.5 s) the averaged flight is smooth; the cubic
  // Hermite interpolant's error falls by 2^4 when the sample spacing halves (allow 12..20).
  const ReferenceTrajectory fine = averaged_landing_reference(1);
  auto error = [&](int every) {
    const ReferenceTrajectory coarse = averaged_landing_reference(every);
    double worst = 0.0;
    for (std::size_t i = 0; i < fine.t.size(); ++i) {
      if (fine.t[i] < 1.5 || fine.t[i] > coarse.final_time()) continue;
      worst = std::max(worst, (reference_at(coarse, fine.t[i]).x - fine.x[i]).norm());
    }
    return worst;
  };
  const double e1 = error(40), e2 = error(20);
  std::printf("Hermite interpolation error %.3e -> %.3e, ratio %.2f\n", e1, e2, e1 / e2);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(Tvlqr, EqualsTheConstantLqrOnAHoverReference) {
  // With the hover CARE solution as terminal weight, P(t) = P_care solves the Riccati
  // equation exactly along a constant hover reference, so K(t) = K_lqr everywhere, to
  // rounding (measured 2.2e-16; bound 1e-13).
  const Vehicle v = paper_vehicle();
  const LqrResult lqr = hover_lqr(v, kQ, kR);
  std::vector<double> t;
  for (int k = 0; k <= 50; ++k) t.push_back(0.1 * k);
  const ReferenceTrajectory hover = make_reference_trajectory(
      t, std::vector<State>(t.size(), State::Zero()), std::vector<Input>(t.size(), hover_input(v)), v);
  const GainSchedule s = time_varying_lqr(hover, kQ, kR, lqr.P, 4);
  for (const GainMatrix& K : s.K) EXPECT_LT((K - gain_matrix(lqr)).cwiseAbs().maxCoeff(), 1e-13);
  // From a zero terminal weight the gains converge to the LQR ones far from tf (the slowest
  // closed-loop mode is -0.1/s, so 5 s leaves exp(-2 * 0.1 * 5) ~ 37 %: use a 60 s horizon,
  // which leaves exp(-12) ~ 6e-6 of the gains ~1; measured 1.3e-5; bound 5e-5).
  std::vector<double> long_t;
  for (int k = 0; k <= 600; ++k) long_t.push_back(0.1 * k);
  const ReferenceTrajectory long_hover = make_reference_trajectory(
      long_t, std::vector<State>(long_t.size(), State::Zero()),
      std::vector<Input>(long_t.size(), hover_input(v)), v);
  const GainSchedule z = time_varying_lqr(long_hover, kQ, kR, StateMatrix::Zero(), 4);
  EXPECT_LT((z.K.front() - gain_matrix(lqr)).cwiseAbs().maxCoeff(), 5e-5);
}

TEST(Tvlqr, MatchesADiscreteTimeRiccatiRecursion) {
  // Independent check along the (non-hover) landing reference: the discrete Riccati
  // recursion of the Euler-discretized system (A_d = I + A dt, B_d = B dt, Q dt, R dt) tends
  // to the continuous solution with error O(dt); with dt = 2e-4 s and |A| ~ 20 the expected
  // gap is ~1e-3 relative to max |K|: measured 1.34e-3 (4.96e-3 on a scale of 3.71); bound
  // 4e-3.
  const ReferenceTrajectory ref = averaged_landing_reference(10);
  const StateMatrix Qf = StateMatrix::Identity() * 5.0;
  const GainSchedule s = time_varying_lqr(ref, kQ, kR, Qf, 8);
  const StateMatrix Q = kQ.asDiagonal();
  const Eigen::Matrix2d R = kR.asDiagonal();
  auto discrete_gain_at_start = [&](double dt) {
    StateMatrix P = Qf;
    const int steps = static_cast<int>(std::round((ref.final_time() - ref.start_time()) / dt));
    GainMatrix K;
    for (int i = steps; i > 0; --i) {
      const Reference r = reference_at(ref, ref.start_time() + (i - 0.5) * dt);
      StateMatrix A;
      InputMatrix B;
      averaged_dynamics_jacobian(r.x, r.u, ref.vehicle, &A, &B);
      const StateMatrix Ad = StateMatrix::Identity() + A * dt;
      const InputMatrix Bd = B * dt;
      const Eigen::Matrix2d S = R * dt + Bd.transpose() * P * Bd;
      K = S.ldlt().solve(Bd.transpose() * P * Ad);  // u_k = -K x_k
      P = Q * dt + Ad.transpose() * P * (Ad - Bd * K);
      P = 0.5 * (P + P.transpose());
    }
    return K;
  };
  const GainMatrix K_discrete = discrete_gain_at_start(2e-4);
  const double gap_coarse = (s.K.front() - discrete_gain_at_start(4e-4)).cwiseAbs().maxCoeff();
  const GainMatrix K0 = s.K.front();
  const double scale = K0.cwiseAbs().maxCoeff();
  std::printf("TVLQR K(t0) vs discrete recursion: max diff %.3e (scale %.3f)\n",
              (K0 - K_discrete).cwiseAbs().maxCoeff(), scale);
  EXPECT_LT((K0 - K_discrete).cwiseAbs().maxCoeff(), 4e-3 * scale);
  // First order: halving dt halves the gap, ratio 2 up to the O(dt^2) term (~dt |A| ~ 1 %
  // of it): measured 1.995; bound 2 +/- 0.03.
  const double ratio = gap_coarse / (K0 - K_discrete).cwiseAbs().maxCoeff();
  std::printf("gap ratio dt 4e-4 / 2e-4: %.3f\n", ratio);
  EXPECT_NEAR(ratio, 2.0, 0.03);
  // And it is not the constant LQR gain: the reference matters.
  const LqrResult lqr = hover_lqr(paper_vehicle(), kQ, kR);
  EXPECT_GT((K0 - gain_matrix(lqr)).cwiseAbs().maxCoeff(), 1e-2 * scale);
}

TEST(Tracking, AveragedModelReproducesAnAveragedReference) {
  // Tracking a reference that is itself an averaged closed-loop flight: the error starts at
  // zero and stays at the interpolation error (RK4 and the Hermite interpolant, ~1e-9 m).
  const ReferenceTrajectory ref = averaged_landing_reference(1);
  const Vehicle v = paper_vehicle();
  const LqrResult lqr = hover_lqr(v, kQ, kR);
  for (bool tvlqr : {false, true}) {
    FlightSetup f;
    f.model = PlantModel::kAveraged;
    f.plant = v;
    f.law = make_oscillatory_law(v, gain_matrix(lqr), 3.0, ThrustFactorModel::kPaper);
    auto tracking = std::make_shared<Tracking>();
    tracking->reference = ref;
    tracking->gains = tvlqr ? time_varying_lqr(ref, kQ, kR, lqr.P, 4) : constant_gain_schedule(gain_matrix(lqr));
    f.tracking = tracking;
    f.initial_state = ref.x.front();
    f.options.step = 1.0 / 600.0;
    f.options.t_max = 30.0;
    const FlightRecord r = fly(f);
    double worst = 0.0;
    for (std::size_t i = 0; i + 1 < r.t.size() && r.t[i] <= ref.final_time(); ++i)
      worst = std::max(worst, (r.x[i].head<2>() - reference_at(ref, r.t[i]).x.head<2>()).norm());
    // The reference's input is linear between samples while the flown law's input moves
    // with the state inside a step: O(h^2 |u''|) input error -> ~1e-6 m (measured 2.3e-6).
    EXPECT_LT(worst, 1e-5) << (tvlqr ? "tvlqr" : "constant");
  }
}

}  // namespace
}  // namespace unthrottled
