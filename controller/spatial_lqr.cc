#include "unthrottled/controller/spatial_lqr.h"

#include <stdexcept>

#include <Eigen/Geometry>

#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {

void hover_linearization(const Vehicle& v, ErrorMatrix* a, ErrorInputMatrix* b) {
  const double g = v.gravity;              // mean thrust / m at hover
  const double torque = v.lever_arm * v.weight();  // l T_mean at hover
  a->setZero();
  b->setZero();
  for (int i = 0; i < 3; ++i) (*a)(error::kPx + i, error::kVx + i) = 1.0;
  (*a)(error::kVx, error::kTiltY) = g;       // thrust tilted by s_y pushes +x
  (*a)(error::kVx + 1, error::kTiltX) = -g;  // by s_x, -y
  (*a)(error::kTiltX, error::kTiltRateX) = 1.0;
  (*a)(error::kTiltY, error::kTiltRateY) = 1.0;
  (*a)(error::kRoll, error::kRollRate) = 1.0;
  (*b)(error::kVx, input::kDeltaBar2) = g;
  (*b)(error::kVx + 1, input::kDeltaBar1) = -g;
  (*b)(error::kVx + 2, input::kThrustIncrement) = 1.0 / v.mass;
  (*b)(error::kTiltRateX, input::kDeltaBar1) = -torque / v.inertia[0];
  (*b)(error::kTiltRateY, input::kDeltaBar2) = -torque / v.inertia[1];
  (*b)(error::kRollRate, input::kRollTorque) = 1.0 / v.inertia[2];
}

std::vector<int> controlled_coordinates(const Vehicle& v) {
  std::vector<int> out;
  for (int i = 0; i < kErrorDim; ++i)
    if (v.roll_actuator || (i != error::kRoll && i != error::kRollRate)) out.push_back(i);
  return out;
}

std::vector<int> controlled_inputs(const Vehicle& v) {
  std::vector<int> out;
  for (int i = 0; i < kInputDim; ++i)
    if (v.roll_actuator || i != input::kRollTorque) out.push_back(i);
  return out;
}

LqrResult hover_lqr(const Vehicle& v, const Error& q_diag, const Input& r_diag) {
  ErrorMatrix a;
  ErrorInputMatrix b;
  hover_linearization(v, &a, &b);
  const std::vector<int> rows = controlled_coordinates(v), cols = controlled_inputs(v);
  const Eigen::MatrixXd q = q_diag(rows).asDiagonal().toDenseMatrix();
  const Eigen::MatrixXd r = r_diag(cols).asDiagonal().toDenseMatrix();
  return linear_quadratic_regulator(a(rows, rows), b(rows, cols), q, r);
}

GainMatrix gain_matrix(const Vehicle& v, const LqrResult& lqr) {
  const std::vector<int> rows = controlled_coordinates(v), cols = controlled_inputs(v);
  if (lqr.K.rows() != static_cast<Eigen::Index>(cols.size()) ||
      lqr.K.cols() != static_cast<Eigen::Index>(rows.size()))
    throw std::invalid_argument("spatial gain_matrix: K does not match the controlled coordinates");
  GainMatrix k = GainMatrix::Zero();
  for (size_t i = 0; i < cols.size(); ++i)
    for (size_t j = 0; j < rows.size(); ++j) k(cols[i], rows[j]) = lqr.K(i, j);
  return k;
}

GainMatrix gains_from_planar(const unthrottled::GainMatrix& planar) {
  namespace ps = unthrottled::state;
  GainMatrix k = GainMatrix::Zero();
  for (int row = 0; row < unthrottled::kInputDim; ++row) {
    const int srow = row == unthrottled::input::kDeltaBar ? input::kDeltaBar2 : input::kThrustIncrement;
    k(srow, error::kPx) = planar(row, ps::kPx);
    k(srow, error::kPx + 2) = planar(row, ps::kPz);
    k(srow, error::kVx) = planar(row, ps::kVx);
    k(srow, error::kVx + 2) = planar(row, ps::kVz);
    k(srow, error::kTiltY) = -planar(row, ps::kTheta);
    k(srow, error::kTiltRateY) = -planar(row, ps::kQ);
  }
  k(input::kDeltaBar1, error::kPx + 1) = -k(input::kDeltaBar2, error::kPx);
  k(input::kDeltaBar1, error::kVx + 1) = -k(input::kDeltaBar2, error::kVx);
  k(input::kDeltaBar1, error::kTiltX) = k(input::kDeltaBar2, error::kTiltY);
  k(input::kDeltaBar1, error::kTiltRateX) = k(input::kDeltaBar2, error::kTiltRateY);
  return k;
}

unthrottled::GainMatrix planar_gains(const GainMatrix& k, Oscillation oscillation) {
  namespace ps = unthrottled::state;
  if (oscillation == Oscillation::kConical)
    throw std::logic_error("planar_gains: the conical oscillation swings the body in both planes");
  const bool inner = oscillation == Oscillation::kInnerAxis;
  // The outer axis's plane: py plays -px (delta_bar_1 pushes -y), tilt_x plays -theta.
  const int y = inner ? 0 : 1;
  const double side = inner ? 1.0 : -1.0;
  unthrottled::GainMatrix planar;
  for (int row = 0; row < unthrottled::kInputDim; ++row) {
    const bool delta = row == unthrottled::input::kDeltaBar;
    const int srow = delta ? (inner ? input::kDeltaBar2 : input::kDeltaBar1) : input::kThrustIncrement;
    const double lateral = delta ? side : 1.0;  // the dT row sees y with the sign of x
    planar(row, ps::kPx) = lateral * k(srow, error::kPx + y);
    planar(row, ps::kPz) = k(srow, error::kPx + 2);
    planar(row, ps::kVx) = lateral * k(srow, error::kVx + y);
    planar(row, ps::kVz) = k(srow, error::kVx + 2);
    planar(row, ps::kTheta) = -k(srow, inner ? error::kTiltY : error::kTiltX);
    planar(row, ps::kQ) = -k(srow, inner ? error::kTiltRateY : error::kTiltRateX);
  }
  return planar;
}

State state_of(const Error& r) {
  State x = State::Zero();
  x.segment<3>(state::kPx) = r.segment<3>(error::kPx);
  x.segment<3>(state::kVx) = r.segment<3>(error::kVx);
  const Eigen::Vector4d q = attitude_quaternion(Eigen::Vector2d(r[error::kTiltX], r[error::kTiltY]), r[error::kRoll]);
  x.segment<4>(state::kQw) = q;
  const Eigen::Matrix3d rot = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  // w = R^T Omega with Omega_x, Omega_y given and Omega_z fixed by w_z.
  const double ox = r[error::kTiltRateX], oy = r[error::kTiltRateY];
  const double oz = (r[error::kRollRate] - rot(0, 2) * ox - rot(1, 2) * oy) / rot(2, 2);
  x.segment<3>(state::kWx) = rot.transpose() * Eigen::Vector3d(ox, oy, oz);
  return x;
}

}  // namespace unthrottled::spatial
