#include "unthrottled/controller/spatial_closed_loop.h"

#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {

Guidance guidance_at(const Law& law, const Reference& reference, const Tracking* tracking, double t) {
  if (!tracking) return Guidance{reference, law.gains};
  return Guidance{reference_at(tracking->reference, t), gains_at(tracking->gains, t)};
}

namespace {

template <class Loop>
Command command(const Loop& loop, double t, const Phase& phase, const State& body) {
  if (!loop.tracking)  // the regulation path, kept free of interpolation
    return oscillatory_tvc_at_phase(loop.law, loop.law.gains, phase, body, loop.reference,
                                    law_thrust_at(loop.law, t));
  const Guidance g = guidance_at(loop.law, loop.reference, loop.tracking.get(), t);
  return oscillatory_tvc_at_phase(loop.law, g.gains, phase, body, g.reference, law_thrust_at(loop.law, t));
}

Input averaged_input(const AveragedClosedLoop& loop, double t, const State& x) {
  const Guidance g = guidance_at(loop.law, loop.reference, loop.tracking.get(), t);
  return averaged_command(loop.law, g.gains, t, x, g.reference);
}

ControlSample sample_of(const Command& c) {
  return {c.delta, c.delta_bar, c.thrust_increment, c.amplitude, c.roll_torque};
}

}  // namespace

// --- full ---------------------------------------------------------------------------------

// The motor's vehicle only where there is one: the constant-thrust loops keep `plant`.
State FullClosedLoop::derivative_under(double t, const Command& c, const State& x) const {
  if (plant_motor) return full_dynamics<double>(x, c.delta, c.roll_torque, plant_at(t));
  return full_dynamics<double>(x, c.delta, c.roll_torque, plant);
}

ControlSample FullClosedLoop::sample_under(const Command& c, const State&) const { return sample_of(c); }

State FullClosedLoop::derivative_at_phase(double t, const Phase& phase, const State& x) const {
  return derivative_under(t, command(*this, t, phase, x), x);
}

State FullClosedLoop::derivative(double t, const State& x) const {
  return derivative_at_phase(t, oscillation_phase(law, t), x);
}

ControlSample FullClosedLoop::sample(double t, const State& x) const {
  return sample_of(command(*this, t, oscillation_phase(law, t), x));
}

// --- averaged -----------------------------------------------------------------------------

State AveragedClosedLoop::derivative_under(double t, const Input& u, const State& x) const {
  if (plant_motor) return averaged_dynamics<double>(x, u, plant_at(t));
  return averaged_dynamics<double>(x, u, plant);
}

ControlSample AveragedClosedLoop::sample_under(double t, const Input& u) const {
  const double amplitude = oscillation_amplitude(u[input::kThrustIncrement],
                                                 law_thrust_at(law, t).thrust, law.factor_model());
  const Gimbal mean(u[input::kDeltaBar1], u[input::kDeltaBar2]);
  return {mean, mean, u[input::kThrustIncrement], amplitude, u[input::kRollTorque]};
}

State AveragedClosedLoop::derivative(double t, const State& x) const {
  return derivative_under(t, averaged_input(*this, t, x), x);
}

ControlSample AveragedClosedLoop::sample(double t, const State& x) const {
  return sample_under(t, averaged_input(*this, t, x));
}

// --- actuator -----------------------------------------------------------------------------

ActuatorClosedLoop::Vector ActuatorClosedLoop::derivative_under(double t, const Command& c,
                                                                const Vector& x) const {
  const State body = x.head<kStateDim>();
  const Gimbal applied(x[state::kDelta1Act], x[state::kDelta2Act]);
  Vector dx;
  dx.head<kStateDim>() = plant_motor ? full_dynamics<double>(body, applied, c.roll_torque, plant_at(t))
                                     : full_dynamics<double>(body, applied, c.roll_torque, plant);
  for (int i = 0; i < kGimbalDim; ++i) {
    dx[state::kDelta1Act + i] = x[state::kDelta1ActRate + i];
    dx[state::kDelta1ActRate + i] = actuator_acceleration(
        actuator, c.delta[i], x[state::kDelta1Act + i], x[state::kDelta1ActRate + i]);
  }
  return dx;
}

ControlSample ActuatorClosedLoop::sample_under(const Command& c, const Vector& x) const {
  ControlSample s = sample_of(c);
  s.delta = Gimbal(x[state::kDelta1Act], x[state::kDelta2Act]);  // the applied angles
  return s;
}

ActuatorClosedLoop::Vector ActuatorClosedLoop::derivative_at_phase(double t, const Phase& phase,
                                                                   const Vector& x) const {
  return derivative_under(t, command(*this, t, phase, x.head<kStateDim>()), x);
}

ActuatorClosedLoop::Vector ActuatorClosedLoop::derivative(double t, const Vector& x) const {
  return derivative_at_phase(t, oscillation_phase(law, t), x);
}

ControlSample ActuatorClosedLoop::sample(double t, const Vector& x) const {
  return sample_under(command(*this, t, oscillation_phase(law, t), x.head<kStateDim>()), x);
}

}  // namespace unthrottled::spatial
