#include "unthrottled/guidance/spatial_guidance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "unthrottled/guidance/motor_replan.h"
#include "unthrottled/guidance/replan_schedule.h"
#include "unthrottled/guidance/spatial_motor_replan.h"
#include "unthrottled/planner/spatial_transcription.h"
#include "unthrottled/sim/simulate.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled::spatial {
namespace {

SolverOptions replan_solver_options() {
  SolverOptions options;
  options.mumps_fallback = false;  // a failed re-plan keeps the previous reference anyway
  return options;
}

// The widened touchdown vz window (motor_replan.h) of a vehicle that cannot hover: it cannot
// hold the touchdown time either, so the horizon's lower bound is released down to the
// pre-flight problem's tf_min (docs/results.md, guided spatial landings).
PlannerSettings widened_replan(PlannerSettings ps, double speed_max, double tf_min) {
  ps = widened_touchdown_window(ps, speed_max);
  ps.tf_min = std::min(ps.tf_min, tf_min);
  return ps;
}

int points_of(const PlannerSettings& s) {
  return s.transcription == TranscriptionMethod::kHermiteSimpson ? 2 * s.segments + 1 : s.segments + 1;
}

}  // namespace

ReferenceTrajectory planned_reference(const PlannedTrajectory& p, int samples_per_segment,
                                      const Vehicle& vehicle, std::shared_ptr<const Motor> motor,
                                      double start_time) {
  std::vector<double> t = p.sample_times(samples_per_segment);
  std::vector<State> x;
  std::vector<Input> u;
  for (double& tau : t) {
    Input ui = motor ? p.input_at(tau, motor->thrust(start_time + tau)) : p.input_at(tau);
    ui[input::kThrustIncrement] = std::min(ui[input::kThrustIncrement], 0.0);
    x.push_back(spatial_state_of(p.plan_state_at(tau)));
    u.push_back(ui);
    tau += start_time;
  }
  return make_reference_trajectory(std::move(t), std::move(x), std::move(u), vehicle, std::move(motor));
}

std::shared_ptr<const Motor> planned_motor(const PlanProblem& problem, const PlannedTrajectory& plan,
                                           double start_time) {
  if (!problem.motor) return nullptr;
  return std::make_shared<const Motor>(problem.motor->with_ignition_time(start_time + plan.ignition_time));
}

std::shared_ptr<const Tracking> initial_tracking(const GuidancePlan& plan) {
  return plan.make_tracking(planned_reference(plan.initial.trajectory, plan.problem.settings.samples_per_segment,
                                              plan.problem.vehicle, planned_motor(plan.problem, plan.initial.trajectory)));
}

PlanProblem estimated_problem(PlanProblem problem, const ForceEstimate& estimate) {
  problem.vehicle.thrust *= estimate.thrust_scale;
  problem.vehicle.force = estimate.force;
  return problem;
}

Law with_thrust(Law law, double thrust) {
  law.vehicle.thrust = thrust;
  law.thrust_increment_min =
      law.thrust_modulation ? thrust_increment_min(thrust, law.vehicle.delta_max, law.factor_model()) : 0.0;
  return law;
}

InFlightGuidance::InFlightGuidance(std::shared_ptr<const GuidancePlan> plan, const Law& nominal_law,
                                   double step, std::optional<double> touchdown_speed_max)
    : plan_(std::move(plan)),
      nominal_law_(nominal_law),
      step_(step),
      estimator_(plan_->settings.estimator, nominal_law),
      touchdown_speed_max_(touchdown_speed_max),
      planner_(replan_solver_options()) {
  const GuidanceSettings& s = plan_->settings;
  if (static_cast<bool>(nominal_law.motor) != plan_->problem.motor.has_value())
    throw std::invalid_argument("spatial guidance: the plan and the law disagree on the motor");
  if (nominal_law.motor) {
    unthrottled::Vehicle loaded;  // the ignition fit needs the loaded mass and gravity
    loaded.mass = nominal_law.vehicle.mass;
    loaded.inertia = nominal_law.vehicle.inertia[1];
    loaded.gravity = nominal_law.vehicle.gravity;
    ignition_.emplace(*nominal_law.motor, loaded, s.ignition);
  }
  if (!(s.rate_hz > 0.0) || !(s.latency >= 0.0) || s.segments < 1 || !(step > 0.0))
    throw std::invalid_argument("guidance: rate_hz > 0, latency >= 0, segments >= 1 required");
  current_ = plan_->initial;
  touchdown_time_ = plan_->initial.trajectory.tf;
  next_replan_ = s.start_time;
}

int InFlightGuidance::failures() const {
  return static_cast<int>(std::count_if(replans_.begin(), replans_.end(), [](const ReplanRecord& r) {
    return r.status != PlanStatus::kSolved;
  }));
}

void InFlightGuidance::sample(double t, const State& measured, DispersedClosedLoop* loop) {
  estimator_.measure(t, measured);
  if (ignition_ && !lit_) {
    ignition_->measure(t, measured[state::kVz]);
    if (ignition_->fitted()) {
      // As the planar guidance: the filter restarts here with the motor lit where it was
      // found, and the landing is re-planned from this measurement at once.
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
    if (replanning_ends(s, measured[state::kPz], touchdown_time_, t))
      stopped_ = true;
    else
      replan(t, measured, *loop);
    next_replan_ = next_replan_time(next_replan_, t, s.rate_hz);
  }
  // The command the flight holds over this step (the loop computes the same one next).
  HeldCommand held;
  loop->command(t, measured, &held);
  estimator_.command(step_, held);
  if (ignition_ && !lit_)
    ignition_->record_step(step_, thrust_direction(nominal_law_, t, measured, 0.5 * step_, held)[2]);
}

State InFlightGuidance::predict(double t, const State& measured, const DispersedClosedLoop& loop,
                                const Vehicle& estimated, std::shared_ptr<const Motor> motor,
                                double t_active) const {
  State x = measured;
  if (estimator_.started()) x.segment<3>(state::kVx) = estimator_.velocity();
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

GuessTrajectory InFlightGuidance::shifted_guess(const PlanProblem& problem, double t_active) const {
  const PlannedTrajectory& prev = current_.trajectory;
  const double duration = problem.settings.tf_guess;
  const int points = points_of(problem.settings);
  GuessTrajectory g;
  for (int j = 0; j < points; ++j) {
    const double tau = duration * j / (points - 1.0);
    const double prev_tau = std::clamp(t_active + tau - current_start_, 0.0, prev.tf);
    g.t.push_back(tau);
    g.x.push_back(j == 0 ? problem.initial_state : prev.state_at(prev_tau));
    g.u.push_back(prev.input_at(prev_tau));
  }
  const bool motor = problem.motor.has_value();
  if (motor) g.ignition_time = 0.0;  // a motor re-plan starts lit
  const int n = Transcription::kStride * points + (motor ? 2 : 1);
  if (current_.z.size() != n || prev.segments != problem.settings.segments ||
      prev.transcription != problem.settings.transcription)
    return g;  // another layout: the transcription interpolates the samples
  // The previous plan's own states and input polynomials, its roll moved by whole turns
  // to continue the initial state's (the transcription takes that roll within pi of 0).
  const PlanState start = plan_state_of(problem.initial_state);
  const double prev_start_roll = prev.plan_state_at(std::clamp(t_active - current_start_, 0.0, prev.tf))[plan_state::kRoll];
  const double turns = std::round((start[plan_state::kRoll] - prev_start_roll) / (2.0 * std::numbers::pi));
  const double dmax = problem.vehicle.delta_max;
  g.z.resize(n);
  for (int j = 0; j < points; ++j) {
    const double prev_tau = std::clamp(t_active + duration * j / (points - 1.0) - current_start_, 0.0, prev.tf);
    PlanState x = j == 0 ? start : prev.plan_state_at(prev_tau);
    if (j > 0) x[plan_state::kRoll] += turns * 2.0 * std::numbers::pi;
    const Eigen::Vector3d u = prev.input_polynomial_at(prev_tau);
    double* b = g.z.data() + Transcription::kStride * j;
    Eigen::Map<PlanState>{b} = x;
    b[Transcription::kDeltaBar1] = std::clamp(u[0], -dmax, dmax);
    b[Transcription::kDeltaBar2] = std::clamp(u[1], -dmax, dmax);
    b[Transcription::kAmplitudeSquared] = std::clamp(u[2], 0.0, dmax * dmax);
  }
  g.z[Transcription::kStride * points] = duration;
  if (motor) g.z[n - 1] = 0.0;  // the ignition time
  g.z_lower = current_.z_lower;
  g.z_upper = current_.z_upper;
  g.lambda = current_.lambda;
  return g;
}

bool InFlightGuidance::solve_motor_replan(PlanProblem* problem, const GuessTrajectory& guess, PlanResult* result,
                                          ReplanRecord* r) {
  PlannerSettings& ps = problem->settings;
  const bool can_widen = touchdown_speed_max_.has_value();
  if (can_widen && widened_) ps = widened_touchdown_window(ps, *touchdown_speed_max_);
  *result = planner_.solve(*problem, guess);
  r->iterations = result->iterations;
  r->solve_ms = result->solve_time_ms;
  if (!can_widen) return false;
  MotorReplanFallbacks f;
  f.speed_max = *touchdown_speed_max_;
  f.plan_vz_min = plan_->problem.settings.touchdown_vz_min;
  f.on_pre_flight_plan = std::none_of(replans_.begin(), replans_.end(), [](const ReplanRecord& p) {
    return p.status == PlanStatus::kSolved;
  });
  return solve_motor_fallbacks(problem, result, [&] { return planner_.solve(*problem, guess); }, f, &widened_,
                               &r->iterations, &r->solve_ms);
}

void InFlightGuidance::replan(double t, const State& measured, const DispersedClosedLoop& loop) {
  const GuidanceSettings& s = plan_->settings;
  ReplanRecord r;
  r.t = t;
  r.t_active = t + s.latency;
  r.estimate = s.estimate ? estimator_.estimate() : ForceEstimate{};
  // With a motor: the rest of the burn, the motor lit where it was found.
  std::shared_ptr<const Motor> motor;
  PlanProblem problem;
  Vehicle reference_vehicle;
  if (ignition_) {
    const double ignition_time = ignition_->ignition_time();
    motor = estimated_motor(*plan_->problem.motor, r.estimate, ignition_time);
    if (r.t_active - ignition_time >= motor->burn_time()) {
      stopped_ = true;
      return;
    }
    problem = remaining_motor_problem(plan_->problem, r.estimate, ignition_time, r.t_active);
    reference_vehicle = plan_->problem.vehicle;
    reference_vehicle.force = r.estimate.force;
  } else {
    problem = estimated_problem(plan_->problem, r.estimate);
    reference_vehicle = problem.vehicle;
  }
  problem.initial_state = predict(t, measured, loop, reference_vehicle, motor, r.t_active);
  if (problem.initial_state[state::kPz] < 0.0) {  // below the ground by the time it would take over
    stopped_ = true;
    return;
  }
  PlannerSettings& ps = problem.settings;
  ps.segments = s.segments;
  ps.max_iterations = s.max_iterations;
  ps.tolerance = s.tolerance;
  const ReplanHorizon h =
      replan_horizon(s, step_, touchdown_time_, r.t_active, current_start_ + current_.trajectory.tf);
  ps.tf_min = h.tf_min;
  ps.tf_max = h.tf_max;
  ps.tf_guess = h.tf_guess;
  const GuessTrajectory guess = shifted_guess(problem, r.t_active);
  r.warm_iterate = guess.z.size() > 0;
  PlanResult result;
  if (motor) {
    r.widened = solve_motor_replan(&problem, guess, &result, &r);
  } else {
    const double tf_min = plan_->problem.settings.tf_min;
    if (widened_) ps = widened_replan(ps, *touchdown_speed_max_, tf_min);
    result = planner_.solve(problem, guess);
    r.iterations = result.iterations;
    r.solve_ms = result.solve_time_ms;
    if (result.status != PlanStatus::kSolved && touchdown_speed_max_ && !widened_) {
      ps = widened_replan(ps, *touchdown_speed_max_, tf_min);
      result = planner_.solve(problem, guess);
      widened_ = result.status == PlanStatus::kSolved;
      r.iterations += result.iterations;
      r.solve_ms += result.solve_time_ms;
    }
    r.widened = ps.touchdown_vz_min != plan_->problem.settings.touchdown_vz_min;
  }
  r.status = result.status;
  r.horizon = result.trajectory.tf;
  r.touchdown_time = r.t_active + result.trajectory.tf;
  replans_.push_back(r);
  if (result.status != PlanStatus::kSolved) return;
  Pending p;
  p.t_active = r.t_active;
  p.tracking = plan_->make_tracking(
      planned_reference(result.trajectory, problem.settings.samples_per_segment, reference_vehicle, motor, r.t_active));
  if (motor) {
    p.law = loop.law;
    p.law.motor = motor;  // T(t) of the estimated motor
  } else {
    p.law = with_thrust(loop.law, problem.vehicle.thrust);
  }
  pending_ = std::move(p);
  current_ = std::move(result);
  current_start_ = r.t_active;
}

}  // namespace unthrottled::spatial
