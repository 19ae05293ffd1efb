// Online estimation of what a plan cannot know in advance: the thrust the motor actually
// delivers (as a scale k on the law's nominal T or T(t), per unit of nominal mass) and a
// constant external force (wind, and what a gimbal misalignment adds sideways), from the
// measured velocities and the commanded gimbal angles.
//
// A linear Kalman filter on s = [vx, vz, k, ax, az] (ax, az = F / m): over one control
// step [t_k, t_k + h] under the held command (A_k, delta_bar_k)
//   v_{k+1} = v_k + k phi_k + h a - g h e_z,
//   phi_k = integral over the step of (T_nom(t) / m_nom(t)) [sin, cos](delta(t) - theta(t)) dt,
//   delta(t) = clip(A_k sin(w t) + delta_bar_k, +/- delta_max),  theta(t) = theta_k + q_k (t - t_k),
// by Simpson's rule at the RK4 stage times. The regressor follows the oscillation inside
// the step, so the estimate is of the mean thrust over it (the averaging over the period
// happens in the filter), with no thrust-factor model in between. k and a are random
// walks; the measurement is the sensed (vx, vz).
#pragma once

#include <Eigen/Core>

#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

struct EstimatorSettings {
  double thrust_scale_sigma = 0.05;   ///< prior 1-sigma of k, -
  double force_sigma = 0.5;           ///< prior 1-sigma of each force component, N
  double thrust_scale_walk = 0.002;   ///< k random walk, 1/sqrt(s)
  double force_walk = 0.02;           ///< force random walk, N/sqrt(s)
  double velocity_noise = 0.01;       ///< 1-sigma of a velocity measurement, m/s
  double velocity_walk = 0.01;        ///< unmodelled velocity change, m/s/sqrt(s)
};

/// The estimate the planner uses: k and the force F = a m_nom.
struct ModelEstimate {
  double thrust_scale = 1.0;                          ///< k = (T / m) / (T_nom / m_nom)
  Eigen::Vector2d force = Eigen::Vector2d::Zero();   ///< N, along x and z (for m_nom)
  double thrust_scale_sigma = 0.0;                    ///< 1-sigma of k
};

class ThrustEstimator {
 public:
  static constexpr int kDim = 5;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  /// `law` is the nominal law (its T or T(t), the vehicle's mass and delta_max, w).
  ThrustEstimator(const EstimatorSettings& settings, const OscillatoryLaw& law);

  /// The measurement y at step start t. The first call initializes the velocities; each
  /// later one first propagates over the previous step with its command, then corrects.
  void measure(double t, const State& y);
  /// The command held from the last measurement's time t over the next step of h.
  void command(double h, double amplitude, double delta_bar);

  /// The estimate, with the force for the nominal mass at time t.
  ModelEstimate estimate(double t) const;
  /// The filtered velocities (vx, vz), m/s.
  Eigen::Vector2d velocity() const { return s_.head<2>(); }
  bool started() const { return started_; }

 private:
  /// phi over [t, t + h] for the held command and the measured attitude.
  Eigen::Vector2d regressor(double t, double h, double amplitude, double delta_bar) const;
  double nominal_mass(double t) const;

  EstimatorSettings settings_;
  OscillatoryLaw law_;
  Vector s_ = Vector::Zero();
  Matrix p_ = Matrix::Zero();
  bool started_ = false;
  double t_ = 0.0;        ///< time of the last measurement
  State y_ = State::Zero();
  bool have_command_ = false;
  double h_ = 0.0;
  Eigen::Vector2d phi_ = Eigen::Vector2d::Zero();
};

}  // namespace unthrottled
