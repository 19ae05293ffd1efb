// The fixed-step loop with a sample-and-hold system: begin_step is called once per step
// before the step, the held value stays fixed inside the step, and touchdown is found on
// the held dynamics. Oracles are the closed-form discrete solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "unthrottled/sim/simulate.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {
namespace {

// pz' = u with u = -c pz(t_k) held over each step: the derivative is constant inside a step,
// so RK4 is exact and pz_k = pz_0 (1 - c h)^k.
struct HeldDecay {
  static constexpr int kDim = kStateDim;
  using Vector = State;
  double c = 2.0;
  double u = 0.0;
  int samples = 0;
  void begin_step(double, const Vector& x) {
    u = -c * x[state::kPz];
    ++samples;
  }
  Vector derivative(double, const Vector&) const {
    Vector f = Vector::Zero();
    f[state::kPz] = u;
    return f;
  }
};

TEST(SampledLoop, HeldInputGivesTheDiscreteSolutionAndOneSamplePerStep) {
  HeldDecay system;
  State x0 = State::Zero();
  x0[state::kPz] = 1.0;
  SimulationOptions o;
  o.step = 0.01;
  o.t_max = 1.0;
  const auto r = simulate(system, 0.0, x0, o);
  ASSERT_EQ(r.stop_reason, StopReason::kTMax);
  EXPECT_EQ(r.steps, 100);
  EXPECT_EQ(system.samples, 100);
  for (std::size_t k = 0; k < r.x.size(); ++k)  // rounding of 100 products: ~1e-14
    EXPECT_NEAR(r.x[k][state::kPz], std::pow(1.0 - 2.0 * 0.01, static_cast<double>(k)), 1e-13);
}

// pz' = vz, vz' = a with a = -g held: a fall from pz0 touches down at sqrt(2 pz0 / g); the
// step's cubic Hermite interpolant is exact for this quadratic, so the root is exact.
struct HeldFall {
  static constexpr int kDim = kStateDim;
  using Vector = State;
  double accel = 0.0;
  void begin_step(double, const Vector&) { accel = -9.81; }
  Vector derivative(double, const Vector& x) const {
    Vector f = Vector::Zero();
    f[state::kPz] = x[state::kVz];
    f[state::kVz] = accel;
    return f;
  }
};

TEST(SampledLoop, TouchdownOfAHeldFallIsTheClosedFormTime) {
  HeldFall system;
  State x0 = State::Zero();
  x0[state::kPz] = 2.0;
  SimulationOptions o;
  o.step = 1.0 / 600.0;
  const auto r = simulate(system, 0.0, x0, o);
  ASSERT_EQ(r.stop_reason, StopReason::kTouchdown);
  EXPECT_NEAR(r.stop_time, std::sqrt(2.0 * 2.0 / 9.81), 1e-12);
  EXPECT_NEAR(r.final_state[state::kVz], -std::sqrt(2.0 * 9.81 * 2.0), 1e-11);
  EXPECT_EQ(r.final_state[state::kPz], 0.0);
}

TEST(SampledLoop, ObserverSeesTheStartEveryStepAndTheTouchdownState) {
  HeldFall system;
  State x0 = State::Zero();
  x0[state::kPz] = 0.5;
  SimulationOptions o;
  o.step = 0.01;
  int seen = 0;
  double last_t = -1.0;
  const auto r = simulate(system, 0.0, x0, o, [&](double t, const State&) {
    EXPECT_GT(t, last_t);
    last_t = t;
    ++seen;
  });
  ASSERT_EQ(r.stop_reason, StopReason::kTouchdown);
  // The start, steps - 1 step ends above ground, and the touchdown state.
  EXPECT_EQ(seen, r.steps + 1);
  EXPECT_EQ(last_t, r.stop_time);
}

}  // namespace
}  // namespace unthrottled
