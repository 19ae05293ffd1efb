// The solid motor on the spatial lander against independent answers: the planar motor
// flights (the spatial model in the x-z plane, every plant model, the law with the motor's
// nominal T(t)), the rocket equation of a vertical burn with mass depletion (its burnout
// mass the loaded mass less the propellant), and the law's amplitude and saturation from
// T(t) by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "motor_test_support.h"
#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/propulsion.h"

namespace unthrottled::spatial {
namespace {

using testing::g_like;
using testing::g_like_lander;
using testing::scientific;

// solid_landing.yaml's start raised to 80 m (falling at 10 m/s, 2 m to the side), the motor
// lit at 0.9 s, regulated to a 0.3 m/s descent onto the origin: 7 s in the air cover the
// coast, the burn and the fall after burnout.
unthrottled::FlightSetup planar_motor_setup(PlantModel model, const std::shared_ptr<const Motor>& motor) {
  const unthrottled::Vehicle v = g_like_lander();
  unthrottled::FlightSetup s;
  s.model = model;
  s.plant = v;
  s.plant_motor = motor;
  s.law = make_oscillatory_law(v, unthrottled::gain_matrix(unthrottled::hover_lqr(v, testing::planar_q(), testing::planar_r())),
                               8.0, ThrustFactorModel::kPaper);
  s.law.motor = motor;
  unthrottled::State setpoint = unthrottled::State::Zero();
  setpoint[unthrottled::state::kVz] = -0.3;
  s.reference = unthrottled::hover_reference(v, setpoint);
  s.actuator = Actuator{};
  s.initial_state << -2.0, 80.0, 1.0, -10.0, 0.0, 0.0;
  s.options.step = 1.0 / 1600.0;
  s.options.t_max = 7.0;
  return s;
}

// The same in 3-D: the planar gains in their spatial layout, the motor's inertia scaling on
// Jx, Jy and Jz.
FlightSetup spatial_motor_setup(const unthrottled::FlightSetup& p) {
  const Vehicle v = axisymmetric(p.plant, testing::kRollInertia);
  FlightSetup s;
  s.model = p.model;
  s.plant = v;
  s.plant_motor = p.plant_motor;
  s.law = make_law(v, gains_from_planar(p.law.gains), 8.0, ThrustFactorModel::kPaper, Oscillation::kInnerAxis);
  s.law.motor = p.law.motor;
  s.reference = hover_reference(v, Eigen::Vector3d::Zero());
  s.reference.r[error::kVx + 2] = p.reference.x[unthrottled::state::kVz];
  s.actuator = p.actuator;
  s.initial_state = from_planar(p.initial_state);
  s.options = p.options;
  return s;
}

// Started in the x-z plane with the planar gains and the same motor (truth and the law's
// nominal T(t)), the spatial model flies the planar motor flight through the coast, the
// burn and past burnout in every model; the bound is the constant-thrust embedding's
// (SpatialLaw.PlanarEmbedding*, measured 1.1e-10 there; here measured full 6.9e-15,
// averaged 6.9e-15, actuator 3.7e-14).
TEST(SpatialMotor, PlanarEmbeddingReproducesThePlanarMotorFlightInEveryModel) {
  const auto motor = std::make_shared<const Motor>(g_like(), 0.9);
  for (PlantModel model : {PlantModel::kFull, PlantModel::kAveraged, PlantModel::kActuator}) {
    const unthrottled::FlightSetup p = planar_motor_setup(model, motor);
    const unthrottled::FlightRecord planar = unthrottled::fly(p);
    const FlightRecord spatial = fly(spatial_motor_setup(p));
    ASSERT_EQ(planar.x.size(), spatial.x.size()) << to_string(model);
    ASSERT_EQ(planar.stop_reason, spatial.stop_reason) << to_string(model);
    ASSERT_GT(planar.t.back(), motor->burnout_time()) << to_string(model) << ": the flight ends before burnout";
    double worst = 0.0;
    for (std::size_t k = 0; k < planar.x.size(); ++k) {
      worst = std::max(worst, (to_planar(spatial.x[k]) - planar.x[k]).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(spatial.control[k].delta[1] - planar.control[k].delta));
      worst = std::max(worst, std::abs(spatial.control[k].amplitude - planar.control[k].amplitude));
      worst = std::max(worst, std::abs(spatial.control[k].thrust_increment - planar.control[k].thrust_increment) /
                                  std::max(1.0, motor->thrust(planar.t[k])));
    }
    RecordProperty(std::string(to_string(model)) + "_max_difference", scientific(worst));
    EXPECT_LT(worst, 1e-9) << to_string(model);
  }
}

// Vertical flight, gimbal at 0 (zero gains, a plain law): with dm = -(m_prop / I) T dt the
// thrust acceleration integrates to (I / m_prop) ln(m0 / m(t)), so
// vz(t) = vz0 - g t + (I / m_prop) ln(m0 / m(t)), and from burnout on m = m0 - m_prop.
// With h = 1e-3 s every knot (ignition 0.5 s + knot times) falls on a step: RK4 is exact to
// O(h^4) on each smooth piece (measured 8.6e-13 m/s in both models, bound 2e-12 m/s as the
// planar MotorClosedLoop test's; a wrong depletion is off by ~0.1 m/s).
TEST(SpatialMotor, VerticalBurnFollowsTheRocketEquationAndEndsAtTheLoadedMassLessThePropellant) {
  const double t_ign = 0.5;
  const auto motor = std::make_shared<const Motor>(g_like(), t_ign);
  const Vehicle loaded = axisymmetric(g_like_lander(), testing::kRollInertia);
  const double m0 = loaded.mass, m_prop = g_like().propellant_mass;
  const double exhaust = motor->total_impulse() / m_prop;  // m/s
  // After burnout the vehicle is the closed form's: m0 - m_prop, each J_i scaled by m / m0.
  const Vehicle empty = vehicle_at(*motor, loaded, motor->burnout_time() + 0.5);
  EXPECT_NEAR(empty.mass, m0 - m_prop, 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(empty.inertia[i], loaded.inertia[i] * (m0 - m_prop) / m0, 1e-17) << i;
  EXPECT_EQ(empty.thrust, 0.0);
  for (PlantModel model : {PlantModel::kFull, PlantModel::kAveraged}) {
    FlightSetup s;
    s.model = model;
    s.plant = loaded;
    s.plant_motor = motor;
    s.law = make_law(loaded, GainMatrix::Zero(), 8.0, ThrustFactorModel::kPaper, Oscillation::kInnerAxis);
    s.law.motor = motor;
    s.law.thrust_modulation = false;
    s.initial_state = upright_at_rest(Eigen::Vector3d(0.0, 0.0, 100.0));
    s.initial_state[state::kVz] = -10.0;
    s.options.step = 1e-3;
    s.options.t_max = 6.5;
    s.options.stop_at_touchdown = false;
    const FlightRecord r = fly(s);
    double worst = 0.0;
    for (std::size_t i = 0; i < r.t.size(); i += 50) {
      const double m = r.t[i] >= motor->burnout_time() ? m0 - m_prop
                                                         : m0 - m_prop * motor->impulse(r.t[i]) / motor->total_impulse();
      const double vz = -10.0 - 9.81 * r.t[i] + exhaust * std::log(m0 / m);
      worst = std::max(worst, std::abs(r.x[i][state::kVz] - vz));
      EXPECT_NEAR(r.x[i].segment<2>(state::kVx).norm(), 0.0, 1e-12);
    }
    ASSERT_GT(r.t.back(), motor->burnout_time());
    RecordProperty(std::string(to_string(model)) + "_vz_error", scientific(worst));
    EXPECT_LT(worst, 2e-12) << to_string(model);
  }
}

// The law's amplitude inverts the paper factor at the motor's T(t), A = acos(1 + 2 dT / T),
// its saturation is dT_min = T (cos delta_max - 1) / 2 at T(t), and before ignition and
// after burnout (T = 0) it commands dT = 0, A = 0 while still commanding the mean angle.
TEST(SpatialMotor, LawAmplitudeAndSaturationUseTheNominalThrustAtTime) {
  const auto motor = std::make_shared<const Motor>(g_like(), 1.0);
  const Vehicle v = axisymmetric(g_like_lander(), testing::kRollInertia);
  Law law = make_law(v, GainMatrix::Zero(), 8.0, ThrustFactorModel::kPaper, Oscillation::kInnerAxis);
  law.motor = motor;
  const State x = upright_at_rest(Eigen::Vector3d::Zero());
  Reference ref;
  for (double t : {1.5, 2.5, 3.3}) {
    const double T = motor->thrust(t);
    ref.u = Input(0.0, 0.05, -1.0, 0.0);
    Command c = oscillatory_tvc_at_phase(law, law.gains, Phase{}, x, ref, law_thrust_at(law, t));
    EXPECT_NEAR(c.amplitude, std::acos(1.0 - 2.0 / T), 1e-12) << t;
    EXPECT_NEAR(averaged_law(law, law.gains, t, x, ref).amplitude, std::acos(1.0 - 2.0 / T), 1e-12) << t;
    ref.u = Input(0.0, 0.0, -100.0, 0.0);
    c = oscillatory_tvc_at_phase(law, law.gains, Phase{}, x, ref, law_thrust_at(law, t));
    EXPECT_NEAR(c.thrust_increment, T * (std::cos(v.delta_max) - 1.0) / 2.0, 1e-12) << t;
    EXPECT_TRUE(c.thrust_increment_saturated) << t;
  }
  for (double t : {0.5, motor->burnout_time() + 0.1}) {
    ref.u = Input(0.0, 0.05, -1.0, 0.0);
    const Command c = oscillatory_tvc_at_phase(law, law.gains, Phase{}, x, ref, law_thrust_at(law, t));
    EXPECT_EQ(c.amplitude, 0.0) << t;
    EXPECT_EQ(c.thrust_increment, 0.0) << t;
    EXPECT_EQ(c.delta_bar[1], 0.05) << t;
    const Input u = averaged_command(law, law.gains, t, x, ref);
    EXPECT_EQ(u[input::kThrustIncrement], 0.0) << t;
  }
}

}  // namespace
}  // namespace unthrottled::spatial
