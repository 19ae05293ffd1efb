#include "controller/closed_loop.h"

#include <cmath>

#include "sim/dynamics.h"
#include "sim/rk4.h"

namespace unthrottled {

const char* to_string(PlantModel model) {
  switch (model) {
    case PlantModel::kFull: return "full";
    case PlantModel::kAveraged: return "averaged";
    case PlantModel::kActuator: return "actuator";
  }
  return "unknown";
}

bool parse_plant_model(const std::string& word, PlantModel* model) {
  if (word == "full") *model = PlantModel::kFull;
  else if (word == "averaged") *model = PlantModel::kAveraged;
  else if (word == "actuator") *model = PlantModel::kActuator;
  else return false;
  return true;
}

// --- full ---------------------------------------------------------------------------------

FullClosedLoop::Vector FullClosedLoop::derivative_at_phase(double sin_phase,
                                                           const Vector& x) const {
  const GimbalCommand c = oscillatory_tvc_at_phase(law, sin_phase, x, reference);
  return full_dynamics<double>(x, c.delta, plant);
}

FullClosedLoop::Vector FullClosedLoop::derivative(double t, const Vector& x) const {
  return derivative_at_phase(oscillation_phase_sin(law, t), x);
}

FullClosedLoop::Vector FullClosedLoop::rk4_step(double t, const Vector& x, double h,
                                                const Vector& k1) const {
  const double s_mid = oscillation_phase_sin(law, t + 0.5 * h), s_end = oscillation_phase_sin(law, t + h);
  return rk4_combine(
      x, h, k1, [&](const Vector& y) { return derivative_at_phase(s_mid, y); },
      [&](const Vector& y) { return derivative_at_phase(s_end, y); });
}

FullClosedLoop::Matrix FullClosedLoop::jacobian(double t, const Vector& x) const {
  const GimbalCommand c = oscillatory_tvc(law, t, x, reference);
  Matrix a;
  State b;
  full_dynamics_jacobian(x, c.delta, plant, &a, &b);
  return a + b * oscillatory_tvc_gradient(law, t, x, reference, c).transpose();
}

ControlSample FullClosedLoop::sample(double t, const Vector& x) const {
  const GimbalCommand c = oscillatory_tvc(law, t, x, reference);
  return {c.delta, c.delta_bar, c.thrust_increment, c.amplitude};
}

// --- averaged -----------------------------------------------------------------------------

AveragedClosedLoop::Vector AveragedClosedLoop::derivative(double /*t*/, const Vector& x) const {
  return averaged_dynamics<double>(x, averaged_command(law, x, reference), plant);
}

AveragedClosedLoop::Matrix AveragedClosedLoop::jacobian(double /*t*/, const Vector& x) const {
  const Input u = averaged_command(law, x, reference);
  StateMatrix a;
  InputMatrix b;
  averaged_dynamics_jacobian(x, u, plant, &a, &b);
  return a + b * averaged_command_jacobian(law, x, reference);
}

ControlSample AveragedClosedLoop::sample(double /*t*/, const Vector& x) const {
  const Input u = averaged_command(law, x, reference);
  const double amplitude = oscillation_amplitude(u[input::kThrustIncrement], law.vehicle.thrust,
                                                 law.thrust_factor_model);
  return {u[input::kDeltaBar], u[input::kDeltaBar], u[input::kThrustIncrement], amplitude};
}

// --- actuator -----------------------------------------------------------------------------

ActuatorClosedLoop::Vector ActuatorClosedLoop::derivative(double t, const Vector& x) const {
  return derivative_at_phase(oscillation_phase_sin(law, t), x);
}

ActuatorClosedLoop::Vector ActuatorClosedLoop::rk4_step(double t, const Vector& x, double h,
                                                        const Vector& k1) const {
  const double s_mid = oscillation_phase_sin(law, t + 0.5 * h), s_end = oscillation_phase_sin(law, t + h);
  return rk4_combine(
      x, h, k1, [&](const Vector& y) { return derivative_at_phase(s_mid, y); },
      [&](const Vector& y) { return derivative_at_phase(s_end, y); });
}

ActuatorClosedLoop::Vector ActuatorClosedLoop::derivative_at_phase(double sin_phase,
                                                                   const Vector& x) const {
  const State body = x.head<kStateDim>();
  const GimbalCommand c = oscillatory_tvc_at_phase(law, sin_phase, body, reference);
  Vector dx;
  dx.head<kStateDim>() = full_dynamics<double>(body, x[state::kDeltaAct], plant);
  dx[state::kDeltaAct] = x[state::kDeltaActRate];
  dx[state::kDeltaActRate] =
      actuator_acceleration(actuator, c.delta, x[state::kDeltaAct], x[state::kDeltaActRate]);
  return dx;
}

ActuatorClosedLoop::Matrix ActuatorClosedLoop::jacobian(double t, const Vector& x) const {
  const State body = x.head<kStateDim>();
  const GimbalCommand c = oscillatory_tvc(law, t, body, reference);
  StateMatrix a;
  State b;
  full_dynamics_jacobian(body, x[state::kDeltaAct], plant, &a, &b);
  const double wn = actuator.natural_frequency;
  Matrix j = Matrix::Zero();
  j.topLeftCorner<kStateDim, kStateDim>() = a;
  j.block<kStateDim, 1>(0, state::kDeltaAct) = b;
  j(state::kDeltaAct, state::kDeltaActRate) = 1.0;
  j.block<1, kStateDim>(state::kDeltaActRate, 0) =
      wn * wn * oscillatory_tvc_gradient(law, t, body, reference, c).transpose();
  j(state::kDeltaActRate, state::kDeltaAct) = -wn * wn;
  j(state::kDeltaActRate, state::kDeltaActRate) = -2.0 * actuator.damping * wn;
  return j;
}

ControlSample ActuatorClosedLoop::sample(double t, const Vector& x) const {
  const GimbalCommand c = oscillatory_tvc(law, t, x.head<kStateDim>(), reference);
  return {x[state::kDeltaAct], c.delta_bar, c.thrust_increment, c.amplitude};
}

}  // namespace unthrottled
