// The landing problem of the spatial lander (docs/model.md, "Planning in 3-D"): the
// problem, its planned trajectory and its result. The planner's settings are the planar
// ones (plan_problem.h) read in 3-D: the touchdown tolerances on px and vx bound the
// horizontal distance from the target and the horizontal speed, theta_max and
// theta_tolerance the tilt of z_b from vertical, q_tolerance the horizontal body rate; the
// attitude term of the effort weighs the tilt squared and delta_bar^2 is |delta_bar|^2.
// With the body in the x-z plane the problem is the planar one (test SpatialPlanner.PlanarEmbedding*).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {

inline constexpr int kPlanStateDim = 12;
template <typename Scalar>
using PlanStateT = Eigen::Matrix<Scalar, kPlanStateDim, 1>;
using PlanState = PlanStateT<double>;
/// Indices into the planner's state.
namespace plan_state {
inline constexpr int kPx = 0, kPy = 1, kPz = 2;
inline constexpr int kVx = 3, kVy = 4, kVz = 5;
inline constexpr int kSx = 6, kSy = 7;  ///< tilt vector, rad
inline constexpr int kRoll = 8;         ///< rad, unwrapped
inline constexpr int kWx = 9, kWy = 10, kWz = 11;
inline constexpr const char* kNames[kPlanStateDim] = {"px", "py", "pz", "vx", "vy", "vz",
                                                      "sx", "sy", "roll", "wx", "wy", "wz"};
}  // namespace plan_state

/// The planner's state of x: its tilt vector and roll (sim/attitude.h), the roll taken
/// within pi of `roll_near` (rad) so a series of states keeps it unwrapped.
PlanState plan_state_of(const State& x, double roll_near = 0.0);
/// The spatial state of a planner state (the quaternion q_swing(s) (x) q_twist(psi)).
State spatial_state_of(const PlanState& x);

/// One spatial landing problem with a constant thrust. The roll torque is not planned (0):
/// roll is free, or held by the law's roll actuator.
struct PlanProblem {
  Vehicle vehicle;
  /// a(A) of the single-axis oscillations; a conical oscillation plans with cos A.
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;
  Oscillation oscillation = Oscillation::kInnerAxis;
  double nu_hz = 3.0;  ///< oscillation frequency; sets the default input-rate bounds
  State initial_state = State::Zero();
  PlannerSettings settings;

  /// The factor model the planner uses (that of the oscillation).
  ThrustFactorModel factor_model() const { return thrust_factor_of(oscillation, thrust_factor_model); }
  double delta_bar_rate_max() const;          ///< rad/s, each gimbal axis
  double thrust_increment_rate_max() const;   ///< N/s
};

/// An initial guess: samples interpolated linearly (t from 0, increasing), inputs
/// [delta_bar_1, delta_bar_2, dT, roll torque]; or a previous plan's raw iterate.
struct GuessTrajectory {
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  Eigen::VectorXd z, z_lower, z_upper, lambda;
};

/// The plan at the collocation points (nodes, and Hermite-Simpson's midpoints, in time
/// order) with the transcription's interpolants.
struct PlannedTrajectory {
  TranscriptionMethod transcription = TranscriptionMethod::kHermiteSimpson;
  int segments = 0;
  double tf = 0.0;                 ///< s, touchdown
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;            ///< [delta_bar_1, delta_bar_2, dT, 0]
  std::vector<double> amplitude;   ///< A, rad: the planned oscillation amplitude
  std::vector<State> xdot;         ///< averaged dynamics at the points
  std::vector<PlanState> plan_x, plan_xdot;  ///< the planner's states at the points, and x'

  double thrust = 0.0;             ///< T, N
  double delta_max = 0.5235987755982988;  ///< rad
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;  ///< the planner's a(A)

  /// The planner's state interpolants (Hermite-Simpson: cubic Hermite per segment;
  /// trapezoidal: quadratic) as a spatial state.
  State state_at(double t) const;
  PlanState plan_state_at(double t) const;
  /// The inputs' polynomials [delta_bar_1, delta_bar_2, A^2] (quadratic per Hermite-Simpson
  /// segment, linear for trapezoidal; the planner's thrust input is A^2), unclamped.
  Eigen::Vector3d input_polynomial_at(double t) const;
  /// The input the plan promises at t: A in [0, delta_max], |delta_bar| within
  /// delta_max - A (the mean kept, the amplitude giving way), dT = T (a(A) - 1).
  Input input_at(double t) const;
};

struct PlanResult : unthrottled::PlanSummary {
  PlannedTrajectory trajectory;
  Eigen::VectorXd z, z_lower, z_upper, lambda;  ///< final iterate, for warm starts
};

/// A previous result as a warm start (its samples at the points and its raw iterate).
GuessTrajectory warm_start_guess(const PlanResult& previous);

/// Position linear in time from x(0) to the target, constant velocity, the initial
/// attitude, hover inputs; duration settings.tf_guess, or the middle of [tf_min, tf_max].
GuessTrajectory straight_line_guess(const PlanProblem& problem);

}  // namespace unthrottled::spatial
