// The `planner:` section of a scenario: reading and validating it into
// PlannerSettings, and the PlanProblem of a scenario. Angles are degrees in the file.
//
// Keys (all optional; defaults in planner/plan_problem.h):
//   transcription: hermite_simpson | trapezoidal     segments: N (2..2000)
//   objective: min_time | min_effort | weighted_sum | centered
//   time_weight, effort_weight (weighted_sum only)    regularization (min_time only, >= 0)
//   centering_weight (centered only, > 0)
//   effort_weights: [w_delta_bar (1/rad^2), w_dT (1/N^2)], attitude_weight (1/rad^2)
//   final_time_s (fixes tf) | tf_min_s, tf_max_s      tf_guess_s (straight-line guess)
//   target_px_m, touchdown_vz_m_s: [min, max]
//   px_tolerance_m, vx_tolerance_m_s, theta_tolerance_deg, q_tolerance_deg_s
//   theta_max_deg, glide_slope_deg
//   delta_bar_rate_max_deg_s, thrust_increment_rate_max_n_s (> 0, or none: unlimited)
//   initial_guess: lqr | straight_line | file        initial_guess_file (a reference.csv)
//   max_iterations, tolerance, hessian: exact | limited_memory, samples_per_segment
// With a `motor:` section the plan coasts from the initial state to an ignition
// time it chooses, then flies the powered descent; tf_min_s/tf_max_s bound the powered
// duration, and (motor only):
//   ignition_time_min_s, ignition_time_max_s (flight time; default 0 and the coast's
//   ground contact), burnout_margin_s (touchdown at least this before burnout, 0.2),
//   thrust_smoothing_s (knots of T(t) rounded over +/- this for the NLP, 0.02; 0: exact)
// A motor plan starts from the ignition guess (planner/motor_phase.h) unless
// initial_guess is file.
#pragma once

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/planner/plan_problem.h"

namespace unthrottled {

struct Scenario;

/// Reads the section; `s` must already hold the vehicle, controller and initial state
/// (used for cross-checks). Throws InputError `FILE:LINE: planner.key: what` (exit 2).
PlannerSettings read_planner_settings(YamlReader reader, const Scenario& s);

/// The planning problem of a scenario; throws InputError if it has no planner section.
PlanProblem scenario_plan_problem(const Scenario& s);

/// The default initial guess: the averaged closed-loop LQR flight (hover LQR, setpoint
/// regulation, PlantModel::kAveraged) from the scenario's start; it lands, so it is a
/// nearly feasible guess. Samples at the RK4 steps, t from 0.
GuessTrajectory scenario_lqr_guess(const Scenario& s);

}  // namespace unthrottled
