#include "unthrottled/guidance/spatial_thrust_estimator.h"

#include <algorithm>
#include <cmath>

#include "unthrottled/guidance/velocity_kalman.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {
constexpr int kV = 0, kScale = 3, kA = 4;  // [v (3), k, a (3)]
}  // namespace

ThrustEstimator::ThrustEstimator(const EstimatorSettings& settings, const Law& law)
    : settings_(settings), law_(law) {}

Eigen::Vector3d ThrustEstimator::regressor(double h, const HeldCommand& held) const {
  const double accel = law_.vehicle.thrust / law_.vehicle.mass;
  Eigen::Vector3d f[3];
  for (int i = 0; i < 3; ++i) {
    const double tau = 0.5 * h * i;
    const Gimbal delta = limit_gimbal(
        law_.vehicle, oscillating_gimbal(law_.oscillation, held.delta_bar, held.amplitude,
                                         oscillation_phase(law_, t_ + tau)));
    const State turned = turned_in_body(y_, tau * y_.segment<3>(state::kWx));
    f[i] = accel * (body_to_inertial<double>(turned) * nozzle_direction<double>(delta));
  }
  return h / 6.0 * (f[0] + 4.0 * f[1] + f[2]);
}

void ThrustEstimator::measure(double t, const State& y) {
  const Eigen::Vector3d v = y.segment<3>(state::kVx);
  const double r2 = settings_.velocity_noise * settings_.velocity_noise;
  if (!started_) {
    s_.setZero();
    s_.segment<3>(kV) = v;
    s_[kScale] = 1.0;
    p_.setZero();
    p_.diagonal().segment<3>(kV).setConstant(r2);
    p_(kScale, kScale) = settings_.thrust_scale_sigma * settings_.thrust_scale_sigma;
    const double a_sigma = settings_.force_sigma / law_.vehicle.mass;
    p_.diagonal().segment<3>(kA).setConstant(a_sigma * a_sigma);
    started_ = true;
    t_ = t;
    y_ = y;
    return;
  }
  if (have_command_) {
    window_phi_ += phi_;
    window_h_ += h_;
    ++window_steps_;
    have_command_ = false;
  }
  t_ = t;
  y_ = y;
  if (steps_per_window_ == 0 || window_steps_ < steps_per_window_) return;
  Matrix f = Matrix::Identity();
  f.block<3, 1>(kV, kScale) = window_phi_;
  f.block<3, 3>(kV, kA) = window_h_ * Eigen::Matrix3d::Identity();
  const double vw = settings_.velocity_walk * settings_.velocity_walk;
  const double fw = std::pow(settings_.force_walk / law_.vehicle.mass, 2);
  Vector q;
  q << vw, vw, vw, settings_.thrust_scale_walk * settings_.thrust_scale_walk, fw, fw, fw;
  q *= window_h_;
  unthrottled::detail::kalman_window_update<kDim, 3>(f, f, q, law_.vehicle.gravity * window_h_, v, r2,
                                                     &s_, &p_);
  window_phi_.setZero();
  window_h_ = 0.0;
  window_steps_ = 0;
}

void ThrustEstimator::command(double h, const HeldCommand& held) {
  if (steps_per_window_ == 0)
    steps_per_window_ = std::max(1, static_cast<int>(std::lround(2.0 * M_PI / law_.omega / h)));
  phi_ = regressor(h, held);
  h_ = h;
  have_command_ = true;
}

Eigen::Vector3d ThrustEstimator::velocity() const {
  Eigen::Vector3d v = s_.segment<3>(kV) + s_[kScale] * window_phi_ + window_h_ * s_.segment<3>(kA);
  v[2] -= law_.vehicle.gravity * window_h_;
  return v;
}

ForceEstimate ThrustEstimator::estimate() const {
  ForceEstimate e;
  e.thrust_scale = s_[kScale];
  e.force = law_.vehicle.mass * s_.segment<3>(kA);
  e.thrust_scale_sigma = std::sqrt(std::max(0.0, p_(kScale, kScale)));
  return e;
}

}  // namespace unthrottled::spatial
