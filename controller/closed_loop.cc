#include "unthrottled/controller/closed_loop.h"

#include <cmath>

#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"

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

Guidance guidance_at(const OscillatoryLaw& law, const Reference& reference,
                     const Tracking* tracking, double t) {
  if (!tracking) return Guidance{reference, law.gains};
  return Guidance{reference_at(tracking->reference, t), gains_at(tracking->gains, t)};
}

namespace {

// The law's command for a loop with sin(w t) given.
template <class Loop>
GimbalCommand command(const Loop& loop, double t, double sin_phase, const State& body) {
  if (!loop.tracking && !loop.law.motor)  // the regulation path, kept free of interpolation
    return oscillatory_tvc_at_phase(loop.law, loop.law.gains, sin_phase, body, loop.reference);
  const Guidance g = guidance_at(loop.law, loop.reference, loop.tracking.get(), t);
  return oscillatory_tvc_at_phase(loop.law, g.gains, sin_phase, body, g.reference,
                                  law_thrust_at(loop.law, t));
}

}  // namespace

// --- full ---------------------------------------------------------------------------------

FullClosedLoop::Vector FullClosedLoop::derivative_at_phase(double t, double sin_phase,
                                                           const Vector& x) const {
  if (plant_motor)
    return full_dynamics<double>(x, command(*this, t, sin_phase, x).delta, plant_at(t));
  return full_dynamics<double>(x, command(*this, t, sin_phase, x).delta, plant);
}

FullClosedLoop::Vector FullClosedLoop::derivative(double t, const Vector& x) const {
  return derivative_at_phase(t, oscillation_phase_sin(law, t), x);
}

FullClosedLoop::Matrix FullClosedLoop::jacobian(double t, const Vector& x) const {
  const Guidance g = guidance_at(law, reference, tracking.get(), t);
  const GimbalCommand c = oscillatory_tvc_at_phase(law, g.gains, oscillation_phase_sin(law, t), x,
                                                   g.reference, law_thrust_at(law, t));
  Matrix a;
  State b;
  full_dynamics_jacobian(x, c.delta, plant_at(t), &a, &b);
  return a + b * oscillatory_tvc_gradient(law, g.gains, t, c).transpose();
}

ControlSample FullClosedLoop::sample(double t, const Vector& x) const {
  const GimbalCommand c = command(*this, t, oscillation_phase_sin(law, t), x);
  return {c.delta, c.delta_bar, c.thrust_increment, c.amplitude};
}

// --- averaged -----------------------------------------------------------------------------

AveragedClosedLoop::Vector AveragedClosedLoop::derivative(double t, const Vector& x) const {
  const Guidance g = guidance_at(law, reference, tracking.get(), t);
  return averaged_dynamics<double>(x, averaged_command(law, g.gains, t, x, g.reference),
                                   plant_at(t));
}

AveragedClosedLoop::Matrix AveragedClosedLoop::jacobian(double t, const Vector& x) const {
  const Guidance g = guidance_at(law, reference, tracking.get(), t);
  const Input u = averaged_command(law, g.gains, t, x, g.reference);
  StateMatrix a;
  InputMatrix b;
  averaged_dynamics_jacobian(x, u, plant_at(t), &a, &b);
  return a + b * averaged_command_jacobian(law, g.gains, t, x, g.reference);
}

ControlSample AveragedClosedLoop::sample(double t, const Vector& x) const {
  const Guidance g = guidance_at(law, reference, tracking.get(), t);
  const Input u = averaged_command(law, g.gains, t, x, g.reference);
  const double amplitude = oscillation_amplitude(
      u[input::kThrustIncrement], law_thrust_at(law, t).thrust, law.thrust_factor_model);
  return {u[input::kDeltaBar], u[input::kDeltaBar], u[input::kThrustIncrement], amplitude};
}

// --- actuator -----------------------------------------------------------------------------

ActuatorClosedLoop::Vector ActuatorClosedLoop::derivative_at_phase(double t, double sin_phase,
                                                                   const Vector& x) const {
  const State body = x.head<kStateDim>();
  const GimbalCommand c = command(*this, t, sin_phase, body);
  Vector dx;
  dx.head<kStateDim>() = plant_motor ? full_dynamics<double>(body, x[state::kDeltaAct], plant_at(t))
                                     : full_dynamics<double>(body, x[state::kDeltaAct], plant);
  dx[state::kDeltaAct] = x[state::kDeltaActRate];
  dx[state::kDeltaActRate] =
      actuator_acceleration(actuator, c.delta, x[state::kDeltaAct], x[state::kDeltaActRate]);
  return dx;
}

ActuatorClosedLoop::Vector ActuatorClosedLoop::derivative(double t, const Vector& x) const {
  return derivative_at_phase(t, oscillation_phase_sin(law, t), x);
}

ActuatorClosedLoop::Matrix ActuatorClosedLoop::jacobian(double t, const Vector& x) const {
  const State body = x.head<kStateDim>();
  const Guidance g = guidance_at(law, reference, tracking.get(), t);
  const GimbalCommand c = oscillatory_tvc_at_phase(law, g.gains, oscillation_phase_sin(law, t),
                                                   body, g.reference, law_thrust_at(law, t));
  StateMatrix a;
  State b;
  full_dynamics_jacobian(body, x[state::kDeltaAct], plant_at(t), &a, &b);
  const double wn = actuator.natural_frequency;
  Matrix j = Matrix::Zero();
  j.topLeftCorner<kStateDim, kStateDim>() = a;
  j.block<kStateDim, 1>(0, state::kDeltaAct) = b;
  j(state::kDeltaAct, state::kDeltaActRate) = 1.0;
  j.block<1, kStateDim>(state::kDeltaActRate, 0) =
      wn * wn * oscillatory_tvc_gradient(law, g.gains, t, c).transpose();
  j(state::kDeltaActRate, state::kDeltaAct) = -wn * wn;
  j(state::kDeltaActRate, state::kDeltaActRate) = -2.0 * actuator.damping * wn;
  return j;
}

ControlSample ActuatorClosedLoop::sample(double t, const Vector& x) const {
  const GimbalCommand c = command(*this, t, oscillation_phase_sin(law, t), x.head<kStateDim>());
  return {x[state::kDeltaAct], c.delta_bar, c.thrust_increment, c.amplitude};
}

}  // namespace unthrottled
