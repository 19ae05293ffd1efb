// In-flight guidance of the spatial lander: the planar guidance (in_flight_guidance.h) for
// the spatial model and a constant thrust, a sample-and-hold element of the spatial
// dispersed loop (campaign/spatial_dispersed_loop.h) run at each control sample with the
// measurement the law sees:
//  - every step, the estimator (spatial_thrust_estimator.h) takes the measurement and the
//    command held over the previous step;
//  - at start_time + i / rate_hz (replan_schedule.h), unless a re-plan is still pending or
//    re-planning has ended (below min_altitude, within min_time_to_go of the pre-flight
//    touchdown), the state predicted for t_r + latency (the averaged spatial closed loop
//    with the estimated vehicle from the measurement, its velocity the estimator's) is the
//    initial state of a new plan: the pre-flight problem with the estimated thrust k T and
//    force F (the wind, a 3-vector), N = settings.segments, touchdown within touchdown_slack
//    of the pre-flight plan's, warm-started from the previous plan's iterate shifted in time
//    where the layout matches (the same N and transcription), else from its samples;
//  - where the planned touchdown vz window leaves a re-plan no solution (a thrust deficit
//    cannot be throttled up) and the touchdown criteria's speed bound is given, the re-plan
//    is solved again with the window widened as the planar motor re-plans' is
//    (widened_touchdown_window, motor_replan.h) and the touchdown free to come before the
//    horizon's lower bound, down to the pre-flight problem's tf_min (a vehicle that cannot
//    hover cannot hold its touchdown time either); once one solves so, the later re-plans
//    start so;
//  - a solved re-plan becomes the law's tracking reference (and the law's nominal thrust
//    the estimated one) at the first step start >= t_r + latency; a failed one is recorded
//    and the previous reference kept.
// With a solid motor the re-plans start after ignition, as the planar motor guidance's
// (in_flight_guidance.h): the ignition estimator (ignition_estimator.h, fed the sensed vz
// and the thrust direction's vertical component) finds when the motor lit and its thrust
// scale; from then on the thrust estimator models the motor lit there (and its burn-time
// stretch s), the first re-plan starts from the measurement the fit ran at, the later ones
// every 1 / rate_hz after it, each the rest of the burn (spatial_motor_replan.h) with the
// curve scaled by k and stretched by s, touchdown within touchdown_slack of the pre-flight
// plan's; the widened, last-resort and soft touchdown windows are the planar motor
// re-plans' (solve_motor_fallbacks, motor_replan.h), the horizon not released.
// The flight depends on the configured latency, never on the solve's wall time.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/spatial_dispersed_loop.h"
#include "unthrottled/controller/spatial_closed_loop.h"
#include "unthrottled/guidance/guidance_settings.h"
#include "unthrottled/guidance/ignition_estimator.h"
#include "unthrottled/guidance/spatial_thrust_estimator.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/spatial_plan.h"

namespace unthrottled::spatial {

/// One re-plan.
struct ReplanRecord {
  double t = 0.0;               ///< s, flight time of the measurement it started from
  double t_active = 0.0;        ///< s, t + latency: when a solved plan takes over
  PlanStatus status = PlanStatus::kFailed;
  bool applied = false;         ///< became the law's reference
  bool warm_iterate = false;    ///< started from the previous plan's shifted iterate
  bool widened = false;         ///< solved (or failed) in the widened touchdown vz window
  int iterations = 0;
  double solve_ms = 0.0;        ///< wall time of the solve (reported, never used)
  double horizon = 0.0;         ///< s, its duration from t_active to touchdown
  double touchdown_time = 0.0;  ///< s, its predicted touchdown (flight time)
  ForceEstimate estimate;       ///< what it planned with
};

/// What every guided spatial flight of a scenario shares.
struct GuidancePlan {
  GuidanceSettings settings;  ///< the planar settings; the estimator's apply per axis
  PlanProblem problem;        ///< the pre-flight problem, nominal vehicle
  PlanResult initial;         ///< its solution (times are flight times)
  /// The law's tracking of a reference: constant hover gains or TVLQR along it.
  std::function<std::shared_ptr<const Tracking>(ReferenceTrajectory)> make_tracking;
};

/// A plan as the law's reference for `vehicle` (and `motor`, lit in flight time where the
/// plan says; null without one): the plan's interpolants at its sample_times (dT held <= 0),
/// times shifted by `start_time`.
ReferenceTrajectory planned_reference(const PlannedTrajectory& plan, int samples_per_segment,
                                      const Vehicle& vehicle, std::shared_ptr<const Motor> motor,
                                      double start_time = 0.0);

/// The problem's motor lit at the plan's ignition time (shifted by `start_time`), or null
/// without a motor.
std::shared_ptr<const Motor> planned_motor(const PlanProblem& problem, const PlannedTrajectory& plan,
                                           double start_time = 0.0);

/// The pre-flight plan's tracking for the plan's vehicle.
std::shared_ptr<const Tracking> initial_tracking(const GuidancePlan& plan);

/// The problem with the estimate applied: thrust k T, external force F.
PlanProblem estimated_problem(PlanProblem problem, const ForceEstimate& estimate);

/// `law` with the nominal thrust `thrust` (N) and its dT_min for it.
Law with_thrust(Law law, double thrust);

class InFlightGuidance : public StepSupervisor {
 public:
  /// `nominal_law` the law the flight starts with (with a motor problem: its motor, lit at
  /// the commanded ignition); `step` the control step, s; `touchdown_speed_max` (m/s) the
  /// criteria's speed bound the widened window derives from (none: no widening). Throws
  /// std::invalid_argument for settings out of range, or a law and a plan that disagree on
  /// having a motor.
  InFlightGuidance(std::shared_ptr<const GuidancePlan> plan, const Law& nominal_law, double step,
                   std::optional<double> touchdown_speed_max = std::nullopt);

  void sample(double t, const State& measured, DispersedClosedLoop* loop) override;

  const std::vector<ReplanRecord>& replans() const { return replans_; }
  int failures() const;
  ForceEstimate estimate() const { return estimator_.estimate(); }
  /// Motor problems: the ignition estimator (its fit, once the motor was found lit).
  const std::optional<IgnitionEstimator>& ignition() const { return ignition_; }

 private:
  struct Pending {
    double t_active = 0.0;
    std::shared_ptr<const Tracking> tracking;
    Law law;
  };
  void replan(double t, const State& measured, const DispersedClosedLoop& loop);
  State predict(double t, const State& measured, const DispersedClosedLoop& loop,
                const Vehicle& estimated, std::shared_ptr<const Motor> motor, double t_active) const;
  /// The solve of a motor re-plan and its fallbacks; returns whether widened.
  bool solve_motor_replan(PlanProblem* problem, const GuessTrajectory& guess, PlanResult* result,
                          ReplanRecord* r);
  GuessTrajectory shifted_guess(const PlanProblem& problem, double t_active) const;

  std::shared_ptr<const GuidancePlan> plan_;
  Law nominal_law_;
  double step_ = 0.0;
  ThrustEstimator estimator_;
  std::optional<IgnitionEstimator> ignition_;  ///< motor problems only
  bool lit_ = false;                           ///< motor problems: ignition estimated
  PlanResult current_;          ///< the plan being flown, in its own time
  double current_start_ = 0.0;  ///< its flight time at t = 0
  double touchdown_time_ = 0.0; ///< s, the pre-flight plan's touchdown
  double next_replan_ = 0.0;
  bool stopped_ = false;
  std::optional<double> touchdown_speed_max_;  ///< m/s, of the widened window
  bool widened_ = false;  ///< a re-plan needed the widened window: the later ones start there
  std::optional<Pending> pending_;
  std::vector<ReplanRecord> replans_;
  Planner planner_;
};

}  // namespace unthrottled::spatial
