// The landing optimal-control problem on the averaged dynamics (eq. 35) and its result:
// options as plain structs with their defaults beside the fields, results as data.
// SI units and radians throughout (the scenario file's degrees are converted on reading).
// With a solid motor the flight is a ballistic coast from the initial state, then
// the powered descent with T(t - t_ign); the ignition time t_ign is a decision variable.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/ldl_report.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

enum class TranscriptionMethod { kHermiteSimpson, kTrapezoidal };
/// Hermite-Simpson's midpoint states: decision variables with 6 Hermite rows per segment
/// (separated), or eliminated, x_m = (x_k + x_{k+1})/2 + h/8 (f_k - f_{k+1}), leaving the 6
/// Simpson rows per segment (compressed, planner/compressed_transcription.h). Both pose the
/// same discrete problem (same optimum); the compressed one has fewer variables and rows.
/// kAuto: compressed without a motor, separated with one (the compressed form has no motor
/// phase).
enum class HermiteSimpsonForm { kAuto, kSeparated, kCompressed };
enum class PlanObjective { kMinTime, kMinEffort, kWeightedSum, kCentered };
enum class InitialGuessKind { kLqrFlight, kStraightLine, kFile };
/// The NLP solvers: the planner's own interior point (planner/interior_point*.cc), Ipopt.
enum class NlpSolver { kInteriorPoint, kIpopt };
/// The KKT factorizations: planner/kkt's LDL^T without pivoting, MUMPS (Ipopt's).
enum class LinearSolver { kLdl, kMumps };

const char* to_string(TranscriptionMethod method);
const char* to_string(PlanObjective objective);
const char* to_string(InitialGuessKind kind);
const char* to_string(NlpSolver solver);          ///< "interior_point", "ipopt"
const char* to_string(LinearSolver linear_solver);  ///< "ldl", "mumps"
/// The solver a to_string() word names; nullopt for any other word.
std::optional<NlpSolver> nlp_solver_named(std::string_view word);
std::optional<LinearSolver> linear_solver_named(std::string_view word);

/// Everything the `planner:` section of a scenario sets. Objective:
///   J = time_weight * tf
///     + effort_weight * integral_0^tf (w_db delta_bar^2 + w_dT dT~^2 + w_theta theta^2) dt
/// with dT~ = dT - (m g - T) the thrust increment measured from hover (so hovering costs
/// nothing; plain dT^2 would reward full thrust, dT = 0, which this vehicle can only burn
/// off by tilting), and (time_weight, effort_weight) = (1, regularization) for kMinTime,
/// (0, 1) for kMinEffort and the given pair for kWeightedSum. The attitude term keeps the
/// effort optimum from descending by tilting (a cos(theta) loss of lift reached with an
/// almost free delta_bar), which sends the vehicle on wide lateral excursions.
/// kCentered keeps dT in the middle of its range [dT_min(t), 0], where the law has as much
/// authority to add thrust as to take it away: time_weight 0, effort_weight 1, and dT~^2
/// replaced by centering_weight ((dT - dT_min/2) / (|dT_min,ref| / 2))^2, the distance from
/// mid-range in half-ranges at the reference thrust (the vehicle's; a motor's average).
/// With a motor, tf in the time term is the touchdown time t_ign + t_p, the integral runs
/// over the powered phase, T and m are T(t - t_ign), m(t - t_ign), and [tf_min, tf_max]
/// bound the powered duration t_p.
struct PlannerSettings {
  TranscriptionMethod transcription = TranscriptionMethod::kHermiteSimpson;
  HermiteSimpsonForm hermite_simpson_form = HermiteSimpsonForm::kSeparated;  ///< Hermite-Simpson only
  int segments = 60;                 ///< N
  PlanObjective objective = PlanObjective::kMinTime;
  double time_weight = 1.0;          ///< kWeightedSum only, 1/s
  double effort_weight = 1.0;        ///< kWeightedSum only
  double regularization = 0.0;       ///< effort weight added to kMinTime
  Input effort_weights = Input(10.0, 1.0);  ///< on delta_bar^2 (1/rad^2), dT~^2 (1/N^2), as R
  double attitude_weight = 10.0;           ///< w_theta on theta^2 (1/rad^2)
  double tf_min = 0.5;               ///< s; tf_min == tf_max fixes the final time
  double tf_max = 30.0;              ///< s
  double centering_weight = 1.0;     ///< kCentered: weight of the squared half-range distance
  double ignition_time_min = 0.0;    ///< s, motor only: earliest ignition (flight time)
  double ignition_time_max = 1e4;    ///< s, motor only; the coast's ground contact bounds it too
  double burnout_margin = 0.2;       ///< s, motor only: touch down at least this before burnout
  double thrust_smoothing = 0.02;    ///< s, motor only: knots of T(t) rounded over +/- this
  double target_px = 0.0;            ///< m
  double target_py = 0.0;            ///< m, the spatial planner's (spatial_plan.h)
  double touchdown_vz_min = -0.5;    ///< m/s, final vz window
  double touchdown_vz_max = -0.1;    ///< m/s
  double px_tolerance = 0.01;        ///< m, |px(tf) - target_px|
  double vx_tolerance = 0.01;        ///< m/s, |vx(tf)|
  double theta_tolerance = 0.5 * 0.017453292519943295;  ///< rad, |theta(tf)|
  double q_tolerance = 1.0 * 0.017453292519943295;      ///< rad/s, |q(tf)|
  double theta_max = 30.0 * 0.017453292519943295;       ///< rad, |theta| on the whole path
  std::optional<double> glide_slope;  ///< rad: pz >= tan(angle) |px - target_px| if set
  /// |d delta_bar/dt| (rad/s) and |d dT/dt| (N/s); unset = the whole input range per
  /// oscillation period (range * nu), so the mean varies slowly against the oscillation;
  /// infinity = no bound (the transcription then has no rate rows for that input).
  std::optional<double> delta_bar_rate_max;
  std::optional<double> thrust_increment_rate_max;
  InitialGuessKind initial_guess = InitialGuessKind::kLqrFlight;
  std::string initial_guess_file;     ///< reference.csv of a previous plan (kFile)
  double tf_guess = 0.0;              ///< s, straight-line guess duration (0: mid of bounds)
  int max_iterations = 500;
  double tolerance = 1e-9;            ///< Ipopt tol; constraints are held to 1e-10
  bool limited_memory_hessian = false;  ///< L-BFGS instead of the exact Hessian
  int samples_per_segment = 10;       ///< reference.csv rows per segment
  /// false: dT = 0 throughout, the plan of a plain TVC vehicle that cannot modulate thrust
  /// (the `window` command's comparison law).
  bool thrust_modulation = true;
  /// The KKT factorization: kLdl (planner/kkt: AMD + sparse LDL^T, the interior point's and
  /// Ipopt's through its MA27 interface) or kMumps (Ipopt only).
  LinearSolver linear_solver = LinearSolver::kLdl;
  /// Who solves a cold start first (attempt_policy(), planner.h): kInteriorPoint, the
  /// planner's own interior point (Ipopt where it fails), or kIpopt alone.
  NlpSolver nlp_solver = NlpSolver::kInteriorPoint;
};

/// The objective's (time_weight, effort_weight) pair the settings choose (the table above
/// PlannerSettings).
double objective_time_weight(const PlannerSettings& settings);
double objective_effort_weight(const PlannerSettings& settings);

/// One problem instance: vehicle, thrust-factor model, start state, oscillation frequency,
/// and optionally a solid motor. With a motor, `vehicle` holds the loaded mass and inertia
/// at ignition (its thrust is only the reference for defaults), and the motor's own
/// ignition_time is ignored: the planner chooses it.
struct PlanProblem {
  Vehicle vehicle;
  std::optional<Motor> motor;
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;
  double nu_hz = 3.0;  ///< oscillation frequency; sets the default input-rate bounds
  State initial_state = State::Zero();
  PlannerSettings settings;

  double delta_bar_rate_max() const;
  double thrust_increment_rate_max() const;
};

/// A time series used as initial guess (LQR flight, straight line, previous plan). Samples
/// are interpolated linearly; t must increase and start at 0. For a motor problem t is
/// flight time, the samples cover the coast and the powered phase, and ignition_time says
/// where the powered phase starts.
struct GuessTrajectory {
  std::vector<double> t;
  double ignition_time = 0.0;  ///< s, motor problems only
  std::vector<State> x;
  std::vector<Input> u;
  /// Optional raw Ipopt iterate of a previous solve of the same layout (warm start).
  Eigen::VectorXd z, z_lower, z_upper, lambda;
};

/// The planned trajectory at the collocation points (nodes, and midpoints for
/// Hermite-Simpson, in time order). Times are flight times: with a motor the points cover
/// the powered phase [ignition_time, tf], preceded by the ballistic coast from t = 0.
struct PlannedTrajectory {
  TranscriptionMethod transcription = TranscriptionMethod::kHermiteSimpson;
  int segments = 0;
  double tf = 0.0;             ///< s, touchdown
  double ignition_time = 0.0;  ///< s, start of the powered phase (0 without a motor)
  double gravity = 9.81;       ///< m/s^2, for the coast
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  std::vector<State> xdot;      ///< averaged dynamics at the points
  std::vector<double> thrust;   ///< T at the points, N (the constant thrust without a motor)
  std::vector<double> mass;     ///< m at the points, kg
  double delta_max = 0.5235987755982988;  ///< rad, the gimbal limit the inputs share
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;

  double powered_duration() const { return tf - ignition_time; }
  /// The transcription's own interpolant at time t in [ignition_time, tf]: Hermite-Simpson
  /// cubic Hermite state and quadratic control per segment; trapezoidal quadratic state
  /// (integral of the linear derivative) and linear control. Before ignition: the ballistic
  /// coast that ends in the first point, with zero inputs.
  State state_at(double t) const;
  /// The control interpolant held to what the plan promises at the points, at every t: dT
  /// in [dT_min, 0] and A(dT) + |delta_bar| <= delta_max for the nominal thrust T at t (the
  /// motor's T(t); without `thrust`, T interpolated linearly between the points, exact for
  /// a constant thrust). Between points the polynomial can overshoot a bound the solution
  /// touches at the points; there delta_bar and dT are clamped into their ranges and, where
  /// A(dT) + |delta_bar| still exceeds delta_max, dT rises until A(dT) = delta_max -
  /// |delta_bar| (the attitude torque is kept, the thrust reduction gives way), which moves
  /// the input by no more than the overshoot. With no thrust (a motor not yet lit): dT = 0.
  Input input_at(double t) const;
  Input input_at(double t, double thrust) const;
  /// The transcription's polynomial itself (what the defects integrate), unclamped.
  Input input_polynomial_at(double t) const;
};

enum class PlanStatus { kSolved, kInfeasible, kIterationLimit, kFailed };
const char* to_string(PlanStatus status);

/// One solver run of a plan (attempt_policy(), planner.h).
struct SolveAttempt {
  NlpSolver solver = NlpSolver::kIpopt;
  LinearSolver linear_solver = LinearSolver::kLdl;
  PlanStatus status = PlanStatus::kFailed;
  /// The solver's own word for how it ended: Ipopt's SolverReturn name ("SUCCESS",
  /// "LOCAL_INFEASIBILITY", "INVALID_OPTION" for options Ipopt refused), the interior
  /// point's status ("converged", "iteration limit", "line search failed", ...).
  std::string message;
  /// Whether the solver itself says it converged (Ipopt's SUCCESS; a status kSolved may also
  /// be Ipopt's acceptable point).
  bool converged = false;
  int iterations = 0;
  double solve_time_ms = 0.0;          ///< wall time of the run
  double function_time_ms = 0.0;       ///< of which inside our callbacks
  double linear_solver_time_ms = 0.0;  ///< of which in KKT solves
  KktCounters kkt;  ///< what ldl's LDL^T did for Ipopt (ldl_report.h)
};

/// How a plan ended and what it took (Ceres' Solver::Summary): the termination, every
/// attempt in the order it ran (the last one's result is the plan), and the totals over them.
struct PlanSummary {
  PlanStatus status = PlanStatus::kFailed;  ///< the termination: the last attempt's status
  std::vector<SolveAttempt> attempts;
  int iterations = 0;              ///< over all attempts
  double objective = 0.0;
  double solve_time_ms = 0.0;      ///< wall time of all attempts
  double function_time_ms = 0.0;   ///< wall time inside our callbacks
  /// KKT solves (Ipopt's PDSystemSolverTotal timer; the interior point's assembly,
  /// factorizations and back-solves)
  double linear_solver_time_ms = 0.0;
  double max_defect = 0.0;         ///< max |collocation defect|
  double max_violation = 0.0;      ///< max violation of any constraint or bound
  std::string most_violated;       ///< name of that constraint
  int variables = 0, constraints = 0;

  /// The attempt whose result the plan is (an empty one if none ran).
  const SolveAttempt& final_attempt() const;
};

/// A plan: its summary and its trajectory, with the final iterate for warm starts.
struct PlanResult : PlanSummary {
  PlannedTrajectory trajectory;
  Eigen::VectorXd z, z_lower, z_upper, lambda;  ///< final iterate, for warm starts

  double ignition_time() const { return trajectory.ignition_time; }  ///< s, 0 without a motor
};

}  // namespace unthrottled
