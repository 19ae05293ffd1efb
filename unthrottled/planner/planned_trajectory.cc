// PlannedTrajectory's interpolants (plan_problem.h): the transcription's own polynomials on
// the powered phase, and the ballistic coast before ignition.
#include <algorithm>
#include <cmath>

#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/plan_problem.h"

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

Input PlannedTrajectory::input_at(double time) const {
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

}  // namespace unthrottled
