// The spatial plan: its solve on the planner's one solve path, its interpolants and guesses.
#include "unthrottled/planner/spatial_plan.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "unthrottled/planner/nlp_instance_detail.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/solvers_detail.h"
#include "unthrottled/planner/spatial_compressed.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/planner/spatial_transcription.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled {

spatial::PlanResult Planner::solve(const spatial::PlanProblem& problem,
                                   const spatial::GuessTrajectory& guess) {
  // The compressed Hermite-Simpson form where asked for; kAuto is the separated one.
  const bool compressed = problem.settings.transcription == TranscriptionMethod::kHermiteSimpson &&
                          problem.settings.hermite_simpson_form == HermiteSimpsonForm::kCompressed;
  std::unique_ptr<CollocationNlp> owned;
  const spatial::Transcription* separated = nullptr;
  if (compressed) {
    auto form = std::make_unique<spatial::CompressedTranscription>(problem, nullptr, guess);
    separated = &form->separated();
    owned = std::move(form);
  } else {
    auto form = std::make_unique<spatial::Transcription>(problem, guess);
    separated = form.get();
    owned = std::move(form);
  }
  const spatial::Transcription& transcription = *separated;  // the plan layout's
  GuessTrajectory raw;  // the solvers see only the raw iterate; the samples are the transcription's
  raw.z = guess.z;
  raw.z_lower = guess.z_lower;
  raw.z_upper = guess.z_upper;
  raw.lambda = guess.lambda;
  const planner_detail::NlpInstance instance(std::move(owned), raw);
  PlanResult planar = solve_instance(instance, problem.settings);
  spatial::PlanResult result;
  static_cast<PlanSummary&>(result) = std::move(static_cast<PlanSummary&>(planar));
  result.z = std::move(planar.z);
  result.z_lower = std::move(planar.z_lower);
  result.z_upper = std::move(planar.z_upper);
  result.lambda = std::move(planar.lambda);
  if (result.z.size() == transcription.variables())
    result.trajectory = transcription.spatial_trajectory(result.z.data());
  return result;
}

spatial::PlanResult solve_plan(const spatial::PlanProblem& problem, const spatial::GuessTrajectory& guess,
                               const SolverOptions& options) {
  return Planner(options).solve(problem, guess);
}

}  // namespace unthrottled

namespace unthrottled::spatial {
namespace {

// Segment index k and fraction s in [0, 1] of flight time t (from ignition with a motor).
void locate(const PlannedTrajectory& p, double t, int* k, double* s) {
  const double h = p.powered_duration() / p.segments;
  const double tau = t - p.ignition_time;
  *k = std::clamp(static_cast<int>(std::floor(tau / h)), 0, p.segments - 1);
  *s = std::clamp((tau - *k * h) / h, 0.0, 1.0);
}

}  // namespace

std::vector<double> PlannedTrajectory::sample_times(int samples_per_segment) const {
  const int rows = segments * samples_per_segment;
  std::vector<double> t;
  if (ignition_time == 0.0) {
    for (int i = 0; i <= rows; ++i) t.push_back(i == rows ? tf : tf * i / static_cast<double>(rows));
    return t;
  }
  const int coast_rows = static_cast<int>(std::ceil(ignition_time / (powered_duration() / rows)));
  for (int i = 0; i < coast_rows; ++i) t.push_back(ignition_time * i / coast_rows);
  for (int i = 0; i <= rows; ++i) t.push_back(i == rows ? tf : ignition_time + powered_duration() * i / rows);
  return t;
}

double PlannedTrajectory::thrust_at(double time) const {
  if (!motor || point_thrust.size() < 2) return thrust;
  if (time < ignition_time) return 0.0;
  const double position = std::clamp((time - ignition_time) / powered_duration(), 0.0, 1.0) * (point_thrust.size() - 1.0);
  const std::size_t k = std::min(static_cast<std::size_t>(position), point_thrust.size() - 2);
  const double f = position - k;
  return (1.0 - f) * point_thrust[k] + f * point_thrust[k + 1];
}

PlanState PlannedTrajectory::plan_state_at(double time) const {
  if (time < ignition_time) {  // the coast that ends in the first point
    const double dt = time - ignition_time;
    const State x = coast_state(spatial_state_of(plan_x.front()), dt, coast_acceleration);
    return plan_state_of(x, plan_x.front()[plan_state::kRoll] + dt * plan_x.front()[plan_state::kWz]);
  }
  int k;
  double s;
  locate(*this, time, &k, &s);
  const double h = powered_duration() / segments;
  const std::vector<PlanState>& x = plan_x;
  const std::vector<PlanState>& xdot = plan_xdot;
  if (transcription == TranscriptionMethod::kHermiteSimpson) {
    const int a = 2 * k, b = a + 2;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * x[a] + (s3 - 2 * s2 + s) * h * xdot[a] + (-2 * s3 + 3 * s2) * x[b] +
           (s3 - s2) * h * xdot[b];
  }
  const double tau = s * h;
  return x[k] + tau * xdot[k] + tau * tau / (2.0 * h) * (xdot[k + 1] - xdot[k]);
}

State PlannedTrajectory::state_at(double time) const { return spatial_state_of(plan_state_at(time)); }

Eigen::Vector3d PlannedTrajectory::input_polynomial_at(double time) const {
  int k;
  double s;
  locate(*this, time, &k, &s);
  auto at = [&](int j) {
    return Eigen::Vector3d(u[j][input::kDeltaBar1], u[j][input::kDeltaBar2], amplitude[j] * amplitude[j]);
  };
  if (transcription == TranscriptionMethod::kHermiteSimpson) {
    const int a = 2 * k;
    return 2.0 * (s - 0.5) * (s - 1.0) * at(a) - 4.0 * s * (s - 1.0) * at(a + 1) + 2.0 * s * (s - 0.5) * at(a + 2);
  }
  return (1.0 - s) * at(k) + s * at(k + 1);
}

Input PlannedTrajectory::input_at(double time) const { return input_at(time, thrust_at(time)); }

Input PlannedTrajectory::input_at(double time, double nominal_thrust) const {
  if (time < ignition_time) return Input::Zero();
  const Eigen::Vector3d v = input_polynomial_at(time);
  // The mean first (it steers), the amplitude within what is left of the limit.
  Gimbal mean(v[0], v[1]);
  if (mean.norm() > delta_max) mean *= delta_max / mean.norm();
  const double amplitude = std::clamp(std::sqrt(std::max(v[2], 0.0)), 0.0, std::max(0.0, delta_max - mean.norm()));
  return Input(mean[0], mean[1], nominal_thrust * (thrust_factor(amplitude, thrust_factor_model) - 1.0), 0.0);
}

PlanState plan_state_of(const State& x, double roll_near) {
  const Error r = reduced_coordinates(x);
  PlanState p;
  p.segment<6>(plan_state::kPx) = x.segment<6>(state::kPx);
  p[plan_state::kSx] = r[error::kTiltX];
  p[plan_state::kSy] = r[error::kTiltY];
  const double two_pi = 2.0 * std::numbers::pi;
  p[plan_state::kRoll] = r[error::kRoll] + two_pi * std::round((roll_near - r[error::kRoll]) / two_pi);
  p.segment<3>(plan_state::kWx) = x.segment<3>(state::kWx);
  return p;
}

State spatial_state_of(const PlanState& p) {
  State x;
  x.segment<6>(state::kPx) = p.segment<6>(plan_state::kPx);
  x.segment<4>(state::kQw) = attitude_quaternion(p.segment<2>(plan_state::kSx), p[plan_state::kRoll]);
  x.segment<3>(state::kWx) = p.segment<3>(plan_state::kWx);
  return x;
}

PlanProblem in_plane_problem(const unthrottled::PlanProblem& planar, double roll_inertia) {
  PlanProblem p;
  p.vehicle = axisymmetric(planar.vehicle, roll_inertia);
  p.motor = planar.motor;
  p.thrust_factor_model = planar.thrust_factor_model;
  p.nu_hz = planar.nu_hz;
  p.initial_state = from_planar(planar.initial_state);
  p.settings = planar.settings;
  return p;
}

GuessTrajectory warm_start_guess(const PlanResult& previous) {
  GuessTrajectory g;
  g.t = previous.trajectory.t;
  g.ignition_time = previous.trajectory.ignition_time;
  g.x = previous.trajectory.x;
  g.u = previous.trajectory.u;
  g.z = previous.z;
  g.z_lower = previous.z_lower;
  g.z_upper = previous.z_upper;
  g.lambda = previous.lambda;
  return g;
}

GuessTrajectory straight_line_guess(const PlanProblem& problem) {
  if (problem.motor) return ignition_guess(problem);
  const PlannerSettings& s = problem.settings;
  const double duration = s.tf_guess > 0.0 ? s.tf_guess : 0.5 * (s.tf_min + s.tf_max);
  const Eigen::Vector3d start = problem.initial_state.segment<3>(state::kPx);
  const Eigen::Vector3d target(s.target_px, problem.settings.target_py, 0.0);
  const Eigen::Vector3d velocity = (target - start) / duration;
  GuessTrajectory g;
  constexpr int kSamples = 11;
  for (int i = 0; i < kSamples; ++i) {
    const double f = i / (kSamples - 1.0);
    State x = problem.initial_state;
    x.segment<3>(state::kPx) = start + f * (target - start);
    x.segment<3>(state::kVx) = velocity;
    x.segment<3>(state::kWx).setZero();
    g.t.push_back(f * duration);
    g.x.push_back(x);
    g.u.push_back(hover_input(problem.vehicle));
  }
  return g;
}

}  // namespace unthrottled::spatial
