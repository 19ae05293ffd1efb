// The solid motor through the closed loops, the law and TVLQR, against
// independent answers: the rocket equation for a vertical burn with mass depletion, the
// law's amplitude and saturation computed from T(t) by hand, and the constant-thrust code
// paths for a flat motor that burns no propellant.
#include <gtest/gtest.h>

#include <cmath>

#include "motor_test_support.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/controller/tvlqr.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/propulsion.h"
#include "controller_test_support.h"

namespace unthrottled {
namespace {

using testing::g_like;
using testing::kQ;
using testing::kR;

ThrustCurve flat(double thrust, double propellant) {
  ThrustCurve c;
  c.name = "FLAT";
  c.propellant_mass = propellant;
  c.loaded_mass = propellant + 0.05;
  c.points = {{0.0, thrust}, {50.0, thrust}, {50.001, 0.0}};
  return c;
}

Vehicle loaded() {
  Vehicle v = paper_vehicle();
  v.mass = 2.4;
  v.inertia = 0.096;
  return v;
}

// Vertical flight with the gimbal at 0: zero gains, a plain law (no oscillation).
template <class Loop>
Loop vertical_loop(const std::shared_ptr<const Motor>& motor) {
  Loop loop;
  loop.plant = loaded();
  loop.plant_motor = motor;
  loop.law = make_oscillatory_law(loaded(), GainMatrix::Zero(), 8.0, ThrustFactorModel::kPaper);
  loop.law.motor = motor;
  loop.law.thrust_modulation = false;
  loop.reference.u = Input::Zero();
  return loop;
}

// Rocket equation: with dm = -(m_prop / I) T dt, the thrust acceleration integrates to
// (I / m_prop) ln(m0 / m(t)), so vz(t) = vz0 - g t + (I / m_prop) ln(m0 / m(t)).
// Tolerance: with h = 1e-3 s every knot (ignition 0.5 s + knot times) falls on a step, so
// RK4 integrates smooth T(t)/m(t) pieces with O(h^4) error: 4.1e-13 m/s measured; bound
// 2e-12 m/s (a wrong depletion is off by ~0.1 m/s).
template <class Loop>
void check_rocket_equation() {
  const double t_ign = 0.5;
  const auto motor = std::make_shared<const Motor>(g_like(), t_ign);
  const Loop loop = vertical_loop<Loop>(motor);
  SimulationOptions o;
  o.step = 1e-3;
  o.t_max = 6.0;
  o.stop_at_touchdown = false;
  State x0 = State::Zero();
  x0[state::kPz] = 100.0;
  x0[state::kVz] = -10.0;
  const auto r = simulate(loop, 0.0, x0, o);
  const double exhaust = motor->total_impulse() / g_like().propellant_mass;  // m/s
  double worst = 0.0;
  for (std::size_t i = 0; i < r.t.size(); i += 50) {
    const double m = motor->sample(loaded(), r.t[i]).mass;
    const double vz = -10.0 - 9.81 * r.t[i] + exhaust * std::log(loaded().mass / m);
    worst = std::max(worst, std::abs(r.x[i][state::kVz] - vz));
    EXPECT_NEAR(r.x[i][state::kVx], 0.0, 1e-12);
  }
  EXPECT_LT(worst, 2e-12);
}

TEST(MotorClosedLoop, FullModelFollowsTheRocketEquation) { check_rocket_equation<FullClosedLoop>(); }
TEST(MotorClosedLoop, AveragedModelFollowsTheRocketEquation) {
  check_rocket_equation<AveragedClosedLoop>();
}

TEST(MotorLaw, AmplitudeAndSaturationUseTheNominalThrustAtTime) {
  const auto motor = std::make_shared<const Motor>(g_like(), 1.0);
  OscillatoryLaw law = make_oscillatory_law(loaded(), GainMatrix::Zero(), 8.0, ThrustFactorModel::kPaper);
  law.motor = motor;
  Reference ref;
  for (double t : {1.5, 2.5, 3.3}) {
    const double T = motor->thrust(t);
    // Paper model: a(A) = (1 + cos A)/2 = 1 + dT/T  ->  A = acos(1 + 2 dT / T).
    ref.u = Input(0.0, -1.0);
    GimbalCommand c = oscillatory_tvc(law, t, State::Zero(), ref);
    EXPECT_NEAR(c.amplitude, std::acos(1.0 - 2.0 / T), 1e-12) << t;
    // Far below dT_min = T (a(delta_max) - 1) = T (cos(delta_max) - 1)/2: saturated there.
    ref.u = Input(0.0, -100.0);
    c = oscillatory_tvc(law, t, State::Zero(), ref);
    EXPECT_NEAR(c.thrust_increment, T * (std::cos(law.vehicle.delta_max) - 1.0) / 2.0, 1e-12);
    EXPECT_NEAR(c.amplitude, law.vehicle.delta_max, 1e-9);
    EXPECT_TRUE(c.thrust_increment_saturated);
  }
  // Before ignition there is no thrust to modulate: A = 0, dT = 0.
  const GimbalCommand before = oscillatory_tvc(law, 0.5, State::Zero(), ref);
  EXPECT_EQ(before.amplitude, 0.0);
  EXPECT_EQ(before.thrust_increment, 0.0);
}

TEST(MotorLaw, PlainTvcNeverOscillates) {
  OscillatoryLaw law =
      make_oscillatory_law(loaded(), gain_matrix(hover_lqr(loaded(), kQ, kR)), 8.0, ThrustFactorModel::kPaper);
  law.thrust_modulation = false;
  Reference ref;
  ref.u = Input(0.0, -3.0);
  State x = State::Zero();
  x[state::kVz] = 2.0;  // climbing: the law would lower the thrust if it could
  for (double t : {0.0, 0.01, 0.02, 0.03}) {
    const GimbalCommand c = oscillatory_tvc(law, t, x, ref);
    EXPECT_EQ(c.amplitude, 0.0);
    EXPECT_EQ(c.thrust_increment, 0.0);
  }
  law.motor = std::make_shared<const Motor>(g_like(), 0.0);
  EXPECT_EQ(oscillatory_tvc(law, 1.0, x, ref).amplitude, 0.0);
}

// A flat motor burning no propellant is the constant-thrust vehicle: same flight, same
// TVLQR, to rounding (measured: identical bits; bounds 1e-12).
TEST(MotorClosedLoop, FlatMotorWithoutDepletionEqualsConstantThrust) {
  const double T = 1.03 * loaded().weight();
  const auto motor = std::make_shared<const Motor>(flat(T, 0.0), 0.0, false);
  Vehicle constant = loaded();
  constant.thrust = T;
  const GainMatrix K = gain_matrix(hover_lqr(constant, kQ, kR));
  FlightSetup a;
  a.plant = constant;
  a.law = make_oscillatory_law(constant, K, 3.0, ThrustFactorModel::kPaper);
  a.reference = hover_reference(constant, (State() << 0, 0, 0, -0.3, 0, 0).finished());
  a.initial_state << -2, 2, 0, 0, 0, 0;
  a.options.t_max = 8.0;
  FlightSetup b = a;
  b.plant_motor = motor;
  b.law.motor = motor;
  const FlightRecord ra = fly(a), rb = fly(b);
  ASSERT_EQ(ra.t.size(), rb.t.size());
  EXPECT_LT((ra.x.back() - rb.x.back()).norm(), 1e-12);

  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  for (std::size_t i = 0; i + 1 < ra.t.size(); i += 20) {
    t.push_back(ra.t[i]);
    x.push_back(ra.x[i]);
    u.push_back(Input(ra.control[i].delta_bar, ra.control[i].thrust_increment));
  }
  const ReferenceTrajectory ref_a = make_reference_trajectory(t, x, u, constant);
  const ReferenceTrajectory ref_b = make_reference_trajectory(t, x, u, loaded(), motor);
  const StateMatrix P = hover_lqr(constant, kQ, kR).P;
  const GainSchedule ga = time_varying_lqr(ref_a, kQ, kR, P), gb = time_varying_lqr(ref_b, kQ, kR, P);
  for (std::size_t k = 0; k < ga.K.size(); ++k)
    EXPECT_LT((ga.K[k] - gb.K[k]).norm(), 1e-12 * ga.K[k].norm()) << k;
}

TEST(MotorReference, DerivativesUseTheMotorAtEachSample) {
  const auto motor = std::make_shared<const Motor>(g_like(), 0.3);
  std::vector<double> t = {0.0, 1.0, 2.0};
  std::vector<State> x(3, State::Zero());
  std::vector<Input> u(3, Input(0.01, -0.5));
  const ReferenceTrajectory r = make_reference_trajectory(t, x, u, loaded(), motor);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const State f = averaged_dynamics<double>(x[k], u[k], motor->vehicle_at(loaded(), t[k]));
    EXPECT_EQ((r.xdot[k] - f).norm(), 0.0);
  }
}

}  // namespace
}  // namespace unthrottled
