#include "unthrottled/guidance/spatial_thrust_estimator.h"

#include <algorithm>
#include <cmath>

#include "unthrottled/guidance/stretched_motor.h"
#include "unthrottled/guidance/velocity_kalman.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {
constexpr int kV = 0, kScale = 3, kA = 4, kStretch = 7;  // [v (3), k, a (3), s]
}  // namespace

Eigen::Vector3d thrust_direction(const Law& law, double t, const State& y, double tau, const HeldCommand& held) {
  const Gimbal delta = limit_gimbal(
      law.vehicle, oscillating_gimbal(law.oscillation, held.delta_bar, held.amplitude, oscillation_phase(law, t + tau)));
  const State turned = turned_in_body(y, tau * y.segment<3>(state::kWx));
  return body_to_inertial<double>(turned) * nozzle_direction<double>(delta);
}

ThrustEstimator::ThrustEstimator(const EstimatorSettings& settings, const Law& law)
    : settings_(settings), law_(law) {
  motor_vehicle_.mass = law.vehicle.mass;
  motor_vehicle_.inertia = law.vehicle.inertia[1];
  motor_vehicle_.gravity = law.vehicle.gravity;
}

double ThrustEstimator::nominal_mass(double t) const {
  if (!law_.motor) return law_.vehicle.mass;
  return stretched_mass(*law_.motor, motor_vehicle_, t, s_[kStretch]);
}

Eigen::Vector3d ThrustEstimator::regressor(double h, const HeldCommand& held, Eigen::Vector3d* phi_ds) const {
  const double accel = law_.vehicle.thrust / law_.vehicle.mass;
  Eigen::Vector3d f[3], f_ds[3];
  for (int i = 0; i < 3; ++i) {
    const double tau = 0.5 * h * i;
    const Eigen::Vector3d n = thrust_direction(law_, t_, y_, tau, held);
    if (law_.motor) {
      const StretchedThrust a = stretched_thrust(*law_.motor, motor_vehicle_, t_ + tau, s_[kStretch]);
      f[i] = a.accel * n;
      f_ds[i] = a.accel_ds * n;
    } else {
      f[i] = accel * n;
      f_ds[i].setZero();
    }
  }
  *phi_ds = h / 6.0 * (f_ds[0] + 4.0 * f_ds[1] + f_ds[2]);
  return h / 6.0 * (f[0] + 4.0 * f[1] + f[2]);
}

void ThrustEstimator::measure(double t, const State& y) {
  const Eigen::Vector3d v = y.segment<3>(state::kVx);
  const double r2 = settings_.velocity_noise * settings_.velocity_noise;
  if (!started_) {
    s_.setZero();
    s_.segment<3>(kV) = v;
    s_[kScale] = initial_scale_;
    s_[kStretch] = 1.0;
    p_.setZero();
    p_.diagonal().segment<3>(kV).setConstant(r2);
    p_(kScale, kScale) = settings_.thrust_scale_sigma * settings_.thrust_scale_sigma;
    const double a_sigma = settings_.force_sigma / nominal_mass(t);
    p_.diagonal().segment<3>(kA).setConstant(a_sigma * a_sigma);
    if (law_.motor)
      couple_scale_and_stretch(&p_, kScale, kStretch, initial_scale_,
                               settings_.burn_time_stretch_sigma * settings_.burn_time_stretch_sigma);
    started_ = true;
    t_ = t;
    y_ = y;
    return;
  }
  if (have_command_) {
    window_phi_ += phi_;
    window_phi_ds_ += phi_ds_;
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
  const double m = nominal_mass(t);
  const double vw = settings_.velocity_walk * settings_.velocity_walk;
  const double fw = std::pow(settings_.force_walk / m, 2);
  Vector q;
  q << vw, vw, vw, settings_.thrust_scale_walk * settings_.thrust_scale_walk, fw, fw, fw, 0.0;
  q *= window_h_;
  const double gravity_dv = law_.vehicle.gravity * window_h_;
  // The Jacobian in s of v += k Phi(s) (the mean with f is exact at the current s); without a
  // motor s is not observed and the other seven states are updated alone.
  Matrix jacobian = f;
  jacobian.block<3, 1>(kV, kStretch) = s_[kScale] * window_phi_ds_;
  unthrottled::detail::kalman_window_update_last_optional<kDim, 3>(f, jacobian, q, gravity_dv, v, r2,
                                                                  law_.motor != nullptr, &s_, &p_);
  if (law_.motor) s_[kStretch] = std::clamp(s_[kStretch], kStretchMin, kStretchMax);
  window_phi_.setZero();
  window_phi_ds_.setZero();
  window_h_ = 0.0;
  window_steps_ = 0;
}

void ThrustEstimator::command(double h, const HeldCommand& held) {
  if (steps_per_window_ == 0)
    steps_per_window_ = std::max(1, static_cast<int>(std::lround(2.0 * M_PI / law_.omega / h)));
  phi_ = regressor(h, held, &phi_ds_);
  h_ = h;
  have_command_ = true;
}

void ThrustEstimator::relight(double ignition_time, double thrust_scale) {
  if (!law_.motor) return;
  law_.motor = std::make_shared<const Motor>(law_.motor->with_ignition_time(ignition_time));
  initial_scale_ = thrust_scale;
  started_ = false;
  have_command_ = false;
  window_phi_.setZero();
  window_phi_ds_.setZero();
  window_h_ = 0.0;
  window_steps_ = 0;
}

Eigen::Vector3d ThrustEstimator::velocity() const {
  Eigen::Vector3d v = s_.segment<3>(kV) + s_[kScale] * window_phi_ + window_h_ * s_.segment<3>(kA);
  v[2] -= law_.vehicle.gravity * window_h_;
  return v;
}

ForceEstimate ThrustEstimator::estimate() const {
  ForceEstimate e;
  e.thrust_scale = s_[kScale];
  e.force = nominal_mass(t_) * s_.segment<3>(kA);
  e.thrust_scale_sigma = std::sqrt(std::max(0.0, p_(kScale, kScale)));
  if (law_.motor) {
    e.burn_time_stretch = s_[kStretch];
    e.burn_time_stretch_sigma = std::sqrt(std::max(0.0, p_(kStretch, kStretch)));
  }
  return e;
}

}  // namespace unthrottled::spatial
