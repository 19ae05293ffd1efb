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

DispersedClosedLoop::Vector DispersedClosedLoop::derivative(double sin_phase, const Vector& x,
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
  return step(t, x, h, c, derivative(oscillation_phase_sin(law, t), x, c, plant_at(t)));
}

DispersedClosedLoop::Vector DispersedClosedLoop::step(double t, const Vector& x, double h,
                                                      const HeldCommand& c,
                                                      const Vector& k1) const {
  const double s_mid = oscillation_phase_sin(law, t + 0.5 * h);
  const double s_end = oscillation_phase_sin(law, t + h);
  if (!plant_motor) {
    return rk4_combine(
        x, h, k1, [&](const Vector& y) { return derivative(s_mid, y, c, plant); },
        [&](const Vector& y) { return derivative(s_end, y, c, plant); });
  }
  const Vehicle v_mid = plant_at(t + 0.5 * h), v_end = plant_at(t + h);
  return rk4_combine(
      x, h, k1, [&](const Vector& y) { return derivative(s_mid, y, c, v_mid); },
      [&](const Vector& y) { return derivative(s_end, y, c, v_end); });
}

namespace {

/// The dispersed loop as a sampled system for simulate(): at each step start it measures
/// (delayed, noisy) and holds the law's command over the step.
class SampledDispersedLoop {
 public:
  using Vector = DispersedClosedLoop::Vector;

  /// A `supervisor` edits its own copy of `loop`; `trace` receives every step start.
  SampledDispersedLoop(const DispersedClosedLoop& loop, const State& x0, const State& noise,
                       int delay_steps, RunRandom* random, StepSupervisor* supervisor,
                       std::vector<DispersedSample>* trace, const SampleClock& clock)
      : supervisor_(supervisor), trace_(trace),
        own_(supervisor ? std::optional<DispersedClosedLoop>(loop) : std::nullopt),
        loop_(own_ ? *own_ : loop), noise_(noise), delay_(std::max(0, delay_steps)),
        random_(random), clock_(clock), history_(static_cast<std::size_t>(delay_) + 1, x0) {
    sample(0.0, x0);  // the first command also sets the actuator
  }

  const HeldCommand& held() const { return held_; }

  /// The body state and actuator at rest at the first command's gimbal angle.
  Vector initial_state(const State& x0) const {
    Vector x;
    x.head<kStateDim>() = x0;
    x[state::kDeltaAct] = 0.0;
    x[state::kDeltaActRate] = 0.0;
    if (loop_.actuator) {
      x[state::kDeltaAct] = held_.angle_held
                                ? held_.angle
                                : gimbal_angle(loop_.law, held_.amplitude,
                                               oscillation_phase_sin(loop_.law, 0.0), held_.delta_bar);
    }
    return x;
  }

  void begin_step(double t, const Vector& x) {
    if (first_step_) {  // the command of t = 0 was taken at construction
      first_step_ = false;
      return;
    }
    sample(t, x.head<kStateDim>());
  }
  Vector derivative(double t, const Vector& x) const {
    return loop_.derivative(oscillation_phase_sin(loop_.law, t), x, held_, loop_.plant_at(t));
  }
  Vector rk4_step(double t, const Vector& x, double h, const Vector& k1) const {
    return loop_.step(t, x, h, held_, k1);
  }

 private:
  /// Step start t: the body state into the delay line; at a control sample the law's
  /// command, at a servo update (discrete law) the servo's new angle.
  void sample(double t, const State& body) {
    const std::size_t ring = history_.size();
    history_[static_cast<std::size_t>(k_) % ring] = body;
    if (clock_.control_at(k_)) command(t);
    if (loop_.sampling.discrete() && clock_.servo_at(k_)) {
      held_.angle_held = true;
      held_.angle = servo_angle(loop_.sampling, loop_.law.vehicle.delta_max, commanded_angle_);
    }
    if (trace_) trace_->push_back({t, body, held_});
    ++k_;
  }

  /// The law's command from the measurement, after the supervisor's turn.
  void command(double t) {
    const State y = quantize_state(measure(), loop_.sampling.sensor_step);
    if (supervisor_) supervisor_->sample(t, y, &*own_);
    const HeldCommand c = loop_.command(t, y);
    held_.amplitude = c.amplitude;
    held_.delta_bar = c.delta_bar;
    commanded_angle_ = gimbal_angle(loop_.law, c.amplitude, oscillation_phase_sin(loop_.law, t),
                                    c.delta_bar);
  }

  /// y_k = x(t_k - d) + n_k: the body state `delay_` steps ago (the first one before it
  /// exists) plus white noise of the configured 1-sigma per component.
  State measure() {
    const std::size_t ring = history_.size();
    const long source = std::max(0L, k_ - delay_);
    State y = history_[static_cast<std::size_t>(source) % ring];
    for (int i = 0; i < kStateDim; ++i)
      if (noise_[i] > 0.0) y[i] += noise_[i] * random_->normal();
    return y;
  }

  StepSupervisor* supervisor_;
  std::vector<DispersedSample>* trace_;
  std::optional<DispersedClosedLoop> own_;  // the supervisor's copy
  const DispersedClosedLoop& loop_;
  State noise_;
  int delay_;
  RunRandom* random_;
  SampleClock clock_;
  std::vector<State> history_;  // ring of the last delay_ + 1 body states
  long k_ = 0;                  // steps sampled
  HeldCommand held_;
  double commanded_angle_ = 0.0;  // rad, the law's last gimbal command (discrete law)
  bool first_step_ = true;
};

}  // namespace

DispersedFlight fly_dispersed(const DispersedClosedLoop& loop, const State& x0,
                              const SimulationOptions& options, const State& noise,
                              int delay_steps, RunRandom* random, StepSupervisor* supervisor,
                              std::vector<DispersedSample>* trace) {
  SampledDispersedLoop sampled(loop, x0, noise, delay_steps, random, supervisor, trace,
                               sample_clock(loop.sampling, options.step));
  SimulationOptions o = options;
  o.keep_trajectory = false;
  DispersedFlight out;
  const auto result = simulate(sampled, 0.0, sampled.initial_state(x0), o,
                               [&](double, const DispersedClosedLoop::Vector& x) {
                                 out.max_tilt = std::max(out.max_tilt, std::abs(x[state::kTheta]));
                               });
  out.stop_reason = result.stop_reason;
  out.stop_time = result.stop_time;
  out.final_state = result.final_state.head<kStateDim>();
  out.steps = result.steps;
  if (trace && result.stop_reason == StopReason::kTouchdown)
    trace->push_back({result.stop_time, out.final_state, sampled.held()});
  return out;
}

}  // namespace unthrottled
