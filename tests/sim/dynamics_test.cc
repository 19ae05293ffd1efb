// Dynamics: analytic Jacobians of the full and averaged models and of the three closed
// loops against central finite differences, the hover equilibrium, and RK4's order.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/simulate.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::numerical_jacobian;
using testing::relative_error;

// Central differences with h = 1e-6 on O(1..100) smooth functions: truncation h^2 f''' ~ 1e-10,
// rounding eps |f| / h ~ 1e-10 relative. Measured at most 4.8e-11 (full), 4.5e-11
// (averaged), 7.3e-11 (closed loops); bound 3e-10.
constexpr double kJacobianTolerance = 3e-10;

std::vector<State> sample_states() {
  std::vector<State> xs;
  xs.push_back(State::Zero());
  xs.push_back((State() << -2, 2, 0.3, -0.4, 0.2, -1.5).finished());
  xs.push_back((State() << 1.5, 0.3, -1.0, 0.5, -0.35, 2.0).finished());
  return xs;
}

TEST(Dynamics, FullJacobianMatchesFiniteDifferences) {
  const Vehicle v = paper_vehicle();
  for (const State& x : sample_states()) {
    for (double delta : {0.0, 0.3, -0.45}) {
      StateMatrix a;
      State b;
      full_dynamics_jacobian(x, delta, v, &a, &b);
      Eigen::VectorXd z(7);
      z << x, delta;
      const auto fd = numerical_jacobian(
          [&](const Eigen::VectorXd& z) {
            return Eigen::VectorXd(full_dynamics<double>(z.head<6>(), z[6], v));
          },
          z);
      Eigen::MatrixXd analytic(6, 7);
      analytic << a, b;
      EXPECT_LT(relative_error(analytic, fd), kJacobianTolerance);
    }
  }
}

TEST(Dynamics, AveragedJacobianMatchesFiniteDifferences) {
  const Vehicle v = paper_vehicle();
  for (const State& x : sample_states()) {
    for (const Input& u : {Input(0.0, -0.883), Input(0.2, -1.9), Input(-0.4, -0.1)}) {
      StateMatrix a;
      InputMatrix b;
      averaged_dynamics_jacobian(x, u, v, &a, &b);
      Eigen::VectorXd z(8);
      z << x, u;
      const auto fd = numerical_jacobian(
          [&](const Eigen::VectorXd& z) {
            return Eigen::VectorXd(averaged_dynamics<double>(z.head<6>(), z.tail<2>(), v));
          },
          z);
      Eigen::MatrixXd analytic(6, 8);
      analytic << a, b;
      EXPECT_LT(relative_error(analytic, fd), kJacobianTolerance);
    }
  }
}

TEST(Dynamics, HoverIsAnEquilibriumOfTheAveragedModel) {
  const Vehicle v = paper_vehicle();
  EXPECT_LT(averaged_dynamics<double>(State::Zero(), hover_input(v), v).norm(), 1e-14);
}

OscillatoryLaw paper_law() {
  const Vehicle v = paper_vehicle();
  return make_oscillatory_law(
      v, gain_matrix(hover_lqr(v, (State() << 1, 1, 1, 100, 1, 0.1).finished(), Input(10, 1))),
      3.0, ThrustFactorModel::kPaper);
}

template <class System>
void expect_closed_loop_jacobian(const System& system, const typename System::Vector& x,
                                 double t) {
  const auto fd = numerical_jacobian(
      [&](const Eigen::VectorXd& z) {
        return Eigen::VectorXd(system.derivative(t, typename System::Vector(z)));
      },
      Eigen::VectorXd(x));
  EXPECT_LT(relative_error(system.jacobian(t, x), fd), kJacobianTolerance);
}

TEST(Dynamics, ClosedLoopJacobiansMatchFiniteDifferences) {
  // States near hover so neither saturation is active (where the law is smooth).
  const Vehicle v = paper_vehicle();
  const OscillatoryLaw law = paper_law();
  const Reference ref = hover_reference(v, (State() << 0, 1, 0, 0, 0, 0).finished());
  const State x = (State() << 0.05, 0.97, -0.02, 0.03, 0.01, -0.05).finished();
  for (double t : {0.01, 0.1, 0.27}) {
    expect_closed_loop_jacobian(FullClosedLoop{{v, law, ref}, {}}, x, t);
    expect_closed_loop_jacobian(AveragedClosedLoop{v, law, ref}, x, t);
    ActuatorClosedLoop::Vector xa;
    xa << x, 0.1, 1.5;
    expect_closed_loop_jacobian(ActuatorClosedLoop{{v, law, ref}, {}, Actuator{}}, xa, t);
  }
}

struct Cubic {
  // x' = 4 t^3 + 3 t^2 has the quartic solution t^4 + t^3, which RK4 integrates exactly.
  static constexpr int kDim = 1;
  using Vector = Eigen::Matrix<double, 1, 1>;
  Vector derivative(double t, const Vector&) const { return Vector(4 * t * t * t + 3 * t * t); }
};

TEST(Rk4, IntegratesAQuarticExactlyInOneStep) {
  const double t0 = 0.3, h = 0.7, t1 = t0 + h;
  const auto x1 = rk4_step(Cubic{}, t0, Cubic::Vector(t0 * t0 * t0 * t0 + t0 * t0 * t0), h);
  EXPECT_NEAR(x1[0], t1 * t1 * t1 * t1 + t1 * t1 * t1, 1e-14);
}

// Final state after `duration` s with step h.
template <class System>
State integrate(const System& system, const State& x0, double duration, double h) {
  SimulationOptions o;
  o.step = h;
  o.t_max = duration;
  o.stop_at_touchdown = false;
  o.keep_trajectory = false;
  return simulate(system, 0.0, x0, o).final_state;
}

TEST(Rk4, FourthOrderConvergenceOnTheFullClosedLoop) {
  // The hover scenario's transient (no saturation is reached, so the vector field is smooth):
  // the error ratio when h halves is 2^4 = 16 (measured 16.50 and 16.25, the excess over 16
  // being the next term of the error expansion); bound 16 +/- 2.
  const Vehicle v = paper_vehicle();
  const FullClosedLoop system{{v, paper_law(),
                               hover_reference(v, (State() << 0, 1, 0, 0, 0, 0).finished())},
                              {}};
  const State x0 = (State() << 0.2, 0.8, 0, 0, 0, 0).finished();
  const double period = 1.0 / 3.0, duration = 6 * period;
  const State reference = integrate(system, x0, duration, period / 3200);
  const double e1 = (integrate(system, x0, duration, period / 50) - reference).norm();
  const double e2 = (integrate(system, x0, duration, period / 100) - reference).norm();
  const double e3 = (integrate(system, x0, duration, period / 200) - reference).norm();
  std::printf("RK4 errors %.3e %.3e %.3e, ratios %.2f %.2f\n", e1, e2, e3, e1 / e2, e2 / e3);
  EXPECT_NEAR(e1 / e2, 16.0, 2.0) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 2.0) << e2 << " " << e3;
}

}  // namespace
}  // namespace unthrottled

namespace unthrottled {
namespace {

struct BlowUp {
  // x' = x^2 from x(0) = 1 reaches infinity at t = 1: RK4 overflows shortly after.
  static constexpr int kDim = 6;
  using Vector = Eigen::Matrix<double, 6, 1>;
  Vector derivative(double, const Vector& x) const { return x.cwiseProduct(x) * 1e3; }
};

TEST(Simulate, StopsAsDivergedAtTheLastFiniteState) {
  SimulationOptions o;
  o.step = 0.01;
  o.t_max = 10.0;
  const auto r = simulate(BlowUp{}, 0.0, BlowUp::Vector::Constant(1.0), o);
  EXPECT_EQ(r.stop_reason, StopReason::kDiverged);
  EXPECT_STREQ(to_string(r.stop_reason), "diverged");
  EXPECT_TRUE(r.final_state.allFinite());
  for (const auto& x : r.x) EXPECT_TRUE(x.allFinite());
  EXPECT_LT(r.stop_time, 1.0);
}

}  // namespace
}  // namespace unthrottled
