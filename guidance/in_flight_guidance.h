// In-flight guidance: re-planning the rest of the landing from the flown state, with the
// thrust and external force estimated on the way. A sample-and-hold element of the
// dispersed closed loop (campaign/dispersed_closed_loop.h), run at each control step start
// with the measurement the law sees:
//  - every step, the estimator (guidance/thrust_estimator.h) takes the measurement and the
//    command held over the previous step;
//  - at start_time + i / rate_hz, unless a re-plan is still pending or the vehicle is below
//    min_altitude or min_time_to_go before touchdown, the state predicted for t_r + latency
//    (the averaged closed loop with the estimated vehicle, from the measurement) is the
//    initial state of a new plan (re-planning stops where that state is below the ground):
//    same constraints and objective, the estimated thrust and force, N = settings.segments,
//    touchdown within touchdown_slack of the pre-flight plan's (a shrinking horizon),
//    warm-started from the previous plan shifted in time;
//  - a solved re-plan becomes the law's reference (and the law's nominal thrust the
//    estimated one) at the first step start >= t_r + latency; a failed one is recorded and
//    the previous reference kept.
// With a solid motor the re-plans start after ignition: an ignition estimator
// (guidance/ignition_estimator.h) finds when the motor lit and its thrust scale from the
// first instants of the burn; from then on the thrust estimator models the motor lit there,
// the first re-plan starts from the measurement the fit ran at (start_time does not apply),
// the later ones every 1 / rate_hz after it, and each re-plan is the rest of the burn
// (guidance/motor_replan.h): the curve scaled by the estimated k and stretched in time by
// the estimated burn-time stretch s (thrust_estimator.h), cut at the re-plan's
// start, touchdown within touchdown_slack of the pre-flight plan's as above. Where the
// plan's touchdown vz window leaves such a re-plan no solution (a weak motor cannot be
// throttled up) and the touchdown criteria's speed bound is given, the re-plan is solved
// again with the window widened as the oracle's truth plan is (widened_touchdown_window,
// motor_replan.h); once one solves so, the later re-plans start in the widened window. A
// re-plan solved in the widened window is solved once more in a soft one (vz >= -0.7 x the
// speed bound), which is flown where it solves. While no re-plan of the flight has solved
// (the reference is still the pre-flight plan's, made for the commanded ignition), one that
// the widened window leaves no solution either is solved once more with vz >= -0.98 x the
// speed bound and more iterations, and flown where it solves (solve_motor_fallbacks,
// motor_replan.h: the one copy the spatial motor guidance shares).
// Everything depends on the configured latency, never on the measured solve time (which is
// only reported).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/dispersed_closed_loop.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/guidance/guidance_settings.h"
#include "unthrottled/guidance/ignition_estimator.h"
#include "unthrottled/guidance/thrust_estimator.h"
#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/planner/planner.h"

namespace unthrottled {

/// One re-plan, as replans.csv lists it.
struct ReplanRecord {
  double t = 0.0;               ///< s, flight time of the measurement it started from
  double t_active = 0.0;        ///< s, t + latency: when a solved plan takes over
  PlanStatus status = PlanStatus::kFailed;
  bool applied = false;         ///< became the law's reference (solved, before touchdown)
  int iterations = 0;
  double solve_ms = 0.0;        ///< wall time of the solve (reported, never used)
  double solve_cpu_ms = 0.0;    ///< CPU time of the solving thread (reported, never used)
  double horizon = 0.0;         ///< s, the re-plan's duration from t_active to touchdown
  double touchdown_time = 0.0;  ///< s, its predicted touchdown (flight time)
  ModelEstimate estimate;       ///< what it planned with
  bool widened = false;         ///< solved (or failed) with the widened touchdown vz window
};

/// What every guided flight of a scenario shares.
struct GuidancePlan {
  GuidanceSettings settings;
  PlanProblem problem;   ///< the pre-flight problem, nominal vehicle
  PlanResult initial;    ///< its solution (times are flight times)
  /// The nominal gimbal actuator the estimator models (empty: the gimbal follows the
  /// command); set where the flown gimbal is behind one.
  std::optional<Actuator> actuator;
  /// The law's tracking of a reference: constant hover gains or TVLQR along it.
  std::function<std::shared_ptr<const Tracking>(ReferenceTrajectory)> make_tracking;
};

/// The pre-flight plan's tracking reference for `plan`'s vehicle (constant thrust).
std::shared_ptr<const Tracking> initial_tracking(const GuidancePlan& plan);

/// The problem with the estimate applied: the vehicle's thrust scaled by k and the force
/// on it (a motor's T(t) scaled by k and stretched by s).
PlanProblem estimated_problem(PlanProblem problem, const ModelEstimate& estimate);

class InFlightGuidance : public StepSupervisor {
 public:
  /// `nominal_law` is the law the flight starts with (with a motor problem: its motor, lit
  /// at the commanded ignition); `step` the control step, s; `touchdown_speed_max` (m/s) the
  /// criteria's speed bound the widened window of a motor re-plan derives from (none: no
  /// widening). Throws std::invalid_argument for settings out of range or a motor problem
  /// whose law has no motor.
  InFlightGuidance(std::shared_ptr<const GuidancePlan> plan, const OscillatoryLaw& nominal_law,
                   double step, std::optional<double> touchdown_speed_max = std::nullopt);

  void sample(double t, const State& measured, DispersedClosedLoop* loop) override;

  const std::vector<ReplanRecord>& replans() const { return replans_; }
  int failures() const;
  /// The estimate at the last sample.
  ModelEstimate estimate() const { return estimator_.estimate(last_t_); }
  /// Motor problems: the ignition estimator (its fit, once the motor was found lit).
  const std::optional<IgnitionEstimator>& ignition() const { return ignition_; }

 private:
  struct Pending {
    double t_active = 0.0;
    std::shared_ptr<const Tracking> tracking;
    OscillatoryLaw law;
  };
  void replan(double t, const State& measured, const DispersedClosedLoop& loop);
  State predict(double t, const State& measured, const DispersedClosedLoop& loop,
                const Vehicle& estimated, std::shared_ptr<const Motor> motor,
                double t_active) const;
  GuessTrajectory shifted_guess(const PlanProblem& problem, double t_active) const;

  std::shared_ptr<const GuidancePlan> plan_;
  OscillatoryLaw nominal_law_;
  double step_ = 0.0;
  ThrustEstimator estimator_;
  std::optional<IgnitionEstimator> ignition_;  ///< motor problems only
  bool lit_ = false;                           ///< motor problems: ignition estimated
  std::optional<double> touchdown_speed_max_;  ///< m/s, of the widened window
  bool widened_ = false;  ///< a re-plan needed the widened window: the later ones start there
  PlanResult current_;            ///< the plan being flown, in its own time
  double current_start_ = 0.0;    ///< its flight time at t = 0
  double touchdown_time_ = 0.0;   ///< s, the pre-flight plan's touchdown
  double next_replan_ = 0.0;
  bool stopped_ = false;
  double last_t_ = 0.0;
  std::optional<Pending> pending_;
  std::vector<ReplanRecord> replans_;
  /// Every re-plan has the structure of the first (same N, bounds, objective): its Ipopt
  /// application is kept and re-optimized. No MUMPS fallback for a failed re-plan (it keeps
  /// the previous reference either way): the guided campaigns write the same bytes without
  /// it, in a fraction of the CPU time (montecarlo of the *_guided scenarios; docs/results.md).
  Planner planner_;
};

}  // namespace unthrottled
