// PlannedTrajectory's interpolants (plan_problem.h): the transcription's own polynomials on
// the powered phase, and the ballistic coast before ignition.
#include <algorithm>
#include <cmath>

#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {
namespace {

// Segment index k and fraction s in [0, 1] of flight time t on the powered phase.
void locate(const PlannedTrajectory& p, double t, int* k, double* s) {
  const double h = p.powered_duration() / p.segments;
  const double tau = t - p.ignition_time;
  *k = std::clamp(static_cast<int>(std::floor(tau / h)), 0, p.segments - 1);
  *s = std::clamp((tau - *k * h) / h, 0.0, 1.0);
}

}  // namespace

State PlannedTrajectory::state_at(double time) const {
  if (time < ignition_time) return ballistic_state(x.front(), time - ignition_time, gravity);
  int k;
  double s;
  locate(*this, time, &k, &s);
  const double h = powered_duration() / segments;
  const int a = transcription == TranscriptionMethod::kHermiteSimpson ? 2 * k : k;
  const int b = transcription == TranscriptionMethod::kHermiteSimpson ? a + 2 : a + 1;
  if (transcription == TranscriptionMethod::kHermiteSimpson) {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * x[a] + (s3 - 2 * s2 + s) * h * xdot[a] +
           (-2 * s3 + 3 * s2) * x[b] + (s3 - s2) * h * xdot[b];
  }
  const double tau = s * h;
  return x[a] + tau * xdot[a] + tau * tau / (2.0 * h) * (xdot[b] - xdot[a]);
}

Input PlannedTrajectory::input_polynomial_at(double time) const {
  if (time < ignition_time) return Input::Zero();
  int k;
  double s;
  locate(*this, time, &k, &s);
  if (transcription == TranscriptionMethod::kHermiteSimpson) {
    const int a = 2 * k;
    return 2.0 * (s - 0.5) * (s - 1.0) * u[a] - 4.0 * s * (s - 1.0) * u[a + 1] +
           2.0 * s * (s - 0.5) * u[a + 2];
  }
  return (1.0 - s) * u[k] + s * u[k + 1];
}

Input PlannedTrajectory::input_at(double time) const {
  if (time < ignition_time || thrust.empty()) return input_polynomial_at(time);
  // T between the points: linear in time (constant without a motor).
  const double tau = std::clamp((time - ignition_time) / powered_duration(), 0.0, 1.0);
  const double position = tau * (static_cast<double>(thrust.size()) - 1.0);
  const std::size_t j = std::min(static_cast<std::size_t>(position), thrust.size() - 2);
  const double f = position - static_cast<double>(j);
  return input_at(time, (1.0 - f) * thrust[j] + f * thrust[j + 1]);
}

Input PlannedTrajectory::input_at(double time, double nominal_thrust) const {
  Input v = input_polynomial_at(time);
  if (time < ignition_time) return v;
  double& dT = v[input::kThrustIncrement];
  double& delta_bar = v[input::kDeltaBar];
  if (!(nominal_thrust > 0.0)) {  // nothing to modulate: dT = 0, A = 0
    dT = 0.0;
    delta_bar = std::clamp(delta_bar, -delta_max, delta_max);
    return v;
  }
  const double dT_min = thrust_increment_min(nominal_thrust, delta_max, thrust_factor_model);
  delta_bar = std::clamp(delta_bar, -delta_max, delta_max);
  dT = std::clamp(dT, dT_min, 0.0);
  // Where A(dT) + |delta_bar| > delta_max, give the gimbal mean its room and take the excess
  // from the amplitude: dT rises to the increment whose amplitude is delta_max - |delta_bar|.
  const double room = delta_max - std::abs(delta_bar);
  if (oscillation_amplitude(dT, nominal_thrust, thrust_factor_model) > room) {
    dT = std::max(dT, thrust_increment_min(nominal_thrust, room, thrust_factor_model));
    // A(dT) may still exceed the room by rounding (1e-16 rad); trim the mean by that.
    const double amplitude = oscillation_amplitude(dT, nominal_thrust, thrust_factor_model);
    if (amplitude + std::abs(delta_bar) > delta_max)
      delta_bar = std::copysign(std::max(0.0, delta_max - amplitude), delta_bar);
  }
  return v;
}

}  // namespace unthrottled
