// The landing optimal-control problem on the averaged dynamics (eq. 35) and its result:
// options as plain structs with their defaults beside the fields, results as data.
// SI units and radians throughout (the scenario file's degrees are converted on reading).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/state.h"
#include "sim/thrust_factor.h"
#include "sim/vehicle.h"

namespace unthrottled {

enum class TranscriptionMethod { kHermiteSimpson, kTrapezoidal };
enum class PlanObjective { kMinTime, kMinEffort, kWeightedSum };
enum class InitialGuessKind { kLqrFlight, kStraightLine, kFile };

const char* to_string(TranscriptionMethod method);
const char* to_string(PlanObjective objective);
const char* to_string(InitialGuessKind kind);

/// Everything the `planner:` section of a scenario sets. Objective:
///   J = time_weight * tf
///     + effort_weight * integral_0^tf (w_db delta_bar^2 + w_dT dT~^2 + w_theta theta^2) dt
/// with dT~ = dT - (m g - T) the thrust increment measured from hover (so hovering costs
/// nothing; plain dT^2 would reward full thrust, dT = 0, which this vehicle can only burn
/// off by tilting), and (time_weight, effort_weight) = (1, regularization) for kMinTime,
/// (0, 1) for kMinEffort and the given pair for kWeightedSum. The attitude term keeps the
/// effort optimum from descending by tilting (a cos(theta) loss of lift reached with an
/// almost free delta_bar), which sends the vehicle on wide lateral excursions.
struct PlannerSettings {
  TranscriptionMethod transcription = TranscriptionMethod::kHermiteSimpson;
  int segments = 60;                 ///< N
  PlanObjective objective = PlanObjective::kMinTime;
  double time_weight = 1.0;          ///< kWeightedSum only, 1/s
  double effort_weight = 1.0;        ///< kWeightedSum only
  double regularization = 0.0;       ///< effort weight added to kMinTime
  Input effort_weights = Input(10.0, 1.0);  ///< on delta_bar^2 (1/rad^2), dT~^2 (1/N^2), as R
  double attitude_weight = 10.0;           ///< w_theta on theta^2 (1/rad^2)
  double tf_min = 0.5;               ///< s; tf_min == tf_max fixes the final time
  double tf_max = 30.0;              ///< s
  double target_px = 0.0;            ///< m
  double touchdown_vz_min = -0.5;    ///< m/s, final vz window
  double touchdown_vz_max = -0.1;    ///< m/s
  double px_tolerance = 0.01;        ///< m, |px(tf) - target_px|
  double vx_tolerance = 0.01;        ///< m/s, |vx(tf)|
  double theta_tolerance = 0.5 * 0.017453292519943295;  ///< rad, |theta(tf)|
  double q_tolerance = 1.0 * 0.017453292519943295;      ///< rad/s, |q(tf)|
  double theta_max = 30.0 * 0.017453292519943295;       ///< rad, |theta| on the whole path
  std::optional<double> glide_slope;  ///< rad: pz >= tan(angle) |px - target_px| if set
  /// |d delta_bar/dt| (rad/s) and |d dT/dt| (N/s); unset = the whole input range per
  /// oscillation period (range * nu), so the mean varies slowly against the oscillation.
  std::optional<double> delta_bar_rate_max;
  std::optional<double> thrust_increment_rate_max;
  InitialGuessKind initial_guess = InitialGuessKind::kLqrFlight;
  std::string initial_guess_file;     ///< reference.csv of a previous plan (kFile)
  double tf_guess = 0.0;              ///< s, straight-line guess duration (0: mid of bounds)
  int max_iterations = 500;
  double tolerance = 1e-9;            ///< Ipopt tol; constraints are held to 1e-10
  bool limited_memory_hessian = false;  ///< L-BFGS instead of the exact Hessian
  int samples_per_segment = 10;       ///< reference.csv rows per segment
};

/// One problem instance: vehicle, thrust-factor model, start state, oscillation frequency.
struct PlanProblem {
  Vehicle vehicle;
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;
  double nu_hz = 3.0;  ///< oscillation frequency; sets the default input-rate bounds
  State initial_state = State::Zero();
  PlannerSettings settings;

  double delta_bar_rate_max() const;
  double thrust_increment_rate_max() const;
};

/// A time series used as initial guess (LQR flight, straight line, previous plan). Samples
/// are interpolated linearly; t must increase and start at 0.
struct GuessTrajectory {
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  /// Optional raw Ipopt iterate of a previous solve of the same layout (warm start).
  Eigen::VectorXd z, z_lower, z_upper, lambda;
};

/// The planned trajectory at the collocation points (nodes, and midpoints for
/// Hermite-Simpson, in time order).
struct PlannedTrajectory {
  TranscriptionMethod transcription = TranscriptionMethod::kHermiteSimpson;
  int segments = 0;
  double tf = 0.0;
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  std::vector<State> xdot;  ///< averaged dynamics at the points

  /// The transcription's own interpolant at time t in [0, tf]: Hermite-Simpson cubic
  /// Hermite state and quadratic control per segment; trapezoidal quadratic state
  /// (integral of the linear derivative) and linear control.
  State state_at(double t) const;
  Input input_at(double t) const;
};

enum class PlanStatus { kSolved, kInfeasible, kIterationLimit, kFailed };
const char* to_string(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kFailed;
  std::string ipopt_status;        ///< Ipopt's SolverReturn name, e.g. "SUCCESS"
  int iterations = 0;
  double objective = 0.0;
  double solve_time_ms = 0.0;      ///< wall time of Ipopt's OptimizeTNLP
  double function_time_ms = 0.0;   ///< wall time inside our callbacks
  double linear_solver_time_ms = 0.0;  ///< KKT solves (Ipopt's PDSystemSolverTotal timer)
  double max_defect = 0.0;         ///< max |collocation defect|
  double max_violation = 0.0;      ///< max violation of any constraint or bound
  std::string most_violated;       ///< name of that constraint
  int variables = 0, constraints = 0;
  PlannedTrajectory trajectory;
  Eigen::VectorXd z, z_lower, z_upper, lambda;  ///< final iterate, for warm starts
};

}  // namespace unthrottled
