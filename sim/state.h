// State and input layout of the planar lander (paper eq. 12 and 35).
// x = [px, pz, vx, vz, theta, q] in m, m, m/s, m/s, rad, rad/s; x horizontal, z up.
// Averaged inputs u = [delta_bar, dT]: mean gimbal angle (rad) and mean thrust increment (N).
#pragma once

#include <Eigen/Core>

namespace unthrottled {

inline constexpr int kStateDim = 6;
inline constexpr int kInputDim = 2;

template <typename Scalar>
using StateT = Eigen::Matrix<Scalar, kStateDim, 1>;
template <typename Scalar>
using InputT = Eigen::Matrix<Scalar, kInputDim, 1>;

using State = StateT<double>;
using Input = InputT<double>;
using StateMatrix = Eigen::Matrix<double, kStateDim, kStateDim>;
using InputMatrix = Eigen::Matrix<double, kStateDim, kInputDim>;
using GainMatrix = Eigen::Matrix<double, kInputDim, kStateDim, Eigen::RowMajor>;  // rows: inputs

/// Indices into State.
namespace state {
inline constexpr int kPx = 0;
inline constexpr int kPz = 1;
inline constexpr int kVx = 2;
inline constexpr int kVz = 3;
inline constexpr int kTheta = 4;
inline constexpr int kQ = 5;
/// With the second-order actuator the state grows by the gimbal angle and its rate.
inline constexpr int kDeltaAct = 6;
inline constexpr int kDeltaActRate = 7;
}  // namespace state

/// Indices into Input.
namespace input {
inline constexpr int kDeltaBar = 0;
inline constexpr int kThrustIncrement = 1;
}  // namespace input

/// Names of the state components, in index order, as used in files.
inline constexpr const char* kStateNames[kStateDim] = {"px", "pz", "vx", "vz", "theta", "q"};

}  // namespace unthrottled
