// Controllability of the lander with the gimbal angle as a state (paper Sec. 2.2).
// Extended state s = [vx, vz, theta, q, delta], input delta':
//   s' = f(s) + g(s) delta',  f(s) = [full dynamics (eq. 12) rows vx, vz, theta, q; 0],
//   g(s) = e_5.
// Local accessibility: the Lie-bracket matrix [g, [f,g], [f,[f,g]], [f,[f,[f,g]]], [[f,g],g]]
// (brackets [a,b] = Db a - Da b, derivatives by nested forward automatic differentiation of
// sim's full_dynamics, never typed-in formulas) against the Kalman matrix
// [B, AB, A^2 B, A^3 B, A^4 B] of the linearization A = df/ds, B = g at the same state.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

inline constexpr int kExtendedDim = 5;
using ExtendedState = Eigen::Matrix<double, kExtendedDim, 1>;
using ExtendedMatrix = Eigen::Matrix<double, kExtendedDim, kExtendedDim>;

/// Indices into ExtendedState.
namespace extended {
inline constexpr int kVx = 0;
inline constexpr int kVz = 1;
inline constexpr int kTheta = 2;
inline constexpr int kQ = 3;
inline constexpr int kDelta = 4;
}  // namespace extended

/// Names of the extended-state components, in index order.
inline constexpr const char* kExtendedNames[kExtendedDim] = {"vx", "vz", "theta", "q", "delta"};

/// f(s) of the extended system for vehicle v (thrust v.thrust, may be 0).
ExtendedState extended_drift(const ExtendedState& s, const Vehicle& v);

/// The Lie-bracket matrix at s; columns in the order of the header comment.
ExtendedMatrix lie_bracket_matrix(const ExtendedState& s, const Vehicle& v);

/// The Kalman controllability matrix of the linearization at s (A = df/ds, B = e_5).
ExtendedMatrix kalman_matrix(const ExtendedState& s, const Vehicle& v);

/// Numerical rank: columns scaled to unit norm (zero columns stay zero), then the number
/// of singular values above tolerance * the largest. Column scaling keeps the rank and
/// removes the spread of units (T l / J ~ 131 1/s^2 raised to powers).
int numerical_rank(const Eigen::MatrixXd& m, double tolerance = 1e-9);

/// Singular values of the column-normalized matrix, descending.
Eigen::VectorXd normalized_singular_values(const Eigen::MatrixXd& m);

/// The rows (state coordinates) that no column moves: every entry of the row of the
/// column-normalized matrix at most `tolerance` in magnitude.
std::vector<int> unreached_coordinates(const Eigen::MatrixXd& m, double tolerance = 1e-9);

/// One state's ranks; State and LieMatrix the analysis's types (planar here, spatial in
/// spatial_controllability.h).
template <class State, class LieMatrix>
struct ControllabilityPointT {
  std::string label;
  State s = State::Zero();
  double thrust = 0.0;  ///< N, the T used at this point
  int kalman_rank = 0;
  int lie_rank = 0;
  Eigen::VectorXd kalman_singular_values;  ///< of the column-normalized matrix
  Eigen::VectorXd lie_singular_values;
  std::vector<int> kalman_unreached;  ///< coordinates no Kalman column moves
  std::vector<int> lie_unreached;     ///< coordinates no bracket moves
  LieMatrix lie_matrix;
};
using ControllabilityPoint = ControllabilityPointT<ExtendedState, ExtendedMatrix>;

/// The point at s from its Kalman matrix k and Lie-bracket matrix: ranks, singular values
/// and unreached coordinates by the functions above.
template <class Point>
Point rank_point(const std::string& label, const decltype(Point::s)& s, double thrust,
                 const Eigen::MatrixXd& k, const decltype(Point::lie_matrix)& lie) {
  Point p;
  p.label = label;
  p.s = s;
  p.thrust = thrust;
  p.lie_matrix = lie;
  p.kalman_rank = numerical_rank(k);
  p.lie_rank = numerical_rank(lie);
  p.kalman_singular_values = normalized_singular_values(k);
  p.lie_singular_values = normalized_singular_values(lie);
  p.kalman_unreached = unreached_coordinates(k);
  p.lie_unreached = unreached_coordinates(lie);
  return p;
}

struct ControllabilityReport {
  int state_dim = kExtendedDim;
  std::vector<ControllabilityPoint> points;  ///< points[0] is hover (s = 0) at the vehicle's T
  ControllabilityPoint zero_thrust;          ///< hover with T = 0: where the rank must drop
  double thrust_to_weight = 0.0;
  double min_thrust_to_weight = 1.0;         ///< admissible interval (eq. 29), open
  double max_thrust_to_weight = 0.0;
  bool hover_capable = false;                ///< T/W inside the interval
};

/// Ranks at hover, at a few other states (tilted, moving, gimbal at its limit) and at hover
/// with T = 0, plus the admissible T/W interval (1, 1/a(delta_max)) of the thrust-factor model.
ControllabilityReport controllability_report(const Vehicle& v, ThrustFactorModel model);

/// One point of the report.
ControllabilityPoint controllability_at(const std::string& label, const ExtendedState& s,
                                        const Vehicle& v);

}  // namespace unthrottled
