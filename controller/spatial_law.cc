#include "unthrottled/controller/spatial_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

// The law's raw input u = u_ref + K e, and the body's roll angle (to turn the swing-frame
// deflection into the body's gimbal axes).
struct Feedback {
  Input u;
  Eigen::Vector2d roll_cos_sin;  ///< cos and sin of the body's roll
};

Feedback feedback(const GainMatrix& K, const State& x, const Reference& ref) {
  Feedback f;
  const Error r = reduced_coordinates(x, &f.roll_cos_sin);
  Error e = ref.r - r;
  e[error::kRoll] = std::remainder(e[error::kRoll], 2.0 * std::numbers::pi);
  f.u = ref.u + K * e;
  return f;
}

// The swing-frame deflection d_s in body gimbal axes: the body's x and y axes are the swing
// frame's turned by the roll psi about z_b, so d_b = R(-psi) d_s.
Gimbal to_body_axes(const Input& u, const Eigen::Vector2d& roll_cos_sin) {
  const double c = roll_cos_sin[0], s = roll_cos_sin[1];
  const double d1 = u[input::kDeltaBar1], d2 = u[input::kDeltaBar2];
  return Gimbal(c * d1 + s * d2, -s * d1 + c * d2);
}

double roll_torque_of(const Vehicle& v, double raw) {
  if (!v.roll_actuator) return 0.0;
  return std::clamp(raw, -v.roll_torque_max, v.roll_torque_max);
}

// The conical oscillation's nozzle cone about the mean must fit inside a cone gimbal limit,
// |delta_bar| + A <= delta_max: the mean deflection first (it steers), the amplitude in
// what is left, dT the one that amplitude realizes. Clipping the whole command instead
// scales the mean too and can tip the body (docs/model.md, section 10).
bool shares_the_cone(const Law& law) {
  return law.oscillation == Oscillation::kConical && law.vehicle.gimbal_limit == GimbalLimit::kCone;
}

// Returns whether the mean was scaled back onto the cone.
bool share_the_cone(const Law& law, double thrust, Gimbal* mean, double* amplitude, double* dT) {
  const double limit = law.vehicle.delta_max;
  const double norm = mean->norm();
  if (norm > limit) *mean *= limit / norm;
  const double room = limit - std::min(norm, limit);
  if (*amplitude > room) {
    *amplitude = room;
    *dT = thrust * (thrust_factor(room, law.factor_model()) - 1.0);
  }
  return norm > limit;
}

double increment_min(const Law& law, double thrust) {
  return thrust_increment_min(thrust, law.vehicle.delta_max, law.factor_model());
}

}  // namespace

Law make_law(const Vehicle& vehicle, const GainMatrix& gains, double nu_hz, ThrustFactorModel model,
             Oscillation oscillation) {
  Law law;
  law.vehicle = vehicle;
  law.gains = gains;
  law.omega = 2.0 * std::numbers::pi * nu_hz;
  law.thrust_factor_model = model;
  law.oscillation = oscillation;
  law.thrust_increment_min = increment_min(law, vehicle.thrust);
  return law;
}

Reference hover_reference(const Vehicle& v, const Eigen::Vector3d& position, double roll) {
  Reference ref;
  ref.r.segment<3>(error::kPx) = position;
  ref.r[error::kRoll] = roll;
  ref.u = hover_input(v);
  return ref;
}

Phase oscillation_phase(const Law& law, double t) {
  const double cycles = t * (law.omega / (2.0 * std::numbers::pi));
  const double angle = (2.0 * std::numbers::pi) * (cycles - std::floor(cycles));
  return Phase{std::sin(angle), std::cos(angle)};
}

LawThrust law_thrust_at(const Law& law, double t) {
  const double thrust = law.motor ? law.motor->thrust(t) : law.vehicle.thrust;
  if (!law.thrust_modulation) return {thrust, 0.0};
  if (!law.motor && !std::isnan(law.thrust_increment_min)) return {thrust, law.thrust_increment_min};
  return {thrust, increment_min(law, thrust)};
}

Command oscillatory_tvc_at_phase(const Law& law, const GainMatrix& K, const Phase& phase,
                                 const State& x, const Reference& ref, const LawThrust& thrust) {
  const Feedback f = feedback(K, x, ref);
  const ThrustCommand tc = thrust_command(f.u[input::kThrustIncrement], thrust, law.factor_model());
  Command c;
  c.thrust_increment = tc.thrust_increment;
  c.thrust_increment_saturated = tc.saturated;
  c.amplitude = tc.amplitude;
  c.delta_bar = to_body_axes(f.u, f.roll_cos_sin);
  if (shares_the_cone(law)) {
    const double commanded = c.amplitude;
    c.mean_clipped = share_the_cone(law, thrust.thrust, &c.delta_bar, &c.amplitude, &c.thrust_increment);
    c.thrust_increment_saturated = c.thrust_increment_saturated || c.amplitude != commanded;
  }
  const Gimbal raw = oscillating_gimbal(law.oscillation, c.delta_bar, c.amplitude, phase);
  c.delta = limit_gimbal(law.vehicle, raw);
  c.delta_limited = c.delta != raw;
  c.roll_torque = roll_torque_of(law.vehicle, f.u[input::kRollTorque]);
  return c;
}

Input averaged_command(const Law& law, const GainMatrix& K, double t, const State& x,
                       const Reference& ref) {
  return averaged_law(law, K, t, x, ref).u;
}

AveragedCommand averaged_law(const Law& law, const GainMatrix& K, double t, const State& x,
                             const Reference& ref) {
  const Feedback f = feedback(K, x, ref);
  AveragedCommand a;
  a.mean = to_body_axes(f.u, f.roll_cos_sin);
  Gimbal mean = limit_gimbal(law.vehicle, a.mean);
  const LawThrust thrust = law_thrust_at(law, t);
  const double raw = f.u[input::kThrustIncrement];
  double dT = std::clamp(raw, thrust.thrust_increment_min, 0.0);
  a.thrust_increment_saturated = dT != raw;
  a.amplitude = oscillation_amplitude(dT, thrust.thrust, law.factor_model());
  if (shares_the_cone(law)) {
    const double commanded = a.amplitude;
    a.mean_clipped = share_the_cone(law, thrust.thrust, &mean, &a.amplitude, &dT);
    a.mean = mean;
    a.thrust_increment_saturated = a.thrust_increment_saturated || a.amplitude != commanded;
  }
  a.u = Input(mean[0], mean[1], dT, roll_torque_of(law.vehicle, f.u[input::kRollTorque]));
  return a;
}

bool oscillation_fits(const Law& law, const Gimbal& mean, double amplitude) {
  if (shares_the_cone(law)) return true;
  const Vehicle& v = law.vehicle;
  if (law.oscillation == Oscillation::kConical)  // only the per-axis limit is left here
    return (mean.cwiseAbs().array() + amplitude <= v.delta_max).all();
  const int axis = law.oscillation == Oscillation::kInnerAxis ? 1 : 0;
  Gimbal far = mean;
  far[axis] = std::abs(mean[axis]) + amplitude;
  return limit_gimbal(v, far) == far;
}

}  // namespace unthrottled::spatial
