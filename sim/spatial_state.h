// State and input layout of the spatial lander (docs/model.md, "The spatial lander").
// x = [p (3), v (3), q (4), w (3)]: inertial position and velocity (m, m/s; z up), the
// attitude as a unit quaternion q = [qw, qx, qy, qz] (scalar first) rotating body vectors
// into the inertial frame, and the body rates w (rad/s, body axes; z_b is the roll axis,
// the nozzle at -l z_b). Averaged inputs u = [delta_bar_1, delta_bar_2, dT, tau_roll]: the
// mean gimbal angles about body x (outer) and y (inner), rad, the mean thrust increment, N,
// and the roll actuator's torque, N m (0 without a roll actuator).
#pragma once

#include <Eigen/Core>

namespace unthrottled::spatial {

inline constexpr int kStateDim = 13;
inline constexpr int kGimbalDim = 2;
inline constexpr int kInputDim = 4;
/// The law's error coordinates: p (3), v (3), tilt (2), roll, tilt rates (2), roll rate.
inline constexpr int kErrorDim = 12;

template <typename Scalar>
using StateT = Eigen::Matrix<Scalar, kStateDim, 1>;
template <typename Scalar>
using InputT = Eigen::Matrix<Scalar, kInputDim, 1>;
template <typename Scalar>
using GimbalT = Eigen::Matrix<Scalar, kGimbalDim, 1>;

using State = StateT<double>;
using Input = InputT<double>;
using Gimbal = GimbalT<double>;
using Error = Eigen::Matrix<double, kErrorDim, 1>;
using StateMatrix = Eigen::Matrix<double, kStateDim, kStateDim>;
using InputMatrix = Eigen::Matrix<double, kStateDim, kInputDim>;
using ErrorMatrix = Eigen::Matrix<double, kErrorDim, kErrorDim>;
using ErrorInputMatrix = Eigen::Matrix<double, kErrorDim, kInputDim>;
/// The law's gains: rows the inputs, columns the error coordinates.
using GainMatrix = Eigen::Matrix<double, kInputDim, kErrorDim, Eigen::RowMajor>;

/// Indices into State.
namespace state {
inline constexpr int kPx = 0;
inline constexpr int kPy = 1;
inline constexpr int kPz = 2;
inline constexpr int kVx = 3;
inline constexpr int kVy = 4;
inline constexpr int kVz = 5;
inline constexpr int kQw = 6;
inline constexpr int kQx = 7;
inline constexpr int kQy = 8;
inline constexpr int kQz = 9;
inline constexpr int kWx = 10;
inline constexpr int kWy = 11;
inline constexpr int kWz = 12;
/// With the second-order actuators the state grows by both gimbal angles and their rates.
inline constexpr int kDelta1Act = 13;
inline constexpr int kDelta2Act = 14;
inline constexpr int kDelta1ActRate = 15;
inline constexpr int kDelta2ActRate = 16;
}  // namespace state

/// Indices into Input (and the rows of GainMatrix).
namespace input {
inline constexpr int kDeltaBar1 = 0;
inline constexpr int kDeltaBar2 = 1;
inline constexpr int kThrustIncrement = 2;
inline constexpr int kRollTorque = 3;
}  // namespace input

/// Indices into the error coordinates (sim/attitude.h: reduced_coordinates).
namespace error {
inline constexpr int kPx = 0;      ///< position, m (3)
inline constexpr int kVx = 3;      ///< velocity, m/s (3)
inline constexpr int kTiltX = 6;   ///< tilt vector s, rad (2): axis * angle of the swing
inline constexpr int kTiltY = 7;
inline constexpr int kRoll = 8;    ///< roll (twist about z_b), rad
inline constexpr int kTiltRateX = 9;   ///< inertial angular rate about x and y, rad/s
inline constexpr int kTiltRateY = 10;
inline constexpr int kRollRate = 11;   ///< body rate about z_b, rad/s
}  // namespace error

/// Names of the state components, in index order, as used in files.
inline constexpr const char* kStateNames[kStateDim] = {"px", "py", "pz", "vx", "vy", "vz", "qw",
                                                      "qx", "qy", "qz", "wx", "wy", "wz"};

}  // namespace unthrottled::spatial
