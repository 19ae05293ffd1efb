// The landing problem of the spatial lander (docs/model.md, "Planning in 3-D"): the
// problem, its planned trajectory and its result. The planner's settings are the planar
// ones (plan_problem.h) read in 3-D: the touchdown tolerances on px and vx bound the
// horizontal distance from the target and the horizontal speed, theta_max and
// theta_tolerance the tilt of z_b from vertical, q_tolerance the horizontal body rate; the
// attitude term of the effort weighs the tilt squared and delta_bar^2 is |delta_bar|^2.
// With the body in the x-z plane the problem is the planar one (test SpatialPlanner.PlanarEmbedding*).
// With a solid motor (planner/spatial_motor_phase.h) the flight is a ballistic coast from the
// initial state to an ignition time the planner chooses, then the powered descent.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/propulsion.h"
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

/// One spatial landing problem with a constant thrust or a solid motor. The roll torque is
/// not planned (0): roll is free, or held by the law's roll actuator. With a motor, `vehicle`
/// holds the loaded mass and inertia at ignition, the motor's own ignition_time is ignored
/// (the planner chooses it), and the settings' motor keys apply as in the planar problem
/// (plan_problem.h): tf_min, tf_max bound the powered duration.
struct PlanProblem {
  Vehicle vehicle;
  std::optional<Motor> motor;
  /// a(A) of the single-axis oscillations; a conical oscillation plans with cos A.
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;
  Oscillation oscillation = Oscillation::kInnerAxis;
  double nu_hz = 3.0;  ///< oscillation frequency; sets the default input-rate bounds
  State initial_state = State::Zero();
  PlannerSettings settings;

  /// The factor model the planner uses (that of the oscillation).
  ThrustFactorModel factor_model() const { return thrust_factor_of(oscillation, thrust_factor_model); }
  double delta_bar_rate_max() const;          ///< rad/s, each gimbal axis
  double thrust_increment_rate_max() const;   ///< N/s (with a motor, at its average thrust)
};

/// An initial guess: samples interpolated linearly (t from 0, increasing), inputs
/// [delta_bar_1, delta_bar_2, dT, roll torque]; or a previous plan's raw iterate.
struct GuessTrajectory {
  std::vector<double> t;
  double ignition_time = 0.0;  ///< s, motor problems only: where the powered phase starts
  std::vector<State> x;
  std::vector<Input> u;
  Eigen::VectorXd z, z_lower, z_upper, lambda;
};

/// The plan at the collocation points (nodes, and Hermite-Simpson's midpoints, in time
/// order) with the transcription's interpolants. Times are flight times: with a motor the
/// points cover the powered phase [ignition_time, tf], preceded by the coast from t = 0.
struct PlannedTrajectory {
  TranscriptionMethod transcription = TranscriptionMethod::kHermiteSimpson;
  int segments = 0;
  double tf = 0.0;                 ///< s, touchdown
  double ignition_time = 0.0;      ///< s, start of the powered phase (0 without a motor)
  Eigen::Vector3d coast_acceleration = Eigen::Vector3d::Zero();  ///< m/s^2, F / m - g e_z
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;            ///< [delta_bar_1, delta_bar_2, dT, 0]
  std::vector<double> amplitude;   ///< A, rad: the planned oscillation amplitude
  std::vector<State> xdot;         ///< averaged dynamics at the points
  std::vector<PlanState> plan_x, plan_xdot;  ///< the planner's states at the points, and x'

  bool motor = false;              ///< planned with a solid motor (T, m vary)
  double thrust = 0.0;             ///< T, N (without a motor)
  std::vector<double> point_thrust, point_mass;  ///< T (N), m (kg) at the points
  double delta_max = 0.5235987755982988;  ///< rad
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;  ///< the planner's a(A)

  double powered_duration() const { return tf - ignition_time; }
  /// The times a reference samples the plan at: samples_per_segment per segment on [0, tf]
  /// without a motor; with one per segment of the powered phase, preceded by the coast from
  /// t = 0 at about the same spacing, so that ignition (where T and the inputs jump) is a sample.
  std::vector<double> sample_times(int samples_per_segment) const;
  /// T at flight time t: `thrust` without a motor; with one 0 before ignition and linear
  /// between the points (the nominal T(t) is what the plan was made for at the points).
  double thrust_at(double t) const;
  /// The planner's state interpolants (Hermite-Simpson: cubic Hermite per segment;
  /// trapezoidal: quadratic) as a spatial state; before ignition the coast
  /// (spatial_motor_phase.h) that ends in the first point.
  State state_at(double t) const;
  PlanState plan_state_at(double t) const;
  /// The inputs' polynomials [delta_bar_1, delta_bar_2, A^2] (quadratic per Hermite-Simpson
  /// segment, linear for trapezoidal; the planner's thrust input is A^2), unclamped.
  Eigen::Vector3d input_polynomial_at(double t) const;
  /// The input the plan promises at t: A in [0, delta_max], |delta_bar| within
  /// delta_max - A (the mean kept, the amplitude giving way), dT = T (a(A) - 1) with
  /// T = thrust_at(t); zero before ignition.
  Input input_at(double t) const;
  /// The same with T = `nominal_thrust` (a motor's T(t) between the points).
  Input input_at(double t, double nominal_thrust) const;
};

struct PlanResult : unthrottled::PlanSummary {
  PlannedTrajectory trajectory;
  Eigen::VectorXd z, z_lower, z_upper, lambda;  ///< final iterate, for warm starts
};

/// The planar problem posed for the axisymmetric vehicle in the x-z plane (Jx = Jy = the
/// planar J, Jz = roll_inertia, the inner gimbal axis the planar one), its motor and settings
/// kept: the spatial problem whose plan is the planar plan.
PlanProblem in_plane_problem(const unthrottled::PlanProblem& planar, double roll_inertia);

/// A previous result as a warm start (its samples at the points and its raw iterate).
GuessTrajectory warm_start_guess(const PlanResult& previous);

/// Position linear in time from x(0) to the target, constant velocity, the initial
/// attitude, hover inputs; duration settings.tf_guess, or the middle of [tf_min, tf_max].
/// A motor problem has no hover to fly a line with: its guess is ignition_guess
/// (spatial_motor_phase.h).
GuessTrajectory straight_line_guess(const PlanProblem& problem);

}  // namespace unthrottled::spatial
