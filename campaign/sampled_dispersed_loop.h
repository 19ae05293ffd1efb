// The sample-and-hold side of a dispersed flight, shared by the planar and the spatial
// campaigns: at each RK4 step start t_k the body state enters a delay line; at a control
// sample the law reads y_k = x(t_k - d) + n_k (d whole steps, n_k white noise, then the
// sensor's quantization) and its command is held over the step, while the oscillation stays
// continuous inside the RK4 stages; at a servo update (a discrete law) the servo takes its
// new angle. A supervisor (in-flight guidance) runs on its own copy of the loop before each
// command. The loop type provides what differs between the models:
//   using Vector, Body, Held, Noise, Supervisor, Sample;  static constexpr int kBodyDim;
//   Body measurement(const Body& delayed, const Noise&, RunRandom*) const;  // noise, quantization
//   void command(double t, const Body& y, Held*) const;   // the law's part of the held command
//   void servo_update(Held*) const;                        // the servo's part (discrete law)
//   Vector at_rest(const Body& x0, const Held&) const;     // the initial state, actuator at rest
//   Vector derivative(double t, const Vector&, const Held&) const;
//   Vector step(double t, const Vector&, double h, const Held&, const Vector& k1) const;
//   DiscreteLawSettings sampling;
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "unthrottled/campaign/random.h"
#include "unthrottled/controller/discrete_law.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled {

/// What one dispersed flight ends with.
template <class Body>
struct DispersedFlightOf {
  StopReason stop_reason = StopReason::kTMax;
  double stop_time = 0.0;          ///< s (touchdown time when touched down)
  Body final_state = Body::Zero();  ///< at touchdown (interpolated), t_max or divergence
  double max_tilt = 0.0;           ///< rad, the largest tilt over the flight
  long steps = 0;
};

template <class Loop>
class SampledDispersedLoop {
 public:
  using Vector = typename Loop::Vector;
  using Body = typename Loop::Body;
  using Held = typename Loop::Held;
  using Noise = typename Loop::Noise;
  using Supervisor = typename Loop::Supervisor;
  using Sample = typename Loop::Sample;
  /// The loop's altitude component, where simulate() looks for touchdown.
  static constexpr int kAltitude = detail::altitude_index<Loop>();

  /// A `supervisor` edits its own copy of `loop`; `trace` receives every step start.
  SampledDispersedLoop(const Loop& loop, const Body& x0, const Noise& noise, int delay_steps,
                       RunRandom* random, Supervisor* supervisor, std::vector<Sample>* trace,
                       const SampleClock& clock)
      : supervisor_(supervisor), trace_(trace),
        own_(supervisor ? std::optional<Loop>(loop) : std::nullopt), loop_(own_ ? *own_ : loop),
        noise_(noise), delay_(std::max(0, delay_steps)), random_(random), clock_(clock),
        history_(static_cast<std::size_t>(delay_) + 1, x0) {
    sample(0.0, x0);  // the first command also sets the actuator
  }

  const Held& held() const { return held_; }

  /// The body state and the actuator at rest at the first command's gimbal angle.
  Vector initial_state(const Body& x0) const { return loop_.at_rest(x0, held_); }

  void begin_step(double t, const Vector& x) {
    if (first_step_) {  // the command of t = 0 was taken at construction
      first_step_ = false;
      return;
    }
    sample(t, x.template head<Loop::kBodyDim>());
  }
  Vector derivative(double t, const Vector& x) const { return loop_.derivative(t, x, held_); }
  Vector rk4_step(double t, const Vector& x, double h, const Vector& k1) const {
    return loop_.step(t, x, h, held_, k1);
  }

 private:
  void sample(double t, const Body& body) {
    const std::size_t ring = history_.size();
    history_[static_cast<std::size_t>(k_) % ring] = body;
    if (clock_.control_at(k_)) {
      // y_k: what the law reads of the body state `delay_` steps ago (the first one before it exists).
      const long source = std::max(0L, k_ - delay_);
      const Body y = loop_.measurement(history_[static_cast<std::size_t>(source) % ring], noise_, random_);
      if (supervisor_) supervisor_->sample(t, y, &*own_);
      loop_.command(t, y, &held_);
    }
    if (loop_.sampling.discrete() && clock_.servo_at(k_)) loop_.servo_update(&held_);
    if (trace_) trace_->push_back({t, body, held_});
    ++k_;
  }

  Supervisor* supervisor_;
  std::vector<Sample>* trace_;
  std::optional<Loop> own_;  // the supervisor's copy
  const Loop& loop_;
  Noise noise_;
  int delay_;
  RunRandom* random_;
  SampleClock clock_;
  std::vector<Body> history_;  // ring of the last delay_ + 1 body states
  long k_ = 0;                 // steps sampled
  Held held_;
  bool first_step_ = true;
};

/// Flies `loop` from the body state x0 (actuator at rest at the first command) on the one
/// RK4 loop of sim/simulate.h, the law sampling and holding at each step start; `tilt(body)`
/// is the tilt the flight's max_tilt takes. Sensor noise `noise` is drawn from `random` at
/// every control sample; `delay_steps` >= 0 delays the measurement by whole RK4 steps. A
/// `supervisor` (may be null) runs at every control sample on a copy of `loop`; `trace`
/// (may be null) receives every step start and the touchdown state.
template <class Loop, class Tilt>
DispersedFlightOf<typename Loop::Body> fly_sampled(
    const Loop& loop, const typename Loop::Body& x0, const SimulationOptions& options,
    const typename Loop::Noise& noise, int delay_steps, RunRandom* random,
    typename Loop::Supervisor* supervisor, std::vector<typename Loop::Sample>* trace,
    const Tilt& tilt) {
  SampledDispersedLoop<Loop> sampled(loop, x0, noise, delay_steps, random, supervisor, trace,
                                     sample_clock(loop.sampling, options.step));
  SimulationOptions o = options;
  o.keep_trajectory = false;
  DispersedFlightOf<typename Loop::Body> out;
  const auto result = simulate(sampled, 0.0, sampled.initial_state(x0), o,
                               [&](double, const typename Loop::Vector& x) {
                                 out.max_tilt = std::max(out.max_tilt, tilt(x.template head<Loop::kBodyDim>()));
                               });
  out.stop_reason = result.stop_reason;
  out.stop_time = result.stop_time;
  out.final_state = result.final_state.template head<Loop::kBodyDim>();
  out.steps = result.steps;
  if (trace && result.stop_reason == StopReason::kTouchdown)
    trace->push_back({result.stop_time, out.final_state, sampled.held()});
  return out;
}

}  // namespace unthrottled
