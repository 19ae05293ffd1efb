#include "unthrottled/campaign/dispersed_closed_loop.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "unthrottled/sim/dynamics.h"

namespace unthrottled {

HeldCommand DispersedClosedLoop::command(double t, const State& measured) const {
  const Guidance g = guidance_at(law, reference, tracking.get(), t);
  // At sin(w t) = 0 the law returns A and delta_sf without the oscillation.
  const GimbalCommand c = oscillatory_tvc_at_phase(law, g.gains, 0.0, measured, g.reference,
                                                   law_thrust_at(law, t));
  return HeldCommand{c.amplitude, c.delta_bar};
}

void DispersedClosedLoop::command(double t, const State& measured, HeldCommand* held) const {
  const HeldCommand c = command(t, measured);
  held->amplitude = c.amplitude;
  held->delta_bar = c.delta_bar;
  held->commanded_angle =
      gimbal_angle(law, c.amplitude, oscillation_phase_sin(law, t), c.delta_bar);
}

void DispersedClosedLoop::servo_update(HeldCommand* held) const {
  held->angle_held = true;
  held->angle = servo_angle(sampling, law.vehicle.delta_max, held->commanded_angle);
}

State DispersedClosedLoop::measurement(const State& delayed, const State& noise,
                                       RunRandom* random) const {
  State y = delayed;
  for (int i = 0; i < kStateDim; ++i)
    if (noise[i] > 0.0) y[i] += noise[i] * random->normal();
  return quantize_state(y, sampling.sensor_step);
}

DispersedClosedLoop::Vector DispersedClosedLoop::at_rest(const State& x0,
                                                         const HeldCommand& held) const {
  Vector x;
  x.head<kStateDim>() = x0;
  x[state::kDeltaAct] = 0.0;
  x[state::kDeltaActRate] = 0.0;
  if (actuator) {
    x[state::kDeltaAct] =
        held.angle_held ? held.angle
                        : gimbal_angle(law, held.amplitude, oscillation_phase_sin(law, 0.0), held.delta_bar);
  }
  return x;
}

DispersedClosedLoop::Vector DispersedClosedLoop::derivative(double t, const Vector& x,
                                                            const HeldCommand& c) const {
  return derivative_at_phase(oscillation_phase_sin(law, t), x, c, plant_at(t));
}

DispersedClosedLoop::Vector DispersedClosedLoop::derivative_at_phase(double sin_phase, const Vector& x,
                                                                     const HeldCommand& c,
                                                                     const Vehicle& plant_now) const {
  const double delta_cmd =
      c.angle_held ? c.angle : gimbal_angle(law, c.amplitude, sin_phase, c.delta_bar);
  const State body = x.head<kStateDim>();
  Vector dx;
  double delta_body;
  if (actuator) {
    delta_body = x[state::kDeltaAct] + misalignment;
    dx[state::kDeltaAct] = x[state::kDeltaActRate];
    dx[state::kDeltaActRate] = actuator_acceleration(*actuator, delta_cmd, x[state::kDeltaAct],
                                                     x[state::kDeltaActRate]);
  } else {
    delta_body = delta_cmd + misalignment;
    dx[state::kDeltaAct] = 0.0;
    dx[state::kDeltaActRate] = 0.0;
  }
  dx.head<kStateDim>() = full_dynamics<double>(body, delta_body, plant_now);
  return dx;
}

DispersedClosedLoop::Vector DispersedClosedLoop::step(double t, const Vector& x, double h,
                                                      const HeldCommand& c) const {
  return step(t, x, h, c, derivative(t, x, c));
}

DispersedClosedLoop::Vector DispersedClosedLoop::step(double t, const Vector& x, double h,
                                                      const HeldCommand& c,
                                                      const Vector& k1) const {
  const double s_mid = oscillation_phase_sin(law, t + 0.5 * h);
  const double s_end = oscillation_phase_sin(law, t + h);
  if (!plant_motor) {
    return rk4_combine(
        x, h, k1, [&](const Vector& y) { return derivative_at_phase(s_mid, y, c, plant); },
        [&](const Vector& y) { return derivative_at_phase(s_end, y, c, plant); });
  }
  const Vehicle v_mid = plant_at(t + 0.5 * h), v_end = plant_at(t + h);
  return rk4_combine(
      x, h, k1, [&](const Vector& y) { return derivative_at_phase(s_mid, y, c, v_mid); },
      [&](const Vector& y) { return derivative_at_phase(s_end, y, c, v_end); });
}

DispersedFlight fly_dispersed(const DispersedClosedLoop& loop, const State& x0,
                              const SimulationOptions& options, const State& noise,
                              int delay_steps, RunRandom* random, StepSupervisor* supervisor,
                              std::vector<DispersedSample>* trace) {
  return fly_sampled(loop, x0, options, noise, delay_steps, random, supervisor, trace,
                     [](const State& x) { return std::abs(x[state::kTheta]); });
}

}  // namespace unthrottled
