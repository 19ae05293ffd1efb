#include "unthrottled/guidance/thrust_estimator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace unthrottled {
namespace {
constexpr int kVx = 0, kVz = 1, kScale = 2, kAx = 3, kAz = 4;
}  // namespace

ThrustEstimator::ThrustEstimator(const EstimatorSettings& settings, const OscillatoryLaw& law)
    : settings_(settings), law_(law) {}

double ThrustEstimator::nominal_mass(double t) const {
  return law_.motor ? law_.motor->vehicle_at(law_.vehicle, t).mass : law_.vehicle.mass;
}

Eigen::Vector2d ThrustEstimator::regressor(double t, double h, double amplitude,
                                           double delta_bar) const {
  auto f = [&](double tau) {
    const double time = t + tau;
    const double delta = gimbal_angle(law_, amplitude, oscillation_phase_sin(law_, time), delta_bar);
    const double angle = delta - (y_[state::kTheta] + y_[state::kQ] * tau);
    const double accel = law_thrust_at(law_, time).thrust / nominal_mass(time);
    return Eigen::Vector2d(accel * std::sin(angle), accel * std::cos(angle));
  };
  return h / 6.0 * (f(0.0) + 4.0 * f(0.5 * h) + f(h));
}

void ThrustEstimator::measure(double t, const State& y) {
  const Eigen::Vector2d v(y[state::kVx], y[state::kVz]);
  const double r2 = settings_.velocity_noise * settings_.velocity_noise;
  if (!started_) {
    s_.setZero();
    s_[kVx] = v[0];
    s_[kVz] = v[1];
    s_[kScale] = 1.0;
    p_.setZero();
    p_(kVx, kVx) = p_(kVz, kVz) = r2;
    p_(kScale, kScale) = settings_.thrust_scale_sigma * settings_.thrust_scale_sigma;
    const double a_sigma = settings_.force_sigma / nominal_mass(t);
    p_(kAx, kAx) = p_(kAz, kAz) = a_sigma * a_sigma;
    started_ = true;
    t_ = t;
    y_ = y;
    return;
  }
  if (have_command_) {  // propagate over the step just flown
    Matrix f = Matrix::Identity();
    f(kVx, kScale) = phi_[0];
    f(kVz, kScale) = phi_[1];
    f(kVx, kAx) = h_;
    f(kVz, kAz) = h_;
    s_ = f * s_;
    s_[kVz] -= law_.vehicle.gravity * h_;
    const double m = nominal_mass(t);
    Vector q;
    q << settings_.velocity_walk * settings_.velocity_walk, settings_.velocity_walk * settings_.velocity_walk,
        settings_.thrust_scale_walk * settings_.thrust_scale_walk,
        std::pow(settings_.force_walk / m, 2), std::pow(settings_.force_walk / m, 2);
    p_ = f * p_ * f.transpose();
    p_.diagonal() += h_ * q;
  }
  // Correction with H = [I2 0]: the gain is P H^T (H P H^T + R)^-1.
  const Eigen::Matrix2d innovation_cov = p_.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, kDim, 2> gain = p_.leftCols<2>() * innovation_cov.inverse();
  s_ += gain * (v - s_.head<2>());
  const Matrix ikh = Matrix::Identity() - gain * Eigen::Matrix<double, 2, kDim>::Identity();
  p_ = ikh * p_ * ikh.transpose() + r2 * gain * gain.transpose();  // Joseph form
  t_ = t;
  y_ = y;
  have_command_ = false;
}

void ThrustEstimator::command(double h, double amplitude, double delta_bar) {
  phi_ = regressor(t_, h, amplitude, delta_bar);
  h_ = h;
  have_command_ = true;
}

ModelEstimate ThrustEstimator::estimate(double t) const {
  ModelEstimate e;
  e.thrust_scale = s_[kScale];
  e.force = nominal_mass(t) * Eigen::Vector2d(s_[kAx], s_[kAz]);
  e.thrust_scale_sigma = std::sqrt(std::max(0.0, p_(kScale, kScale)));
  return e;
}

}  // namespace unthrottled
