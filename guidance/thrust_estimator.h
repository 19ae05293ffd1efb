// Online estimation of what a plan cannot know in advance: the thrust the motor actually
// delivers (as a scale k on the law's nominal T or T(t), per unit of nominal mass) and a
// constant external force (wind, and what a gimbal misalignment adds sideways), and for a
// solid motor the stretch of its burn time, from the measured velocities and the commanded
// gimbal angles.
//
// A linear Kalman filter on [vx, vz, k, ax, az] (ax, az = F / m), updated once per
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
//
// With a solid motor the filter also estimates the burn-time stretch s of its curve (an
// extended Kalman filter, state [vx, vz, k, ax, az, s]; the motor model in
// stretched_motor.h, shared with the spatial estimator): the motor as the dispersion draws
// it (sim/motor.h `disperse`), T(tau) = (k / s) T_nom(tau / s), m(tau) = m_nom(tau / s),
// tau = t - t_ign, so the thrust acceleration is
//   a(t; k, s) = k g(t_ign + tau / s) / s,   g = T_nom / m_nom,
//   da/ds = -k (g + g' tau / s) / s^2,        g' = (T_nom' m_nom - T_nom m_nom') / m_nom^2,
// and the window's propagation v += k Phi(s) is linearized in s with dPhi/ds (Simpson's
// rule on da/ds, as phi on a). Over a flat stretch of the curve k and s trade against each
// other (a ~ k / s); they separate where T_nom bends: its ripples and the tail that falls
// from tau ~1.8 s on (G25), which a stretch moves in time (the rise is over by the time the
// filter restarts at the ignition fit). Without a motor s stays at 1 (no regressor), and
// the other five states are filtered with the same arithmetic as without it.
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
  /// prior 1-sigma of a solid motor's burn-time stretch s, - (the default: the default
  /// dispersion's, campaign/dispersions.h)
  double burn_time_stretch_sigma = 0.02;
};

/// The estimate the planner uses: k and the force F = a m_nom.
struct ModelEstimate {
  double thrust_scale = 1.0;                          ///< k = (T / m) / (T_nom / m_nom)
  Eigen::Vector2d force = Eigen::Vector2d::Zero();   ///< N, along x and z (for m_nom)
  double thrust_scale_sigma = 0.0;                    ///< 1-sigma of k
  /// s, a solid motor's burn time over the nominal one (1 without a motor): the motor is
  /// disperse(curve, {k, s}) lit at the estimated ignition
  double burn_time_stretch = 1.0;
  double burn_time_stretch_sigma = 0.0;               ///< 1-sigma of s
};

class ThrustEstimator {
 public:
  static constexpr int kDim = 6;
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
  /// on, and the filter starts afresh at the next measurement with k = thrust_scale and
  /// s = 1 (prior sigmas as configured); the windows before it mixed the coast with the burn.
  void relight(double ignition_time, double thrust_scale);

  /// The estimate, with the force for the nominal mass at time t.
  ModelEstimate estimate(double t) const;
  /// The velocities (vx, vz) at the last measurement, m/s: the filtered ones at the last
  /// window's end, propagated with the estimate over the steps flown since.
  Eigen::Vector2d velocity() const;
  bool started() const { return started_; }

 private:
  /// The thrust acceleration a(t; 1, s) of the model at the current s (k = 1) and da/ds.
  struct ThrustAcceleration {
    double accel = 0.0;     ///< m/s^2
    double accel_ds = 0.0;  ///< m/s^2 per unit of s
  };
  /// phi over [t, t + h] for the held command and the measured attitude, and its
  /// derivative in s (*phi_ds); advances the model actuator over the step.
  Eigen::Vector2d regressor(double t, double h, double amplitude, double delta_bar,
                            Eigen::Vector2d* phi_ds);
  ThrustAcceleration thrust_acceleration(double t) const;
  /// The model's mass at t, kg: the nominal one, with a motor at the stretched time.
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
  Eigen::Vector2d phi_ds_ = Eigen::Vector2d::Zero();  ///< its derivative in s
  // The window since the last update: its steps, duration and summed regressor.
  int window_steps_ = 0;
  int steps_per_window_ = 0;  ///< whole steps nearest to one period (set at the first command)
  double window_h_ = 0.0;
  Eigen::Vector2d window_phi_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d window_phi_ds_ = Eigen::Vector2d::Zero();
};

}  // namespace unthrottled
