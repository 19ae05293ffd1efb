// The solid-motor phase structure of the spatial landing problem (spatial_plan.h), as the
// planar one's (motor_phase.h): the ballistic coast from the initial state to ignition, the
// motor's T, m and inertia with their derivatives in the time since ignition, the ignition
// window and the ignition guess.
//
// The coast is solved exactly: with no thrust the external force F is the only force, so
// p, v follow the constant acceleration a = F / m - g e_z; the attitude turns about a fixed
// body axis at the constant rate w, q(t) = q(0) (x) exp(w t / 2), which is the torque-free
// motion only where w x J w = 0 (w along a principal axis of J, or any w when the inertias it
// spans are equal) and no roll-torque disturbance acts. coast_problem() names a problem
// outside that; the transcription refuses it (test SpatialMotorPlanner.CoastIsSimsFlightWithoutThrust).
#pragma once

#include <string>

#include <Eigen/Core>

#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/spatial_plan.h"

namespace unthrottled::spatial {

/// F / m - g e_z of the loaded vehicle, m/s^2.
Eigen::Vector3d coast_acceleration(const Vehicle& vehicle);

/// The coast from x after `dt` s (either sign): p + v dt + a dt^2 / 2, v + a dt, the attitude
/// turned by w dt about the body axes, w.
State coast_state(const State& x, double dt, const Eigen::Vector3d& acceleration);

/// Why the problem's coast is not the exact one above (empty if it is, or if the ignition
/// is fixed at t = 0: no coast): the body rates of the initial state not along a principal
/// axis, or a roll-torque disturbance.
std::string coast_problem(const PlanProblem& problem);

/// The planner's state on the coast from the initial state at flight time t, with its first
/// and second time derivatives (the ignition-time variable's Jacobian and Hessian columns);
/// the roll unwrapped from the initial one along w_z t.
struct CoastPoint {
  PlanState x, rate, curvature;
};
CoastPoint coast_point(const PlanProblem& problem, double t);

/// The motor's T, m and the inertia scale J(tau) / J_loaded (the `inertia` fields: 1, 0, 0
/// without inertia scaling), tau s after ignition, with the planar rounding of the knots
/// (motor_phase.h's PlanningMotor); each of Jx, Jy, Jz is J_loaded times the scale.
PlanningMotor planning_motor(const PlanProblem& problem);

/// The settings' [ignition_time_min, ignition_time_max] cut at the coast's ground contact.
IgnitionWindow ignition_window(const PlanProblem& problem);

/// Longest powered duration: min(tf_max, burn time - burnout_margin).
double powered_duration_max(const PlanProblem& problem);

/// Initial guess for a motor problem: the planar ignition guess (motor_phase.h) of the
/// vertical channel without the wind (the ignition time at which a vertical descent at
/// mid-range thrust from the coast reaches the middle of the touchdown vz window at pz = 0),
/// the coast before it (with the wind),
/// and the horizontal position along a cubic per axis from the ignition point to the target;
/// the tilt vector from its ignition value linearly to 0 at the ignition roll, w = 0.
GuessTrajectory ignition_guess(const PlanProblem& problem);

}  // namespace unthrottled::spatial
