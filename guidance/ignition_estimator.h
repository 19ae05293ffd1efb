// When a solid motor actually lit, and how strong it is, from the measured vertical
// velocity of the coast and the first instants of the burn. Before ignition the vehicle
// falls ballistically, vz(t) = v0 - g (t - t0); after it the motor adds
//   vz(t_k) = v0 - g (t_k - t0) + kappa Phi_k(t_ign),
//   Phi_k(t_ign) = sum over steps j < k of h_j (T_nom / m_nom)(t_j + h_j / 2 - t_ign) cos(delta_j - theta_j),
// with the nominal curve T_nom(tau) and mass m_nom(tau) tau s after ignition, delta_j the
// commanded gimbal angle and theta_j the measured attitude at the step's midpoint. For a
// given t_ign the model is linear in (v0, kappa): least squares on every measured vz from
// t_nom - search_span - baseline on; t_ign minimizes the residual over a grid of 2 steps on
// [t_nom - search_span, t_fit], refined by the parabola through the grid minimum and its
// neighbours. The fit runs once, fit_delay after the first measurement that departs from
// the coast by detection_speed (or at t_nom + search_span + fit_delay at the latest).
// kappa is the thrust scale k = (T / m) / (T_nom / m_nom) of the burn's start. Only the
// vertical component of the thrust direction enters (cos(delta - theta) in the plane): the
// spatial guidance feeds it through measure(t, vz) and record_step (spatial_guidance.h).
#pragma once

#include <optional>
#include <vector>

#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

struct IgnitionSettings {
  double search_span = 0.3;       ///< s, ignition searched within +/- this of the commanded one
  double baseline = 0.1;          ///< s of coast before the search window in the fit
  double detection_speed = 0.15;  ///< m/s departure of vz from the coast that means "lit"
  double fit_delay = 0.05;        ///< s of burn measured after the detection before the fit
};

class IgnitionEstimator {
 public:
  /// `law.motor` is the nominal motor lit at the commanded ignition time (required).
  IgnitionEstimator(const OscillatoryLaw& law, const IgnitionSettings& settings = {});
  /// Any model's: `motor` the nominal motor lit at the commanded ignition time, `loaded`
  /// the vehicle at ignition (its mass and gravity are used).
  IgnitionEstimator(const Motor& motor, const Vehicle& loaded, const IgnitionSettings& settings = {});

  /// The measurement at step start t (the fit runs here once its time has come).
  void measure(double t, const State& y);
  /// The same from the sensed vertical velocity alone (m/s).
  void measure(double t, double vz);
  /// The command held from the last measurement over the next step of h (planar law).
  void command(double h, double amplitude, double delta_bar);
  /// The step of h flown from the last measurement, with `vertical` the vertical component
  /// of the thrust's unit direction at its midpoint.
  void record_step(double h, double vertical);

  bool fitted() const { return fitted_; }
  double ignition_time() const { return ignition_time_; }  ///< s, flight time (once fitted)
  double thrust_scale() const { return thrust_scale_; }    ///< kappa (once fitted)

 private:
  struct Step {
    double t = 0.0, h = 0.0;
    double vz = 0.0;      ///< measured at t
    double cosine = 1.0;  ///< cos(delta - theta) at t + h / 2
  };
  /// Residual sum of squares of the (v0, kappa) fit for ignition at t_ign; kappa out.
  double residual(double t_ign, double* kappa) const;
  void fit(double t);

  std::optional<OscillatoryLaw> law_;  ///< the planar law (command)
  Motor motor_;
  Vehicle vehicle_;  ///< loaded, at ignition
  IgnitionSettings settings_;
  double commanded_ = 0.0;  ///< s, the nominal motor's ignition time
  std::vector<Step> steps_;
  State last_ = State::Zero();  ///< planar measurements: the last one
  double last_vz_ = 0.0;
  double last_t_ = 0.0;
  bool have_last_ = false;
  double t0_ = 0.0;  ///< s, the first measurement's time
  double baseline_sum_ = 0.0;  ///< sum of vz + g (t - t0) over the coast before the search
  int baseline_count_ = 0;
  double detected_ = -1.0;     ///< s, first departure from the coast (< 0: none yet)
  bool fitted_ = false;
  double ignition_time_ = 0.0, thrust_scale_ = 1.0;
};

}  // namespace unthrottled
