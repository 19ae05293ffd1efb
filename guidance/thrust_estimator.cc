#include "unthrottled/guidance/thrust_estimator.h"

#include <algorithm>
#include <cmath>

#include "unthrottled/guidance/stretched_motor.h"
#include "unthrottled/guidance/velocity_kalman.h"
#include "unthrottled/sim/rk4.h"

namespace unthrottled {
namespace {
constexpr int kVx = 0, kVz = 1, kScale = 2, kAx = 3, kAz = 4, kStretch = 5;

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
  if (!law_.motor) return law_.vehicle.mass;
  return stretched_mass(*law_.motor, law_.vehicle, t, s_[kStretch]);
}

ThrustEstimator::ThrustAcceleration ThrustEstimator::thrust_acceleration(double t) const {
  if (!law_.motor) return {law_thrust_at(law_, t).thrust / law_.vehicle.mass, 0.0};
  const StretchedThrust a = stretched_thrust(*law_.motor, law_.vehicle, t, s_[kStretch]);
  return {a.accel, a.accel_ds};
}

Eigen::Vector2d ThrustEstimator::regressor(double t, double h, double amplitude,
                                           double delta_bar, Eigen::Vector2d* phi_ds) {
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
  // The thrust acceleration along the thrust direction (and its s-derivative) at tau.
  Eigen::Vector2d f[3], f_ds[3];
  for (int i = 0; i < 3; ++i) {
    const double tau = 0.5 * h * i;
    const double angle = delta[i] - (y_[state::kTheta] + y_[state::kQ] * tau);
    const Eigen::Vector2d direction(std::sin(angle), std::cos(angle));
    const ThrustAcceleration a = thrust_acceleration(t + tau);
    f[i] = a.accel * direction;
    f_ds[i] = a.accel_ds * direction;
  }
  *phi_ds = h / 6.0 * (f_ds[0] + 4.0 * f_ds[1] + f_ds[2]);
  return h / 6.0 * (f[0] + 4.0 * f[1] + f[2]);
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
    s_[kStretch] = 1.0;
    const double a_sigma = settings_.force_sigma / nominal_mass(t);
    p_(kAx, kAx) = p_(kAz, kAz) = a_sigma * a_sigma;
    const double stretch_var = settings_.burn_time_stretch_sigma * settings_.burn_time_stretch_sigma;
    p_(kStretch, kStretch) = stretch_var;
    if (law_.motor) couple_scale_and_stretch(&p_, kScale, kStretch, initial_scale_, stretch_var);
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
  // Propagate over the window just flown, then correct with the velocity measured now.
  Matrix f = Matrix::Identity();
  f(kVx, kScale) = window_phi_[0];
  f(kVz, kScale) = window_phi_[1];
  f(kVx, kAx) = window_h_;
  f(kVz, kAz) = window_h_;
  // The Jacobian in s of v += k Phi(s) (the mean with f is exact at the current s).
  Matrix jacobian = f;
  jacobian(kVx, kStretch) = s_[kScale] * window_phi_ds_[0];
  jacobian(kVz, kStretch) = s_[kScale] * window_phi_ds_[1];
  const double m = nominal_mass(t);
  const double vw = settings_.velocity_walk * settings_.velocity_walk;
  Vector q;
  q << vw, vw, settings_.thrust_scale_walk * settings_.thrust_scale_walk,
      std::pow(settings_.force_walk / m, 2), std::pow(settings_.force_walk / m, 2), 0.0;
  q *= window_h_;
  const double gravity_dv = law_.vehicle.gravity * window_h_;
  // Without a motor s is not observed: the filter of the other five states alone (the same
  // arithmetic as without the stretch state, so these flights keep their bytes).
  detail::kalman_window_update_last_optional<kDim, 2>(f, jacobian, q, gravity_dv, v, r2, law_.motor != nullptr,
                                                      &s_, &p_);
  window_phi_.setZero();
  window_phi_ds_.setZero();
  window_h_ = 0.0;
  window_steps_ = 0;
  s_[kStretch] = std::clamp(s_[kStretch], kStretchMin, kStretchMax);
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

Eigen::Vector2d ThrustEstimator::velocity() const {
  Eigen::Vector2d v = s_.head<2>() + s_[kScale] * window_phi_ + window_h_ * s_.segment<2>(kAx);
  v[1] -= law_.vehicle.gravity * window_h_;
  return v;
}

void ThrustEstimator::command(double h, double amplitude, double delta_bar) {
  if (steps_per_window_ == 0)
    steps_per_window_ = std::max(1, static_cast<int>(std::lround(2.0 * M_PI / law_.omega / h)));
  phi_ = regressor(t_, h, amplitude, delta_bar, &phi_ds_);
  h_ = h;
  have_command_ = true;
}

ModelEstimate ThrustEstimator::estimate(double t) const {
  ModelEstimate e;
  e.thrust_scale = s_[kScale];
  e.force = nominal_mass(t) * Eigen::Vector2d(s_[kAx], s_[kAz]);
  e.thrust_scale_sigma = std::sqrt(std::max(0.0, p_(kScale, kScale)));
  if (law_.motor) {
    e.burn_time_stretch = s_[kStretch];
    e.burn_time_stretch_sigma = std::sqrt(std::max(0.0, p_(kStretch, kStretch)));
  }
  return e;
}

}  // namespace unthrottled
