#include "unthrottled/controller/oscillatory_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "unthrottled/sim/dynamics.h"

namespace unthrottled {

Reference hover_reference(const Vehicle& v, const State& setpoint) {
  return Reference{setpoint, hover_input(v)};
}

OscillatoryLaw make_oscillatory_law(const Vehicle& vehicle, const GainMatrix& gains, double nu_hz,
                                    ThrustFactorModel model) {
  OscillatoryLaw law;
  law.vehicle = vehicle;
  law.gains = gains;
  law.omega = 2.0 * std::numbers::pi * nu_hz;
  law.thrust_factor_model = model;
  law.thrust_increment_min = thrust_increment_min(vehicle.thrust, vehicle.delta_max, model);
  return law;
}

double law_thrust_increment_min(const OscillatoryLaw& law) {
  if (!std::isnan(law.thrust_increment_min)) return law.thrust_increment_min;
  return thrust_increment_min(law.vehicle.thrust, law.vehicle.delta_max,
                              law.thrust_factor_model);
}

LawThrust law_thrust_at(const OscillatoryLaw& law, double t) {
  if (!law.motor) {
    return {law.vehicle.thrust, law.thrust_modulation ? law_thrust_increment_min(law) : 0.0};
  }
  const double thrust = law.motor->thrust(t);
  if (!law.thrust_modulation) return {thrust, 0.0};
  return {thrust, thrust_increment_min(thrust, law.vehicle.delta_max, law.thrust_factor_model)};
}

double oscillation_phase_sin(const OscillatoryLaw& law, double t) {
  const double cycles = t * (law.omega / (2.0 * std::numbers::pi));
  return std::sin((2.0 * std::numbers::pi) * (cycles - std::floor(cycles)));
}

GimbalCommand oscillatory_tvc(const OscillatoryLaw& law, double t, const State& x,
                              const Reference& ref) {
  return oscillatory_tvc_at_phase(law, law.gains, oscillation_phase_sin(law, t), x, ref,
                                  law_thrust_at(law, t));
}

State oscillatory_tvc_gradient(const OscillatoryLaw& law, const GainMatrix& K, double t,
                               const GimbalCommand& command) {
  if (command.delta_limited) return State::Zero();
  // de/dx = -I.
  State grad = -K.row(input::kDeltaBar).transpose();
  if (!command.thrust_increment_saturated) {
    const double dA = oscillation_amplitude_derivative(
        command.thrust_increment, law_thrust_at(law, t).thrust, law.thrust_factor_model);
    grad -= (dA * oscillation_phase_sin(law, t)) * K.row(input::kThrustIncrement).transpose();
  }
  return grad;
}

Input averaged_command(const OscillatoryLaw& law, const GainMatrix& K, double t, const State& x,
                       const Reference& ref) {
  const State e = ref.x - x;
  const double limit = law.vehicle.delta_max;
  Input u;
  u[input::kDeltaBar] = std::clamp(ref.u[input::kDeltaBar] + K.row(input::kDeltaBar).dot(e),
                                   -limit, limit);
  u[input::kThrustIncrement] =
      std::clamp(ref.u[input::kThrustIncrement] + K.row(input::kThrustIncrement).dot(e),
                 law_thrust_at(law, t).thrust_increment_min, 0.0);
  return u;
}

GainMatrix averaged_command_jacobian(const OscillatoryLaw& law, const GainMatrix& K, double t,
                                     const State& x, const Reference& ref) {
  const State e = ref.x - x;
  const double limit = law.vehicle.delta_max;
  GainMatrix j = -K;
  const double db = ref.u[input::kDeltaBar] + K.row(input::kDeltaBar).dot(e);
  if (db < -limit || db > limit) j.row(input::kDeltaBar).setZero();
  const double dT = ref.u[input::kThrustIncrement] + K.row(input::kThrustIncrement).dot(e);
  if (dT < law_thrust_at(law, t).thrust_increment_min || dT > 0.0)
    j.row(input::kThrustIncrement).setZero();
  return j;
}

}  // namespace unthrottled
