// The thrust and external force estimate of the spatial lander: the planar estimator's
// filter (thrust_estimator.h) on [vx, vy, vz, k, ax, ay, az], updated once per oscillation
// period Pi from the sensed velocities and the held commands:
//   v(t_j + Pi) = v(t_j) + k Phi_j + Pi a - g Pi e_z,   Phi_j = sum over its steps of phi_k,
//   phi_k = integral over [t_k, t_k + h] of (T_nom / m_nom) R(q(t)) n(delta(t)) dt,
//   delta(t) = limit(oscillating_gimbal(delta_bar_k, A_k, w t)),  q(t) = q_k (x) exp(w_k (t - t_k) / 2),
// phi_k by Simpson's rule at the RK4 stage times (n the nozzle direction, R the sensed
// attitude turned by the sensed body rates). k and F = m_nom a mean what the planar ones
// do. An ideal gimbal only: no actuator model (a gimbal behind an actuator lags its
// command, which the planar estimator models and this one does not). With a solid motor
// (law.motor) T_nom / m_nom is the stretched motor's a(t; s) (stretched_motor.h) and the
// filter also estimates the burn-time stretch s (state [v, k, a, s], the planar estimator's
// extended filter: v += k Phi(s) linearized in s with dPhi/ds); without one the seven states
// are filtered alone.
#pragma once

#include <Eigen/Core>

#include "unthrottled/campaign/spatial_dispersed_loop.h"
#include "unthrottled/controller/spatial_law.h"
#include "unthrottled/guidance/thrust_estimator.h"
#include "unthrottled/sim/spatial_state.h"

namespace unthrottled::spatial {

/// The estimate the spatial planner uses: k and the force F = a m_nom (inertial axes).
struct ForceEstimate {
  double thrust_scale = 1.0;                          ///< k = (T / m) / (T_nom / m_nom)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, inertial axes (for m_nom)
  double thrust_scale_sigma = 0.0;                    ///< 1-sigma of k
  /// s, a solid motor's burn time over the nominal one (1 without a motor)
  double burn_time_stretch = 1.0;
  double burn_time_stretch_sigma = 0.0;               ///< 1-sigma of s
};

/// The unit thrust direction in inertial axes tau s after the measurement `y` taken at
/// flight time t, for the command `held`: R(q(t + tau)) n(delta(t + tau)), the attitude
/// turned by the sensed body rates, delta the limited oscillating gimbal of `law`.
Eigen::Vector3d thrust_direction(const Law& law, double t, const State& y, double tau, const HeldCommand& held);

class ThrustEstimator {
 public:
  static constexpr int kDim = 8;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  /// `law` is the nominal law (its T or motor, the vehicle's mass and gimbal limit, w,
  /// oscillation).
  ThrustEstimator(const EstimatorSettings& settings, const Law& law);

  /// The measurement y at step start t: the first call initializes the velocities; each
  /// later one adds the previous step's regressor to the window and, at a window's end,
  /// propagates and corrects.
  void measure(double t, const State& y);
  /// The command held from the last measurement's time over the next step of h.
  void command(double h, const HeldCommand& held);

  /// A solid motor found lit at `ignition_time` (flight time) with thrust scale
  /// `thrust_scale`: as the planar estimator's relight.
  void relight(double ignition_time, double thrust_scale);

  /// The estimate, the force for the nominal mass at the last measurement.
  ForceEstimate estimate() const;
  /// The velocities at the last measurement, m/s: the filtered ones at the last window's
  /// end, propagated with the estimate over the steps flown since.
  Eigen::Vector3d velocity() const;
  bool started() const { return started_; }

 private:
  Eigen::Vector3d regressor(double h, const HeldCommand& held, Eigen::Vector3d* phi_ds) const;
  /// The model's mass at t, kg: the nominal one, with a motor at the stretched time.
  double nominal_mass(double t) const;

  EstimatorSettings settings_;
  Law law_;
  unthrottled::Vehicle motor_vehicle_;  ///< the loaded mass, as the motor's samples take it
  double initial_scale_ = 1.0;          ///< k at the (re)start
  Vector s_ = Vector::Zero();
  Matrix p_ = Matrix::Zero();
  bool started_ = false;
  double t_ = 0.0;
  State y_ = State::Zero();
  bool have_command_ = false;
  double h_ = 0.0;
  Eigen::Vector3d phi_ = Eigen::Vector3d::Zero();  ///< of the step being flown
  Eigen::Vector3d phi_ds_ = Eigen::Vector3d::Zero();  ///< its derivative in s
  int window_steps_ = 0;
  int steps_per_window_ = 0;  ///< whole steps nearest to one period (set at the first command)
  double window_h_ = 0.0;
  Eigen::Vector3d window_phi_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d window_phi_ds_ = Eigen::Vector3d::Zero();
};

}  // namespace unthrottled::spatial
