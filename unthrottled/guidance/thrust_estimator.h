// Online estimation of what a plan cannot know in advance: the thrust the motor actually
// delivers (as a scale k on the law's nominal T or T(t), per unit of nominal mass) and a
// constant external force (wind, and what a gimbal misalignment adds sideways), from the
// measured velocities and the commanded gimbal angles.
//
// A linear Kalman filter on s = [vx, vz, k, ax, az] (ax, az = F / m), updated once per
// oscillation period Pi = 2 pi / w: over the window [t_j, t_j + Pi] of whole control steps
//   v(t_j + Pi) = v(t_j) + k Phi_j + Pi a - g Pi e_z,   Phi_j = sum over its steps of phi_k,
//   phi_k = integral over [t_k, t_k + h] of (T_nom(t) / m_nom(t)) [sin, cos](delta(t) - theta(t)) dt,
//   delta_cmd(t) = clip(A_k sin(w t) + delta_bar_k, +/- delta_max),  theta(t) = theta_k + q_k (t - t_k),
// phi_k by Simpson's rule at the RK4 stage times, from the command held over the step and
// the measured attitude; delta(t) is delta_cmd(t), or, where the gimbal sits behind an
// actuator, the nominal actuator's response to it (integrated by the estimator from rest at
// the first command, as the flight's actuator starts). Both matter behind the actuator
// (50 rad/s, zeta 0.7: the swing lags its command by about 31 deg at 3 Hz, a step of
// delta_bar by about 2 zeta / wn = 28 ms): a fit step by step to the commanded angle gives
// k the in-phase part of the swing's side force (k cos(lag), 0.85 for the truth 1.0); over a
// whole period the swing's phase no longer matters (nor does the measurement delay), but
// without the actuator model the lagged mean angle of a divert reads as a side force of
// -1.5 N and k 0.91 for the truth 0.985. k and a are random walks; the measurement is the
// sensed (vx, vz) at each window's end.
//
// What is estimated: k = (T / m) / (T_nom / m_nom), the truth thrust per unit truth mass
// over the nominal one (thrust deficit and mass excess are not separable from the motion),
// and F = m_nom a, the constant force per nominal mass; the planner's model takes the
// thrust k T_nom and the force F on the nominal mass, which gives the same accelerations.
#pragma once

#include <Eigen/Core>

#include <optional>

#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/actuator.h"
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

  /// `law` is the nominal law (its T or T(t), the vehicle's mass and delta_max, w);
  /// `actuator` the nominal gimbal actuator (empty: the gimbal follows the command).
  ThrustEstimator(const EstimatorSettings& settings, const OscillatoryLaw& law,
                  std::optional<Actuator> actuator = std::nullopt);

  /// The measurement y at step start t. The first call initializes the velocities; each
  /// later one first propagates over the previous step with its command, then corrects.
  void measure(double t, const State& y);
  /// The command held from the last measurement's time t over the next step of h.
  void command(double h, double amplitude, double delta_bar);

  /// A solid motor found lit at `ignition_time` (flight time) with thrust scale
  /// `thrust_scale` (guidance/ignition_estimator.h): the nominal motor is lit there from now
  /// on, and the filter starts afresh at the next measurement with k = thrust_scale (prior
  /// sigma as configured); the windows before it mixed the coast with the burn.
  void relight(double ignition_time, double thrust_scale);

  /// The estimate, with the force for the nominal mass at time t.
  ModelEstimate estimate(double t) const;
  /// The velocities (vx, vz) at the last measurement, m/s: the filtered ones at the last
  /// window's end, propagated with the estimate over the steps flown since.
  Eigen::Vector2d velocity() const;
  bool started() const { return started_; }

 private:
  /// phi over [t, t + h] for the held command and the measured attitude; advances the
  /// model actuator over the step.
  Eigen::Vector2d regressor(double t, double h, double amplitude, double delta_bar);
  double nominal_mass(double t) const;

  EstimatorSettings settings_;
  OscillatoryLaw law_;
  std::optional<Actuator> actuator_;
  bool actuator_started_ = false;
  double actuator_angle_ = 0.0;  ///< rad, the model actuator's gimbal angle at t_
  double actuator_rate_ = 0.0;   ///< rad/s
  double initial_scale_ = 1.0;  ///< k at the (re)start
  Vector s_ = Vector::Zero();
  Matrix p_ = Matrix::Zero();
  bool started_ = false;
  double t_ = 0.0;        ///< time of the last measurement
  State y_ = State::Zero();
  bool have_command_ = false;
  double h_ = 0.0;
  Eigen::Vector2d phi_ = Eigen::Vector2d::Zero();  ///< of the step being flown
  // The window since the last update: its steps, duration and summed regressor.
  int window_steps_ = 0;
  int steps_per_window_ = 0;  ///< whole steps nearest to one period (set at the first command)
  double window_h_ = 0.0;
  Eigen::Vector2d window_phi_ = Eigen::Vector2d::Zero();
};

}  // namespace unthrottled
