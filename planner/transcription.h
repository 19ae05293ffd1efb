// Direct collocation of the landing problem (plan_problem.h) on sim's averaged dynamics,
// as a sparse NLP  min J(z)  s.t.  g_lo <= g(z) <= g_hi,  z_lo <= z <= z_hi.
//
// Decision vector z (n = 8 M + 1): for each collocation point j = 0..M-1 in time order
// [px, pz, vx, vz, theta, q, delta_bar, dT], then tf. Hermite-Simpson has M = 2N + 1
// points (nodes and segment midpoints, separated form), trapezoidal M = N + 1; points are
// equally spaced in time, t_j = tf j / (M - 1).
//
// Constraint rows g, in this order:
//  - defects, per segment k (h = tf / N):
//      Hermite-Simpson  x_{k+1} - x_k - h/6 (f_k + 4 f_m + f_{k+1})        (6, Simpson)
//                       x_m - (x_k + x_{k+1})/2 - h/8 (f_k - f_{k+1})        (6, Hermite)
//      trapezoidal      x_{k+1} - x_k - h/2 (f_k + f_{k+1})                   (6)
//  - amplitude coupling, per point: T a(delta_max -/+ delta_bar) - T - dT <= 0 (2), i.e.
//    the amplitude A(dT) fits beside |delta_bar| under delta_max (paper: cos(delta_max -/+
//    delta_bar) <= 1 + 2 dT / T; bessel: J0(...) <= 1 + dT / T), smooth where arccos is not;
//  - input rates, per pair of neighbouring points and input with a finite rate bound (one
//    ranged row each):  -rate_max / (M - 1) <= (u_{j+1} - u_j) / tf <= rate_max / (M - 1)
//  - glide slope (optional), per point: pz -/+ tan(gamma) (px - target_px) >= 0 (2).
// Bounds: pz >= 0, |theta| <= theta_max, |delta_bar| <= delta_max, dT in [dT_min, 0],
// x(0) fixed, the touchdown conditions on the last point, tf in [tf_min, tf_max].
// Derivatives are exact: the dynamics Jacobian from sim's averaged_dynamics_jacobian, the
// Hessian of the Lagrangian with a second-order forward jet through averaged_dynamics.
//
// With a motor (planner/motor_phase.h) z gains t_ign (n = 8 M + 2) and the tf variable is
// the powered duration t_p: point j lies tau_j = t_p j / (M - 1) after ignition, where the
// dynamics use T(tau_j), m(tau_j), J(tau_j) (so every point depends on t_p; the jets seed
// tau). The first point is no longer fixed: 6 rows at the end, x_0 - coast(x(0), t_ign) = 0.
// The coupling rows carry T(tau_j), which also makes them the time-varying lower bound
// dT >= dT_min(tau_j) (the variable bound is only the loose dT >= dT_min(peak thrust)).
// t_p <= burn time - burnout_margin; t_ign in [ignition_time_min, ignition_time_max], cut at
// the coast's ground contact (pz >= 0 on the first point keeps the concave coast above 0).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/collocation_nlp.h"
#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/plan_problem.h"

namespace unthrottled {

class Transcription final : public CollocationNlp {
 public:
  static constexpr int kStride = kStateDim + kInputDim;
  static constexpr double kInfinity = 1e20;

  /// Throws std::invalid_argument for settings that cannot define a problem (N < 1,
  /// tf_min > tf_max, ...); the scenario loader reports these first with file:line.
  explicit Transcription(const PlanProblem& problem);

  int segments() const { return segments_; }
  int points() const { return points_; }
  int variables() const override { return kStride * points_ + (motor_ ? 2 : 1); }
  int constraints() const override { return constraints_; }
  /// tf, or with a motor the powered duration t_p.
  int tf_index() const { return kStride * points_; }
  int ignition_index() const { return kStride * points_ + 1; }  ///< motor problems only
  bool has_motor() const { return motor_.has_value(); }
  int defect_rows() const { return coupling_row0_; }
  bool hermite_simpson() const { return hermite_simpson_; }
  const PlanProblem& problem() const { return problem_; }
  /// dT_min, the variable bound (with a motor, that of the peak thrust).
  double thrust_increment_min() const { return thrust_increment_min_; }

  void variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  void constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;

  double objective(const double* z) const override;
  void objective_gradient(const double* z, double* gradient,
                          const PointValues* points = nullptr) const override;  // points unused

  /// The point values at z: f always, the Jacobian blocks (and df/dtau) if `jacobian`.
  void evaluate_points(const double* z, bool jacobian, PointValues* points) const override;
  /// g(z); `points` (from evaluate_points at this z) or evaluated here.
  void constraint_values(const double* z, double* g,
                         const PointValues* points = nullptr) const override;

  int jacobian_nonzeros() const override { return jacobian_nonzeros_; }
  void jacobian_structure(int* rows, int* cols) const override;
  /// `points` must hold the Jacobian blocks at z (or be null: evaluated here).
  void jacobian_values(const double* z, double* values,
                       const PointValues* points = nullptr) const override;

  /// Lower triangle of the Hessian of sigma J + lambda^T g.
  int hessian_nonzeros() const override { return hessian_nonzeros_; }
  void hessian_structure(int* rows, int* cols) const override;
  /// `points` must hold the Jacobian blocks at z (or be null: evaluated here).
  void hessian_values(const double* z, double sigma, const double* lambda, double* values,
                      const PointValues* points = nullptr) const override;

  /// Starting point from a guess: its raw iterate if it has one of this size, otherwise the
  /// samples interpolated at the points (time scaled to tf clamped into its bounds).
  Eigen::VectorXd initial_point(const GuessTrajectory& guess) const override;

  PlannedTrajectory trajectory(const double* z) const override;
  double max_defect(const double* z) const override;

  std::string variable_name(int index, const double* z) const override;
  std::string constraint_name(int row, const double* z) const override;

 private:
  /// The sparsity of the dynamics' Jacobian and Hessian (read off full jets at a generic
  /// point), then jacobian_nonzeros_ and hessian_nonzeros_ from the walks (z = nullptr).
  void find_structure();
  // Defined in transcription_derivatives.cc, the only file that calls them.
  template <class Emit>
  void walk_jacobian(const double* z, const PointValues* points, Emit&& emit) const;
  template <class Emit>
  void walk_hessian(const double* z, const PointValues* points, double sigma,
                    const double* lambda, Emit&& emit) const;
  /// T, m, J at the points for duration tf (constant without a motor).
  std::vector<PropulsionDerivatives> point_propulsion(double tf) const;
  int rate_row(int pair, int rated) const {  ///< row of the rated-th finite rate bound
    return rate_row0_ + static_cast<int>(rated_inputs_.size()) * pair + rated;
  }
  double point_fraction(int point) const { return point / (points_ - 1.0); }  ///< tau_j / t_p
  double quadrature_weight(int point) const;  ///< c_j: J_effort = tf/N sum c_j L_j
  double time_weight() const;
  double effort_weight() const;
  /// The integrand's thrust term is thrust_weight() (dT - r)^2: r and its tau derivatives.
  struct ThrustTarget {
    double value, rate, curvature;
  };
  ThrustTarget thrust_target(const PropulsionDerivatives& p) const;
  double thrust_weight() const;
  double point_time(const double* z, int point) const;  ///< flight time of a point

  PlanProblem problem_;
  bool hermite_simpson_ = true;
  int segments_ = 0;
  int points_ = 0;
  int constraints_ = 0;
  int coupling_row0_ = 0, rate_row0_ = 0, glide_row0_ = 0, coast_row0_ = 0;
  double thrust_increment_min_ = 0.0;
  std::optional<PlanningMotor> motor_;  ///< T, m, J at the time since ignition
  double duration_min_ = 0.0, duration_max_ = 0.0;  ///< bounds of tf (t_p)
  IgnitionWindow ignition_window_;
  double range_fraction_ = 0.0;  ///< k in dT_min = -k T
  double centering_scale_ = 1.0;  ///< N, half-range k T_ref / 2 of the centered objective
  Eigen::Vector2d rate_max_;
  std::vector<int> rated_inputs_;  ///< inputs with a finite rate bound
  double glide_tan_ = 0.0;
  std::vector<int> jacobian_columns_[kStateDim];  ///< per dynamics row: [x, u] columns of df/dz
  std::vector<std::pair<int, int>> hessian_entries_;  ///< (row, col), row >= col, of a point block
  std::vector<int> tf_row_columns_;  ///< [x, u] columns of the tf row of the Hessian
  int jacobian_nonzeros_ = 0;
  int hessian_nonzeros_ = 0;
};


}  // namespace unthrottled
