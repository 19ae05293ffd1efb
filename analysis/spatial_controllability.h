// Controllability of the spatial lander with the gimbal angles as states (docs/model.md,
// section 10): extended state s = [v (3), q_v (3), w (3), delta_1, delta_2], where q_v is the
// vector part of the attitude quaternion (q_w = sqrt(1 - |q_v|^2) > 0: a chart about
// upright), inputs the gimbal rates and, with a roll actuator, its torque:
//   s' = f(s) + g_1 delta_1' + g_2 delta_2' (+ g_3 tau_roll),
// f the rows v, q_v, w of sim's spatial full_dynamics (position left out, as in the planar
// analysis), g_i = e_delta_i, g_3 = df/dtau_roll. Brackets and the Kalman matrix by the
// nested automatic differentiation of analysis/lie_brackets.h, never typed-in formulas.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "unthrottled/analysis/controllability.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {

inline constexpr int kExtendedDim = 11;
using ExtendedState = Eigen::Matrix<double, kExtendedDim, 1>;

/// Indices into ExtendedState.
namespace extended {
inline constexpr int kVx = 0;
inline constexpr int kVy = 1;
inline constexpr int kVz = 2;
inline constexpr int kQx = 3;  ///< q_v: about body x, y (tilt) and z (roll); ~ angle / 2
inline constexpr int kQy = 4;
inline constexpr int kQz = 5;
inline constexpr int kWx = 6;  ///< body rates, rad/s
inline constexpr int kWy = 7;
inline constexpr int kWz = 8;
inline constexpr int kDelta1 = 9;
inline constexpr int kDelta2 = 10;
}  // namespace extended

/// Names of the extended-state components, in index order.
inline constexpr const char* kExtendedNames[kExtendedDim] = {
    "vx", "vy", "vz", "qx", "qy", "qz", "wx", "wy", "wz", "delta_1", "delta_2"};

/// The state with velocity `v`, attitude `q` (body to inertial; its vector part is kept, the
/// sign chosen so q_w >= 0), body rates `w` and gimbal angles `delta`.
ExtendedState extended_state(const Eigen::Vector3d& v, const Eigen::Vector4d& q_wxyz,
                             const Eigen::Vector3d& w, const Eigen::Vector2d& delta);

/// f(s) of the extended system for vehicle v (thrust v.thrust, may be 0).
ExtendedState extended_drift(const ExtendedState& s, const Vehicle& v);

/// The Lie-bracket matrix at s, columns in the order of lie_bracket_labels(v.roll_actuator):
/// g1, g2, [f,g1], [f,g2], [f,[f,g1]], [f,[f,g2]], [f,[f,[f,g1]]], [f,[f,[f,g2]]], [[f,g1],g1],
/// [[f,g2],g2], [[f,[f,g1]],[f,[f,g2]]] (the tilt-x/tilt-y bracket: roll),
/// [[f,g1],[f,[f,g2]]] (roll rate when Jx != Jy); with a roll actuator also g3, [f,g3].
Eigen::MatrixXd lie_bracket_matrix(const ExtendedState& s, const Vehicle& v);
std::vector<std::string> lie_bracket_labels(bool roll_actuator);

/// The Kalman matrix [B, AB, ..., A^10 B] of the linearization at s (A = df/ds,
/// B = [g1, g2 (, g3)] at s; column block k is A^k B).
Eigen::MatrixXd kalman_matrix(const ExtendedState& s, const Vehicle& v);

using ControllabilityPoint = ControllabilityPointT<ExtendedState, Eigen::MatrixXd>;

struct ControllabilityReport {
  int state_dim = kExtendedDim;
  int input_dim = 2;          ///< 3 with a roll actuator
  bool roll_actuator = false;
  bool axisymmetric = false;  ///< Jx == Jy: the roll rate is conserved without a roll torque input
  std::vector<ControllabilityPoint> points;  ///< points[0] is hover (s = 0) at the vehicle's T
  ControllabilityPoint zero_thrust;          ///< hover with T = 0: where the rank must drop
  double thrust_to_weight = 0.0;
};

/// One point of the report.
ControllabilityPoint controllability_at(const std::string& label, const ExtendedState& s,
                                        const Vehicle& v);

/// Ranks at hover, at a few other states (tilted, moving and turning, gimbal at its limit)
/// and at hover with T = 0.
ControllabilityReport controllability_report(const Vehicle& v);

}  // namespace unthrottled::spatial
