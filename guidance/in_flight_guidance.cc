#include "unthrottled/guidance/in_flight_guidance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <time.h>

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/guidance/planned_reference.h"
#include "unthrottled/guidance/replan_schedule.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled {
namespace {

// CPU time of the calling thread, ms: a re-plan's cost that other processes sharing the
// machine do not inflate (the wall time does).
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

SolverOptions replan_solver_options() {
  SolverOptions options;
  options.mumps_fallback = false;
  return options;
}

int points_of(const PlannerSettings& s) {
  return s.transcription == TranscriptionMethod::kHermiteSimpson ? 2 * s.segments + 1
                                                                 : s.segments + 1;
}

Vehicle estimated_vehicle(Vehicle v, const ModelEstimate& e) {
  v.thrust *= e.thrust_scale;
  v.force_x = e.force[0];
  v.force_z = e.force[1];
  return v;
}

}  // namespace

std::shared_ptr<const Tracking> initial_tracking(const GuidancePlan& plan) {
  return plan.make_tracking(planned_reference(plan.initial.trajectory,
                                              plan.problem.settings.samples_per_segment,
                                              plan.problem.vehicle, nullptr));
}

PlanProblem estimated_problem(PlanProblem problem, const ModelEstimate& estimate) {
  problem.vehicle = estimated_vehicle(problem.vehicle, estimate);
  if (problem.motor)
    problem.motor = Motor(disperse(problem.motor->curve(),
                                   {estimate.thrust_scale, estimate.burn_time_stretch, 0.0}),
                          problem.motor->ignition_time(), problem.motor->scale_inertia());
  return problem;
}

InFlightGuidance::InFlightGuidance(std::shared_ptr<const GuidancePlan> plan,
                                   const OscillatoryLaw& nominal_law, double step,
                                   std::optional<double> touchdown_speed_max)
    : plan_(std::move(plan)),
      nominal_law_(nominal_law),
      step_(step),
      estimator_(plan_->settings.estimator, nominal_law, plan_->actuator),
      touchdown_speed_max_(touchdown_speed_max),
      planner_(replan_solver_options()) {
  const GuidanceSettings& s = plan_->settings;
  if (plan_->problem.motor) {
    if (!nominal_law.motor) throw std::invalid_argument("guidance: a motor problem needs a law with its motor");
    ignition_.emplace(nominal_law, s.ignition);
  }
  if (!(s.rate_hz > 0.0) || !(s.latency >= 0.0) || s.segments < 1 || !(step > 0.0))
    throw std::invalid_argument("guidance: rate_hz > 0, latency >= 0, segments >= 1 required");
  current_ = plan_->initial;
  current_start_ = 0.0;
  touchdown_time_ = plan_->initial.trajectory.tf;
  next_replan_ = s.start_time;
}

int InFlightGuidance::failures() const {
  return static_cast<int>(std::count_if(replans_.begin(), replans_.end(), [](const ReplanRecord& r) {
    return r.status != PlanStatus::kSolved;
  }));
}

void InFlightGuidance::sample(double t, const State& measured, DispersedClosedLoop* loop) {
  last_t_ = t;
  estimator_.measure(t, measured);
  if (ignition_ && !lit_) {
    ignition_->measure(t, measured);
    if (ignition_->fitted()) {
      // The filter restarts from this measurement with the motor lit where it was found,
      // and the landing is re-planned from it at once: the pre-flight plan assumed the
      // commanded ignition and the nominal curve, and every step flown on it spends part of
      // the little thrust authority a solid motor leaves (start_time does not apply).
      lit_ = true;
      estimator_.relight(ignition_->ignition_time(), ignition_->thrust_scale());
      estimator_.measure(t, measured);
      next_replan_ = t;
    }
  }
  if (pending_ && t + kReplanTimeEps >= pending_->t_active) {
    loop->tracking = pending_->tracking;
    loop->law = pending_->law;
    pending_.reset();
    replans_.back().applied = true;
  }
  const GuidanceSettings& s = plan_->settings;
  if (!stopped_ && !pending_ && (!ignition_ || lit_) && t + kReplanTimeEps >= next_replan_) {
    if (replanning_ends(s, measured[state::kPz], touchdown_time_, t)) {
      stopped_ = true;
    } else {
      replan(t, measured, *loop);
    }
    next_replan_ = next_replan_time(next_replan_, t, s.rate_hz);
  }
  // The command the flight holds over this step (the loop computes the same one next).
  const HeldCommand c = loop->command(t, measured);
  estimator_.command(step_, c.amplitude, c.delta_bar);
  if (ignition_ && !lit_) ignition_->command(step_, c.amplitude, c.delta_bar);
}

State InFlightGuidance::predict(double t, const State& measured, const DispersedClosedLoop& loop,
                                const Vehicle& estimated, std::shared_ptr<const Motor> motor,
                                double t_active) const {
  State x = measured;
  if (estimator_.started()) x.segment<2>(state::kVx) = estimator_.velocity();
  if (t_active <= t) return x;
  AveragedClosedLoop model;
  model.plant = estimated;
  model.plant_motor = std::move(motor);
  model.law = loop.law;
  model.reference = loop.reference;
  model.tracking = loop.tracking;
  SimulationOptions o;
  o.step = step_;
  o.t_max = t_active;
  o.stop_at_touchdown = false;
  o.keep_trajectory = false;
  return simulate(model, t, x, o).final_state;
}

GuessTrajectory InFlightGuidance::shifted_guess(const PlanProblem& problem,
                                                double t_active) const {
  const PlannedTrajectory& prev = current_.trajectory;
  const double duration = problem.settings.tf_guess;
  const int points = points_of(problem.settings);
  GuessTrajectory g;
  g.ignition_time = 0.0;  // a motor re-plan starts lit
  for (int j = 0; j < points; ++j) {
    const double tau = duration * j / (points - 1.0);
    const double prev_tau = std::clamp(t_active + tau - current_start_, 0.0, prev.tf);
    g.t.push_back(tau);
    g.x.push_back(j == 0 ? problem.initial_state : prev.state_at(prev_tau));
    g.u.push_back(prev.input_at(prev_tau));
  }
  // Same layout as the previous solve: the shifted points as the raw iterate, with the
  // previous multipliers.
  const bool motor = problem.motor.has_value();
  const int n = Transcription::kStride * points + (motor ? 2 : 1);
  if (current_.z.size() == n && prev.segments == problem.settings.segments &&
      prev.transcription == problem.settings.transcription) {
    g.z.resize(n);
    for (int j = 0; j < points; ++j) {
      g.z.segment<kStateDim>(Transcription::kStride * j) = g.x[j];
      g.z.segment<kInputDim>(Transcription::kStride * j + kStateDim) = g.u[j];
    }
    g.z[Transcription::kStride * points] = duration;
    if (motor) g.z[n - 1] = 0.0;  // the ignition time
    g.z_lower = current_.z_lower;
    g.z_upper = current_.z_upper;
    g.lambda = current_.lambda;
  }
  return g;
}

void InFlightGuidance::replan(double t, const State& measured, const DispersedClosedLoop& loop) {
  const GuidanceSettings& s = plan_->settings;
  ReplanRecord r;
  r.t = t;
  r.t_active = t + s.latency;
  r.estimate = s.estimate ? estimator_.estimate(r.t_active) : ModelEstimate{};
  // With a motor: the rest of the burn, the motor lit where it was found.
  std::shared_ptr<const Motor> motor;
  Vehicle reference_vehicle;
  PlanProblem problem;
  if (ignition_) {
    const double ignition_time = ignition_->ignition_time();
    motor = estimated_motor(*plan_->problem.motor, r.estimate, ignition_time);
    if (r.t_active - ignition_time >= motor->burn_time()) {
      stopped_ = true;
      return;
    }
    problem = remaining_motor_problem(plan_->problem, r.estimate, ignition_time, r.t_active);
    reference_vehicle = plan_->problem.vehicle;
    reference_vehicle.force_x = r.estimate.force[0];
    reference_vehicle.force_z = r.estimate.force[1];
  } else {
    problem = estimated_problem(plan_->problem, r.estimate);
    reference_vehicle = problem.vehicle;
  }
  problem.initial_state = predict(t, measured, loop, reference_vehicle, motor, r.t_active);
  if (problem.initial_state[state::kPz] < 0.0) {
    // Below the ground by the time a plan would take over (a latency longer than the
    // flight's last moments): nothing left to re-plan.
    stopped_ = true;
    return;
  }
  PlannerSettings& ps = problem.settings;
  ps.segments = s.segments;
  ps.max_iterations = s.max_iterations;
  ps.tolerance = s.tolerance;
  const ReplanHorizon horizon =
      replan_horizon(s, step_, touchdown_time_, r.t_active, current_start_ + current_.trajectory.tf);
  ps.tf_min = horizon.tf_min;
  ps.tf_max = horizon.tf_max;
  ps.tf_guess = horizon.tf_guess;
  const bool can_widen = motor && touchdown_speed_max_.has_value();
  if (can_widen && widened_) ps = widened_touchdown_window(ps, *touchdown_speed_max_);
  const double cpu_start = thread_cpu_ms();
  const GuessTrajectory guess = shifted_guess(problem, r.t_active);
  PlanResult result = planner_.solve(problem, guess);
  r.iterations = result.iterations;
  r.solve_ms = result.solve_time_ms;
  bool widened = false;
  if (can_widen) {
    MotorReplanFallbacks f;
    f.speed_max = *touchdown_speed_max_;
    f.plan_vz_min = plan_->problem.settings.touchdown_vz_min;
    f.on_pre_flight_plan = std::none_of(replans_.begin(), replans_.end(), [](const ReplanRecord& p) {
      return p.status == PlanStatus::kSolved;
    });
    widened = solve_motor_fallbacks(&problem, &result, [&] { return planner_.solve(problem, guess); }, f,
                                    &widened_, &r.iterations, &r.solve_ms);
  }
  r.widened = widened;
  r.status = result.status;
  r.solve_cpu_ms = thread_cpu_ms() - cpu_start;
  r.horizon = result.trajectory.tf;
  r.touchdown_time = r.t_active + result.trajectory.tf;
  replans_.push_back(r);
  if (result.status != PlanStatus::kSolved) return;
  Pending p;
  p.t_active = r.t_active;
  p.tracking = plan_->make_tracking(planned_reference(
      result.trajectory, problem.settings.samples_per_segment, reference_vehicle, motor, r.t_active));
  p.law = loop.law;
  if (motor) {
    p.law.motor = motor;  // T(t) of the estimated motor
  } else {
    p.law.vehicle.thrust = problem.vehicle.thrust;
    p.law.thrust_increment_min = std::nan("");  // dT_min of the estimated thrust
    p.law.thrust_increment_min = law_thrust_increment_min(p.law);
  }
  pending_ = std::move(p);
  current_ = result;
  current_start_ = r.t_active;
}

}  // namespace unthrottled
