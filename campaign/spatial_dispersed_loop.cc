#include "unthrottled/campaign/spatial_dispersed_loop.h"

#include <algorithm>
#include <cmath>

#include "unthrottled/campaign/sampled_dispersed_loop.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

void add_noise(const Eigen::Vector3d& sigma, RunRandom* random, Eigen::Vector3d* value) {
  for (int i = 0; i < 3; ++i)
    if (sigma[i] > 0.0) (*value)[i] += sigma[i] * random->normal();
}

}  // namespace

State DispersedClosedLoop::measurement(const State& delayed, const SensorNoise& noise,
                                       RunRandom* random) const {
  State y = delayed;
  Eigen::Vector3d p = y.segment<3>(state::kPx), v = y.segment<3>(state::kVx);
  Eigen::Vector3d turn = Eigen::Vector3d::Zero(), w = y.segment<3>(state::kWx);
  add_noise(noise.position, random, &p);
  add_noise(noise.velocity, random, &v);
  add_noise(noise.attitude, random, &turn);
  add_noise(noise.rate, random, &w);
  y.segment<3>(state::kPx) = p;
  y.segment<3>(state::kVx) = v;
  y.segment<3>(state::kWx) = w;
  return turned_in_body(y, turn);  // the attitude seen turned by `turn` about the body axes
}

void DispersedClosedLoop::command(double t, const State& measured, HeldCommand* held) const {
  // The mean angles, amplitude and roll torque do not depend on the phase (nor the gate).
  if (tracking) {
    const Guidance g = guidance_at(law, reference, tracking.get(), t);
    const Command c = oscillatory_tvc_at_phase(law, g.gains, Phase{}, measured, g.reference, law_thrust_at(law, t));
    held->delta_bar = c.delta_bar;
    held->amplitude = c.amplitude;
    held->roll_torque = c.roll_torque;
    return;
  }
  const Command c =
      integral ? oscillatory_tvc_at_phase(law, integral->state_gains, Phase{}, measured,
                                          shifted_reference(reference, *integral, held->integrals),
                                          law_thrust_at(law, t))
               : oscillatory_tvc_at_phase(law, law.gains, Phase{}, measured, reference,
                                          law_thrust_at(law, t));
  held->delta_bar = c.delta_bar;
  held->amplitude = c.amplitude;
  held->roll_torque = c.roll_torque;
  if (integral)
    held->integrals += control_period * integrator_rate(integrator_gate(law, c), reference, measured);
}

Gimbal DispersedClosedLoop::commanded_gimbal(const Phase& phase, const HeldCommand& held) const {
  return limit_gimbal(law.vehicle,
                      oscillating_gimbal(law.oscillation, held.delta_bar, held.amplitude, phase));
}

DispersedClosedLoop::Vector DispersedClosedLoop::at_rest(const State& x0,
                                                         const HeldCommand& held) const {
  Vector x = Vector::Zero();
  x.head<kStateDim>() = x0;
  if (actuator) x.segment<kGimbalDim>(state::kDelta1Act) = commanded_gimbal(oscillation_phase(law, 0.0), held);
  return x;
}

DispersedClosedLoop::Vector DispersedClosedLoop::derivative(double t, const Vector& x,
                                                            const HeldCommand& held) const {
  if (plant_motor) return derivative_at_phase(oscillation_phase(law, t), x, held, plant_at(t));
  return derivative_at_phase(oscillation_phase(law, t), x, held, plant);
}

DispersedClosedLoop::Vector DispersedClosedLoop::derivative_at_phase(const Phase& phase,
                                                                     const Vector& x,
                                                                     const HeldCommand& held,
                                                                     const Vehicle& truth) const {
  const Gimbal commanded = commanded_gimbal(phase, held);
  const State body = x.head<kStateDim>();
  Vector dx = Vector::Zero();
  if (!actuator) {
    dx.head<kStateDim>() = full_dynamics<double>(body, commanded, held.roll_torque, truth);
    return dx;
  }
  const Gimbal applied = x.segment<kGimbalDim>(state::kDelta1Act);
  dx.head<kStateDim>() = full_dynamics<double>(body, applied, held.roll_torque, truth);
  for (int i = 0; i < kGimbalDim; ++i) {
    dx[state::kDelta1Act + i] = x[state::kDelta1ActRate + i];
    dx[state::kDelta1ActRate + i] = actuator_acceleration(
        *actuator, commanded[i], x[state::kDelta1Act + i], x[state::kDelta1ActRate + i]);
  }
  return dx;
}

DispersedClosedLoop::Vector DispersedClosedLoop::step(double t, const Vector& x, double h,
                                                      const HeldCommand& held,
                                                      const Vector& k1) const {
  const Phase mid = oscillation_phase(law, t + 0.5 * h), end = oscillation_phase(law, t + h);
  if (!plant_motor)
    return rk4_combine(
        x, h, k1, [&](const Vector& y) { return derivative_at_phase(mid, y, held, plant); },
        [&](const Vector& y) { return derivative_at_phase(end, y, held, plant); });
  const Vehicle v_mid = plant_at(t + 0.5 * h), v_end = plant_at(t + h);
  return rk4_combine(
      x, h, k1, [&](const Vector& y) { return derivative_at_phase(mid, y, held, v_mid); },
      [&](const Vector& y) { return derivative_at_phase(end, y, held, v_end); });
}

DispersedFlight fly_dispersed(const DispersedClosedLoop& loop, const State& x0,
                              const SimulationOptions& options, const SensorNoise& noise,
                              int delay_steps, RunRandom* random, StepSupervisor* supervisor,
                              std::vector<DispersedSample>* trace) {
  return fly_sampled(loop, x0, options, noise, delay_steps, random, supervisor, trace,
                     [](const State& x) { return tilt_angle(x); });
}

}  // namespace unthrottled::spatial
