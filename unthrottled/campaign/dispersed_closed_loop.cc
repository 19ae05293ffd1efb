#include "unthrottled/campaign/dispersed_closed_loop.h"

#include <algorithm>
#include <cmath>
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

DispersedClosedLoop::Vector DispersedClosedLoop::derivative(double sin_phase, const Vector& x,
                                                            const HeldCommand& c,
                                                            const Vehicle& plant_now) const {
  const double limit = law.vehicle.delta_max;
  const double delta_cmd = std::clamp(c.amplitude * sin_phase + c.delta_bar, -limit, limit);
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
  dx[state::kVx] += wind_force[0] / plant_now.mass;
  dx[state::kVz] += wind_force[1] / plant_now.mass;
  return dx;
}

DispersedClosedLoop::Vector DispersedClosedLoop::step(double t, const Vector& x, double h,
                                                      const HeldCommand& c) const {
  const double s0 = oscillation_phase_sin(law, t);
  const double s_mid = oscillation_phase_sin(law, t + 0.5 * h);
  const double s_end = oscillation_phase_sin(law, t + h);
  if (!plant_motor) {
    const Vector k1 = derivative(s0, x, c, plant);
    return rk4_combine(
        x, h, k1, [&](const Vector& y) { return derivative(s_mid, y, c, plant); },
        [&](const Vector& y) { return derivative(s_end, y, c, plant); });
  }
  const Vehicle v0 = plant_at(t), v_mid = plant_at(t + 0.5 * h), v_end = plant_at(t + h);
  const Vector k1 = derivative(s0, x, c, v0);
  return rk4_combine(
      x, h, k1, [&](const Vector& y) { return derivative(s_mid, y, c, v_mid); },
      [&](const Vector& y) { return derivative(s_end, y, c, v_end); });
}

DispersedFlight fly_dispersed(const DispersedClosedLoop& nominal_loop, const State& x0,
                              const SimulationOptions& options, const State& noise,
                              int delay_steps, RunRandom* random, StepSupervisor* supervisor,
                              std::vector<DispersedSample>* trace) {
  using Vector = DispersedClosedLoop::Vector;
  // The supervisor edits its own copy; without one the loop is used as given.
  std::optional<DispersedClosedLoop> supervised;
  if (supervisor) supervised.emplace(nominal_loop);
  const DispersedClosedLoop& loop = supervised ? *supervised : nominal_loop;
  auto command = [&](double t, const State& measured) {
    if (supervisor) supervisor->sample(t, measured, &*supervised);
    return loop.command(t, measured);
  };
  DispersedFlight out;
  const double h = options.step;
  const long n_max = static_cast<long>(std::ceil(options.t_max / h - 1e-9));
  const int delay = std::max(0, delay_steps);
  std::vector<State> history(static_cast<std::size_t>(delay) + 1, x0);  // ring of body states
  auto measure = [&](long k, const State& body) {
    history[static_cast<std::size_t>(k % (delay + 1))] = body;
    const long source = std::max(0L, k - delay);
    State y = history[static_cast<std::size_t>(source % (delay + 1))];
    for (int i = 0; i < kStateDim; ++i)
      if (noise[i] > 0.0) y[i] += noise[i] * random->normal();
    return y;
  };

  Vector x;
  x.head<kStateDim>() = x0;
  x[state::kDeltaAct] = 0.0;
  x[state::kDeltaActRate] = 0.0;
  HeldCommand c = command(0.0, measure(0, x0));
  if (loop.actuator) {
    const double limit = loop.law.vehicle.delta_max;
    x[state::kDeltaAct] = std::clamp(
        c.amplitude * oscillation_phase_sin(loop.law, 0.0) + c.delta_bar, -limit, limit);
  }
  double t = 0.0;
  out.max_tilt = std::abs(x0[state::kTheta]);
  for (long k = 0; k < n_max; ++k) {
    if (k > 0) c = command(t, measure(k, x.head<kStateDim>()));
    if (trace) trace->push_back({t, x.head<kStateDim>(), c});
    const double step = std::min(h, options.t_max - t);
    const Vector x_next = loop.step(t, x, step, c);
    const double t_next = (k + 1 == n_max) ? options.t_max : (k + 1) * h;
    ++out.steps;
    if (!x_next.allFinite()) {
      out.stop_reason = StopReason::kDiverged;
      break;
    }
    if (options.stop_at_touchdown && x[state::kPz] > 0.0 && x_next[state::kPz] <= 0.0) {
      // Root of the step's cubic Hermite interpolant of pz, by bisection-safeguarded
      // secant iterations; end derivatives under the same held command.
      const Vector f0 = loop.derivative(oscillation_phase_sin(loop.law, t), x, c, loop.plant_at(t));
      const Vector f1 = loop.derivative(oscillation_phase_sin(loop.law, t_next), x_next, c,
                                        loop.plant_at(t_next));
      double lo = 0.0, hi = 1.0;
      double s = x[state::kPz] / (x[state::kPz] - x_next[state::kPz]);
      for (int i = 0; i < 60 && hi - lo > 1e-13; ++i) {
        const double value = detail::hermite(x, f0, x_next, f1, step, s)[state::kPz];
        if (value > 0.0) lo = s; else hi = s;
        s = 0.5 * (lo + hi);
      }
      t += s * step;
      x = detail::hermite(x, f0, x_next, f1, step, s);
      x[state::kPz] = 0.0;
      out.max_tilt = std::max(out.max_tilt, std::abs(x[state::kTheta]));
      out.stop_reason = StopReason::kTouchdown;
      if (trace) trace->push_back({t, x.head<kStateDim>(), c});
      break;
    }
    t = t_next;
    x = x_next;
    out.max_tilt = std::max(out.max_tilt, std::abs(x[state::kTheta]));
  }
  out.stop_time = t;
  out.final_state = x.head<kStateDim>();
  return out;
}

}  // namespace unthrottled
