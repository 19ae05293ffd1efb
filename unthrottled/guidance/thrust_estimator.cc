#include "unthrottled/guidance/thrust_estimator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "unthrottled/sim/rk4.h"

namespace unthrottled {
namespace {
constexpr int kVx = 0, kVz = 1, kScale = 2, kAx = 3, kAz = 4;

// A second-order gimbal actuator [angle, rate] driven by the law's command at t0 + tau.
struct CommandedActuator {
  using Vector = Eigen::Vector2d;
  const Actuator& actuator;
  const OscillatoryLaw& law;
  double t0, amplitude, delta_bar;

  Vector derivative(double tau, const Vector& x) const {
    const double command = gimbal_angle(law, amplitude, oscillation_phase_sin(law, t0 + tau), delta_bar);
    return Vector(x[1], actuator_acceleration(actuator, command, x[0], x[1]));
  }
};

}  // namespace

ThrustEstimator::ThrustEstimator(const EstimatorSettings& settings, const OscillatoryLaw& law,
                                 std::optional<Actuator> actuator)
    : settings_(settings), law_(law), actuator_(actuator) {}

double ThrustEstimator::nominal_mass(double t) const {
  return law_.motor ? law_.motor->vehicle_at(law_.vehicle, t).mass : law_.vehicle.mass;
}

Eigen::Vector2d ThrustEstimator::regressor(double t, double h, double amplitude,
                                           double delta_bar) {
  auto command_at = [&](double tau) {
    return gimbal_angle(law_, amplitude, oscillation_phase_sin(law_, t + tau), delta_bar);
  };
  // The gimbal angle at tau = 0, h/2, h: the command, or the model actuator's response over
  // two RK4 half-steps (the flight's actuator state is unknown to the estimator).
  double delta[3] = {command_at(0.0), command_at(0.5 * h), command_at(h)};
  if (actuator_) {
    if (!actuator_started_) {
      actuator_angle_ = delta[0];
      actuator_rate_ = 0.0;
      actuator_started_ = true;
    }
    // The model actuator's [angle, rate] under the command, over one RK4 half-step from tau.
    const CommandedActuator model{*actuator_, law_, t, amplitude, delta_bar};
    auto half_step = [&](double tau) {
      const Eigen::Vector2d x = rk4_step(model, tau, Eigen::Vector2d(actuator_angle_, actuator_rate_), 0.5 * h);
      actuator_angle_ = x[0];
      actuator_rate_ = x[1];
    };
    delta[0] = actuator_angle_;
    half_step(0.0);
    delta[1] = actuator_angle_;
    half_step(0.5 * h);
    delta[2] = actuator_angle_;
  }
  auto f = [&](double tau, double gimbal) {
    const double time = t + tau;
    const double angle = gimbal - (y_[state::kTheta] + y_[state::kQ] * tau);
    const double accel = law_thrust_at(law_, time).thrust / nominal_mass(time);
    return Eigen::Vector2d(accel * std::sin(angle), accel * std::cos(angle));
  };
  return h / 6.0 * (f(0.0, delta[0]) + 4.0 * f(0.5 * h, delta[1]) + f(h, delta[2]));
}

void ThrustEstimator::measure(double t, const State& y) {
  const Eigen::Vector2d v(y[state::kVx], y[state::kVz]);
  const double r2 = settings_.velocity_noise * settings_.velocity_noise;
  if (!started_) {
    s_.setZero();
    s_[kVx] = v[0];
    s_[kVz] = v[1];
    s_[kScale] = initial_scale_;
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
  if (have_command_) {
    window_phi_ += phi_;
    window_h_ += h_;
    ++window_steps_;
    have_command_ = false;
  }
  t_ = t;
  y_ = y;
  if (steps_per_window_ == 0 || window_steps_ < steps_per_window_) return;
  // Propagate over the window just flown, then correct with the velocity measured now.
  Matrix f = Matrix::Identity();
  f(kVx, kScale) = window_phi_[0];
  f(kVz, kScale) = window_phi_[1];
  f(kVx, kAx) = window_h_;
  f(kVz, kAz) = window_h_;
  s_ = f * s_;
  s_[kVz] -= law_.vehicle.gravity * window_h_;
  const double m = nominal_mass(t);
  const double vw = settings_.velocity_walk * settings_.velocity_walk;
  Vector q;
  q << vw, vw, settings_.thrust_scale_walk * settings_.thrust_scale_walk,
      std::pow(settings_.force_walk / m, 2), std::pow(settings_.force_walk / m, 2);
  p_ = f * p_ * f.transpose();
  p_.diagonal() += window_h_ * q;
  window_phi_.setZero();
  window_h_ = 0.0;
  window_steps_ = 0;
  // Correction with H = [I2 0]: the gain is P H^T (H P H^T + R)^-1.
  const Eigen::Matrix2d innovation_cov = p_.topLeftCorner<2, 2>() + r2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, kDim, 2> gain = p_.leftCols<2>() * innovation_cov.inverse();
  s_ += gain * (v - s_.head<2>());
  const Matrix ikh = Matrix::Identity() - gain * Eigen::Matrix<double, 2, kDim>::Identity();
  p_ = ikh * p_ * ikh.transpose() + r2 * gain * gain.transpose();  // Joseph form
}

void ThrustEstimator::relight(double ignition_time, double thrust_scale) {
  if (!law_.motor) return;
  law_.motor = std::make_shared<const Motor>(law_.motor->with_ignition_time(ignition_time));
  initial_scale_ = thrust_scale;
  started_ = false;
  have_command_ = false;
  window_phi_.setZero();
  window_h_ = 0.0;
  window_steps_ = 0;
}

Eigen::Vector2d ThrustEstimator::velocity() const {
  Eigen::Vector2d v = s_.head<2>() + s_[kScale] * window_phi_ + window_h_ * s_.tail<2>();
  v[1] -= law_.vehicle.gravity * window_h_;
  return v;
}

void ThrustEstimator::command(double h, double amplitude, double delta_bar) {
  if (steps_per_window_ == 0)
    steps_per_window_ = std::max(1, static_cast<int>(std::lround(2.0 * M_PI / law_.omega / h)));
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
