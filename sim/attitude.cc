#include "unthrottled/sim/attitude.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::remainder(a, two_pi);  // in [-pi, pi]
  return a == -std::numbers::pi ? std::numbers::pi : a;
}

Eigen::Quaterniond quaternion_of(const State& x) {
  return Eigen::Quaterniond(x[state::kQw], x[state::kQx], x[state::kQy], x[state::kQz])
      .normalized();
}

// The swing of body axis b = R e_z: its tilt vector s and its quaternion.
struct Swing {
  Eigen::Vector2d tilt;
  Eigen::Quaterniond rotation;
};

Swing swing_of(const Eigen::Vector3d& b) {
  // b is a unit vector: no overflow to guard against (std::hypot's care costs ~15 % of a
  // spatial RK4 step, bench_spatial).
  const double horizontal = std::sqrt(b.x() * b.x() + b.y() * b.y());
  const double angle = std::atan2(horizontal, b.z());
  // angle / sin(angle) with sin(angle) = horizontal; its series below 1e-6 (error < 1e-13).
  const double k = horizontal < 1e-6 ? 1.0 + horizontal * horizontal / 6.0 : angle / horizontal;
  Swing swing;
  swing.tilt = Eigen::Vector2d(-k * b.y(), k * b.x());
  // cos and sin of half the angle from cos(angle) = b_z, sin(angle) = horizontal (>= 0).
  const double cos_half = std::sqrt(std::max(0.0, 0.5 * (1.0 + b.z())));
  const double sin_half = std::sqrt(std::max(0.0, 0.5 * (1.0 - b.z())));
  const double axis_scale = horizontal > 0.0 ? sin_half / horizontal : 0.0;
  swing.rotation = Eigen::Quaterniond(cos_half, -b.y() * axis_scale, b.x() * axis_scale, 0.0);
  return swing;
}

}  // namespace

Error reduced_coordinates(const State& x, Eigen::Vector2d* roll_cos_sin) {
  const Eigen::Quaterniond q = quaternion_of(x);
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const Swing swing = swing_of(r.col(2));
  const Eigen::Quaterniond twist = swing.rotation.conjugate() * q;
  const Eigen::Vector3d rate = r * x.segment<3>(state::kWx);
  Error e;
  e.segment<3>(error::kPx) = x.segment<3>(state::kPx);
  e.segment<3>(error::kVx) = x.segment<3>(state::kVx);
  e[error::kTiltX] = swing.tilt.x();
  e[error::kTiltY] = swing.tilt.y();
  e[error::kRoll] = wrap_angle(2.0 * std::atan2(twist.z(), twist.w()));
  if (roll_cos_sin) {  // of psi = 2 atan2(z, w) on the unit twist quaternion
    const double n2 = twist.w() * twist.w() + twist.z() * twist.z();
    *roll_cos_sin = Eigen::Vector2d((twist.w() * twist.w() - twist.z() * twist.z()) / n2,
                                    2.0 * twist.w() * twist.z() / n2);
  }
  e[error::kTiltRateX] = rate.x();
  e[error::kTiltRateY] = rate.y();
  e[error::kRollRate] = x[state::kWz];
  return e;
}

double tilt_angle(const State& x) {
  const Eigen::Vector3d b = quaternion_of(x).toRotationMatrix().col(2);
  return std::atan2(std::hypot(b.x(), b.y()), b.z());
}

Error tracking_error(const Error& reference, const State& x) {
  Error e = reference - reduced_coordinates(x);
  e[error::kRoll] = wrap_angle(e[error::kRoll]);
  return e;
}

Eigen::Vector4d attitude_quaternion(const Eigen::Vector2d& tilt, double roll) {
  const double angle = tilt.norm();
  Eigen::Quaterniond swing = Eigen::Quaterniond::Identity();
  if (angle > 0.0) swing = Eigen::AngleAxisd(angle, Eigen::Vector3d(tilt.x(), tilt.y(), 0.0) / angle);
  const Eigen::Quaterniond q = swing * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

State from_planar(const unthrottled::State& planar) {
  namespace ps = unthrottled::state;
  State x = State::Zero();
  x[state::kPx] = planar[ps::kPx];
  x[state::kPz] = planar[ps::kPz];
  x[state::kVx] = planar[ps::kVx];
  x[state::kVz] = planar[ps::kVz];
  const double half = 0.5 * planar[ps::kTheta];
  x[state::kQw] = std::cos(half);
  x[state::kQy] = -std::sin(half);
  x[state::kWy] = -planar[ps::kQ];
  return x;
}

unthrottled::State to_planar(const State& x) {
  namespace ps = unthrottled::state;
  unthrottled::State planar;
  planar[ps::kPx] = x[state::kPx];
  planar[ps::kPz] = x[state::kPz];
  planar[ps::kVx] = x[state::kVx];
  planar[ps::kVz] = x[state::kVz];
  planar[ps::kTheta] = -2.0 * std::atan2(x[state::kQy], x[state::kQw]);
  planar[ps::kQ] = -x[state::kWy];
  return planar;
}

Error reduced_from_planar(const unthrottled::State& planar) {
  namespace ps = unthrottled::state;
  Error e = Error::Zero();
  e[error::kPx] = planar[ps::kPx];
  e[error::kPx + 2] = planar[ps::kPz];
  e[error::kVx] = planar[ps::kVx];
  e[error::kVx + 2] = planar[ps::kVz];
  e[error::kTiltY] = -planar[ps::kTheta];
  e[error::kTiltRateY] = -planar[ps::kQ];
  return e;
}

State turned_in_body(const State& x, const Eigen::Vector3d& turn) {
  if (turn.squaredNorm() == 0.0) return x;
  const Eigen::Quaterniond q(x[state::kQw], x[state::kQx], x[state::kQy], x[state::kQz]);
  const Eigen::Quaterniond turned =
      (q * Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized()))).normalized();
  State y = x;
  y.segment<4>(state::kQw) << turned.w(), turned.x(), turned.y(), turned.z();
  return y;
}

}  // namespace unthrottled::spatial
