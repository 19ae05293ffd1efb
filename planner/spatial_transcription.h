// Direct collocation of the spatial landing problem (spatial_plan.h) on sim's spatial
// averaged dynamics, posed as the same sparse NLP as the planar one (collocation_nlp.h), so
// one set of solvers runs both.
//
// The planner's state is the law's reduced attitude (sim/attitude.h) in place of the
// quaternion, x = [p (3), v (3), s (2), psi, w (3)]: the tilt vector s (axis times angle of
// the swing that tilts z_b from vertical, |s| the tilt), the roll psi (unwrapped) and the
// body rates. In the x-z plane s = (0, -theta), psi = 0, w = (0, -q, 0): the planar state
// up to signs, so the collocation is the planar one term for term (a quaternion state would
// be a different discretization of the same problem, its plans apart by the
// transcription's error); the tilt is |s| exactly, and the roll winds freely (a rotation
// vector would be singular at 2 pi).
//
// Decision vector z (n = 15 M + 1): per collocation point j = 0..M-1 in time order
// [x (12), delta_bar_1, delta_bar_2, sigma], then tf; M = 2N + 1 (Hermite-Simpson,
// separated) or N + 1 (trapezoidal), equally spaced in time. The thrust input is
// sigma = A^2, the square of the oscillation amplitude, dT = T (a(A) - 1): a is even, so dT
// is analytic in sigma with a nonzero slope at full thrust (sigma = 0), and the coupling
// A + |delta_bar| <= delta_max becomes a polynomial row (spatial_transcription_detail.h,
// coupling_row). In dT the coupling needs A(dT), whose slope is unbounded at dT = 0; in A,
// full thrust is a bound with a zero multiplier (dT ~ -T A^2 / 4), on which the solvers creep.
//
// Rows g, in this order:
//  - defects per segment: Hermite-Simpson's Simpson (12) and Hermite (12) rows, or the
//    trapezoid's (12), as in the planar transcription;
//  - per point: the mean within the gimbal cone |delta_bar|^2 <= delta_max^2, the
//    coupling 4 delta_max^2 sigma - (delta_max^2 + sigma - |delta_bar|^2)^2 <= 0, and the
//    tilt cone |s|^2 <= theta_max^2;
//  - input rates per pair of neighbouring points and rated input (delta_bar_1,
//    delta_bar_2, dT): (u_{j+1} - u_j) / tf within +/- rate_max / (M - 1), dT from sigma;
//  - touchdown on the last point: |p_h - target|^2 <= px_tolerance^2, |v_h|^2 <=
//    vx_tolerance^2, |s|^2 <= theta_tolerance^2, wx^2 + wy^2 <= q_tolerance^2.
// Bounds: pz >= 0, |delta_bar_i| <= delta_max, sigma in [0, delta_max^2] (0 without thrust
// modulation), x(0) fixed, pz(tf) = 0, vz(tf) in the window, tf in [tf_min, tf_max].
// Derivatives are exact: second-order jets (second_order.h) through sim's templated
// spatial dynamics.
//
// With a motor (spatial_motor_phase.h), as the planar transcription (transcription.h): z
// gains t_ign (n = 15 M + 2) and the tf variable is the powered duration t_p, point j lying
// tau_j = t_p j / (M - 1) after ignition, where the dynamics, dT = T (a - 1) and the effort
// use T(tau_j), m(tau_j), J(tau_j) (the jets seed tau). The first point is no longer fixed:
// 12 rows at the end, x_0 - coast(t_ign) = 0. t_p <= burn time - burnout_margin; t_ign in
// [ignition_time_min, ignition_time_max], cut at the coast's ground contact. The coupling
// and the amplitude's bounds are in A, so they hold at every thrust unchanged.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/collocation_nlp.h"
#include "unthrottled/planner/second_order.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/planner/spatial_plan.h"
#include "unthrottled/sim/spatial_state.h"

namespace unthrottled::spatial {
/// The effort's thrust term w (dT - r)^2 (plan_problem.h, PlannerSettings): r = m g - T, the
/// hover increment, or for the centered objective r = dT_min / 2 = -k T / 2 with
/// w = centering_weight / (k T_ref / 2)^2, T_ref the vehicle's thrust or the motor's average.
struct ThrustTerm {
  double weight = 0.0;
  double half_range = 0.0;  ///< k / 2 (centered), 0 for the hover target
};

class Transcription final : public CollocationNlp {
 public:
  static constexpr int kPlanInputs = 3;  ///< delta_bar_1, delta_bar_2, sigma = A^2
  static constexpr int kStride = kPlanStateDim + kPlanInputs;
  static constexpr int kDeltaBar1 = kPlanStateDim;  ///< local index in a point's block
  static constexpr int kDeltaBar2 = kPlanStateDim + 1;
  static constexpr int kAmplitudeSquared = kPlanStateDim + 2;
  static constexpr int kPathRows = 3;  ///< per point: mean in the cone, coupling, tilt cone
  static constexpr double kInfinity = 1e20;

  /// Throws std::invalid_argument for settings that cannot define a problem (as the planar
  /// transcription; also a glide slope, which the spatial planner does not have).
  Transcription(const PlanProblem& problem, GuessTrajectory guess);

  int segments() const { return segments_; }
  int points() const { return points_; }
  int variables() const override { return kStride * points_ + (motor_ ? 2 : 1); }
  int constraints() const override { return constraints_; }
  /// tf, or with a motor the powered duration t_p.
  int tf_index() const { return kStride * points_; }
  int defect_rows() const { return path_row0_; }  ///< the defects come first
  int ignition_index() const { return kStride * points_ + 1; }  ///< motor problems only
  bool has_motor() const { return motor_.has_value(); }
  const PlanProblem& problem() const { return problem_; }

  void variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  void constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  double objective(const double* z) const override;
  void objective_gradient(const double* z, double* gradient,
                          const PointValues* points = nullptr) const override;
  /// The dynamics at every point into points->model with the z they are at: f, and with
  /// `jacobian` its value, gradient and Hessian over the curved variables (one second-order
  /// jet pass shared by the Jacobian and the Hessian at that z). The calls below use them
  /// when they are at their z, else evaluate their own.
  void evaluate_points(const double* z, bool jacobian, PointValues* points) const override;
  void constraint_values(const double* z, double* g, const PointValues* points = nullptr) const override;
  int jacobian_nonzeros() const override { return jacobian_nonzeros_; }
  void jacobian_structure(int* rows, int* cols) const override;
  void jacobian_values(const double* z, double* values, const PointValues* points = nullptr) const override;
  int hessian_nonzeros() const override { return hessian_nonzeros_; }
  void hessian_structure(int* rows, int* cols) const override;
  void hessian_values(const double* z, double sigma, const double* lambda, double* values,
                      const PointValues* points = nullptr) const override;
  /// The raw iterate of `guess` if it has this size, else the spatial guess given at
  /// construction interpolated at the points (its time scaled to tf within its bounds).
  Eigen::VectorXd initial_point(const unthrottled::GuessTrajectory& guess) const override;
  /// Empty: the plan is spatial (spatial_trajectory()).
  unthrottled::PlannedTrajectory trajectory(const double*) const override { return {}; }
  PlannedTrajectory spatial_trajectory(const double* z) const;
  double max_defect(const double* z) const override;
  std::string variable_name(int index, const double* z) const override;
  std::string constraint_name(int row, const double* z) const override;

  /// What the compressed form (compressed_transcription.h) reads of the dynamics: f at a
  /// point's block [x, u] of z; d f_row / d(block entry col) at point `point` from
  /// `points` evaluated with the Jacobian at the z it was evaluated at; the nonzero columns
  /// of a row of df/d[x, u] at a generic point, ascending.
  PlanState point_rate(const double* block) const;
  double dynamics_derivative(const PointValues& points, int point, int row, int col) const;
  const std::vector<int>& dynamics_columns(int row) const { return row_columns_[row]; }

 private:
  /// What points->model holds for z (evaluate_points): f at the points, and the jets'
  /// value, gradient and Hessian lower triangle per point and row if evaluated.
  struct CachedPoints {
    const double* f = nullptr;
    const double* jets = nullptr;
  };
  /// Whether points.model is this transcription's at z (with the jets if `jets`).
  bool holds(const PointValues& points, const double* z, bool jets) const;
  /// The cache of `points` if it is at z (and holds the jets if `jets`), else one evaluated
  /// into *local.
  CachedPoints cached_points(const double* z, const PointValues* points, bool jets, PointValues* local) const;
  template <class Emit>
  void walk_jacobian(const double* z, const PointValues* points, Emit&& emit) const;
  template <class Emit>
  void walk_hessian(const double* z, double sigma, const double* lambda, const PointValues* points,
                    Emit&& emit) const;
  double quadrature_weight(int point) const;
  double time_weight() const;
  double effort_weight() const;
  double point_time(const double* z, int point) const;  ///< flight time of a point
  double point_fraction(int point) const { return point / (points_ - 1.0); }  ///< tau_j / t_p
  /// T, m, J (inertia as the scale of J_loaded) at the points for duration tf; constant
  /// without a motor.
  std::vector<PropulsionDerivatives> point_propulsion(double tf) const;
  Propulsion<double> values_of(const PropulsionDerivatives& p) const;
  /// The effort integrand at point j as a jet over the InputJet seeds and tau (0 without a
  /// motor).
  unthrottled::planner_detail::Jet<6> effort_jet(const double* z, int point, const PropulsionDerivatives& p) const;
  /// A motor's dT rate row (dT_{j+1} - dT_j) / t_p of `pair` as a jet over (sigma_j,
  /// sigma_{j+1}, t_p), T(t_p s_j) moving with t_p.
  unthrottled::planner_detail::Jet<3> thrust_rate_jet(const double* z, int pair,
                                                      const std::vector<PropulsionDerivatives>& propulsion) const;
  void check_motor_problem();  ///< the motor's settings and window; sets motor_ and the bounds
  int jet_dim() const;  ///< seeds of the dynamics' jets: the curved variables, and tau with a motor
  /// A touchdown condition on two components of the last point: (x_a - c_a)^2 + (x_b - c_b)^2
  /// <= tolerance^2 as a row, or with tolerance 0 both fixed by their bounds.
  struct Touchdown {
    int a, b;
    double center_a, center_b, tolerance;
  };
  int rate_row(int pair, int rated) const {
    return rate_row0_ + static_cast<int>(rated_inputs_.size()) * pair + rated;
  }

  PlanProblem problem_;
  GuessTrajectory guess_;
  ThrustFactorModel factor_;
  bool hermite_simpson_ = true;
  int segments_ = 0, points_ = 0, constraints_ = 0;
  int path_row0_ = 0, rate_row0_ = 0, touchdown_row0_ = 0, coast_row0_ = 0;
  std::optional<PlanningMotor> motor_;  ///< T, m, J scale at the time since ignition
  double duration_min_ = 0.0, duration_max_ = 0.0;  ///< bounds of tf (t_p)
  IgnitionWindow ignition_window_;
  ThrustTerm thrust_term_;
  double tilt_bound_ = 0.0;        ///< theta_max^2
  PlanState initial_state_;
  std::vector<PlanState> guess_states_;  ///< the guess's states, the roll unwrapped
  Eigen::Vector3d rate_max_;     ///< delta_bar_1, delta_bar_2 (rad/s), dT (N/s)
  std::vector<int> rated_inputs_;
  std::vector<Touchdown> touchdown_;       ///< every condition; rows for those with tolerance > 0
  std::vector<int> touchdown_rows_;        ///< indices into touchdown_ of the rows
  std::vector<int> row_columns_[kPlanStateDim];  ///< per dynamics row: local columns of df/dz_j
  int jacobian_nonzeros_ = 0, hessian_nonzeros_ = 0;
};

}  // namespace unthrottled::spatial
