#include "unthrottled/controller/discrete_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace unthrottled {

int whole_steps_per_period(double rate_hz, double step) {
  const double ratio = 1.0 / (rate_hz * step);
  const double whole = std::round(ratio);
  if (!(whole >= 1.0) || std::abs(ratio - whole) > 1e-9 * whole) return 0;
  return static_cast<int>(whole);
}

SampleClock sample_clock(const DiscreteLawSettings& settings, double step) {
  SampleClock clock;
  if (!settings.discrete()) return clock;
  auto steps = [&](double rate, const char* what) {
    const int n = whole_steps_per_period(rate, step);
    if (n == 0)
      throw std::invalid_argument(std::string(what) + " period " + std::to_string(1.0 / rate) +
                                  " s is not a whole number of RK4 steps of " +
                                  std::to_string(step) + " s");
    return n;
  };
  clock.control_steps = steps(settings.rate_hz, "the control");
  const double servo_rate = settings.servo_rate_hz > 0.0 ? settings.servo_rate_hz : settings.rate_hz;
  clock.servo_steps = steps(servo_rate, "the servo update");
  return clock;
}

double quantize(double value, double quantum) {
  if (!(quantum > 0.0)) return value;
  return std::floor(value / quantum + 0.5) * quantum;
}

State quantize_state(const State& x, const State& quantum) {
  State y;
  for (int i = 0; i < kStateDim; ++i) y[i] = quantize(x[i], quantum[i]);
  return y;
}

double servo_angle(const DiscreteLawSettings& settings, double delta_max, double delta) {
  return std::clamp(quantize(delta, settings.servo_step), -delta_max, delta_max);
}

LawComputer::LawComputer(OscillatoryLaw law, Reference reference,
                         std::shared_ptr<const Tracking> tracking,
                         std::shared_ptr<const IntegralAction> integral, double control_period)
    : law_(std::move(law)), reference_(std::move(reference)), tracking_(std::move(tracking)),
      integral_(std::move(integral)), period_(control_period) {}

GimbalCommand LawComputer::step(double t, const State& y) {
  Guidance g = guidance_at(law_, reference_, tracking_.get(), t);
  if (integral_) {  // the augmented design's state gains, feed-forward shifted by -K_xi xi
    g.gains = integral_->state_gains;
    g.reference.u -= integral_->integral_gains * xi_;
  }
  const GimbalCommand c = oscillatory_tvc_at_phase(law_, g.gains, oscillation_phase_sin(law_, t),
                                                   y, g.reference, law_thrust_at(law_, t));
  if (integral_) {
    const IntegratorGate gate = integrator_gate(law_, c);
    if (gate.px) xi_[0] += period_ * (reference_.x[state::kPx] - y[state::kPx]);
    if (gate.pz) xi_[1] += period_ * (reference_.x[state::kPz] - y[state::kPz]);
  }
  return c;
}

}  // namespace unthrottled
