// The oscillatory-TVC control law (paper eqs. 41-46): state feedback on the averaged model
// picks a mean gimbal angle and a mean thrust increment; the increment is realized by a
// sinusoidal gimbal oscillation of amplitude A(dT) at frequency nu around the mean angle.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// Parameters of the law. `vehicle` is the law's nominal model (thrust, limits); with a
/// `motor` the nominal thrust is the motor's T(t) instead of vehicle.thrust.
struct OscillatoryLaw {
  Vehicle vehicle;
  GainMatrix gains = GainMatrix::Zero();  ///< row input::kDeltaBar: K_delta, row kThrustIncrement: K_dT
  double omega = 2.0 * 3.141592653589793 * 3.0;  ///< w = 2 pi nu, rad/s
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;
  /// dT_min (eq. 27) cached by make_oscillatory_law; NaN means "compute when needed".
  double thrust_increment_min = std::numeric_limits<double>::quiet_NaN();
  std::shared_ptr<const Motor> motor;  ///< set: nominal thrust T(t) of a solid motor
  /// false: a plain TVC law that cannot modulate thrust (A = 0, dT = 0), for comparisons.
  bool thrust_modulation = true;
};

/// The nominal thrust the law assumes at one time and the least dT it can realize there.
struct LawThrust {
  double thrust = 0.0;                ///< N
  double thrust_increment_min = 0.0;  ///< N, <= 0 (0 without thrust modulation)
};

/// The thrust half of the law, the same for every lander model (eqs. 43-44): dT_cmd =
/// sat(dT_raw) to [dT_min, 0] and the amplitude A(dT_cmd) that realizes it.
struct ThrustCommand {
  double thrust_increment = 0.0;  ///< dT_cmd, N
  double amplitude = 0.0;         ///< A(dT_cmd), rad
  bool saturated = false;         ///< dT_raw was outside [dT_min, 0]
};

/// ThrustCommand of a raw increment `thrust_increment` (N) at nominal thrust `thrust`.
/// Defined below, inline: it runs in every RK4 stage.
inline ThrustCommand thrust_command(double thrust_increment, const LawThrust& thrust,
                                    ThrustFactorModel model);

/// LawThrust at time t: the motor's T(t) when the law has one, else vehicle.thrust.
LawThrust law_thrust_at(const OscillatoryLaw& law, double t);

/// The law for `vehicle` at nu_hz (Hz) with gains K, its dT_min precomputed.
OscillatoryLaw make_oscillatory_law(const Vehicle& vehicle, const GainMatrix& gains, double nu_hz,
                                    ThrustFactorModel model);

/// What the law tracks: a state and the feed-forward averaged input [delta_bar, dT].
struct Reference {
  State x = State::Zero();
  Input u = Input::Zero();
};

/// Regulation to a setpoint with the hover feed-forward u = [0, m g - T] (eq. 43).
Reference hover_reference(const Vehicle& v, const State& setpoint);

/// One evaluation of the law.
struct GimbalCommand {
  double delta = 0.0;             ///< gimbal angle, rad, within +/- delta_max (eq. 46)
  double delta_bar = 0.0;         ///< state-feedback mean angle delta_sf, rad (eq. 45)
  double thrust_increment = 0.0;  ///< dT_cmd, N, saturated to [dT_min, 0] (eq. 43)
  double amplitude = 0.0;         ///< A(dT_cmd), rad (eq. 44)
  bool delta_limited = false;     ///< delta was clipped to +/- delta_max
  bool thrust_increment_saturated = false;
};

/// The law at time t (s) and state x: e = x_ref - x, dT_cmd = sat(dT_ref + K_dT e),
/// A = A(dT_cmd), delta = clip(A sin(w t) + delta_bar_ref + K_delta e, +/- delta_max).
GimbalCommand oscillatory_tvc(const OscillatoryLaw& law, double t, const State& x,
                              const Reference& ref);

/// sin(w t), with w t reduced to one period first (cheaper and as accurate for long t).
double oscillation_phase_sin(const OscillatoryLaw& law, double t);

/// The phase a closed loop's RK4 stages share (controller/closed_loop.h, SharedPhaseSteps):
/// sin(w t) for the planar law.
inline double oscillation_phase(const OscillatoryLaw& law, double t) {
  return oscillation_phase_sin(law, t);
}

/// The same law given sin(w t) instead of t (for integrators that share the phase), with
/// gains K in place of law.gains (a time-varying schedule) and the nominal thrust `thrust`
/// (law_thrust_at(law, t)). Defined below, inline: it runs in every RK4 stage, and
/// inlining lets a step share the vehicle's constant factors.
inline GimbalCommand oscillatory_tvc_at_phase(const OscillatoryLaw& law, const GainMatrix& K,
                                              double sin_phase, const State& x,
                                              const Reference& ref, const LawThrust& thrust);

/// oscillatory_tvc_at_phase for a law with constant thrust (no motor).
inline GimbalCommand oscillatory_tvc_at_phase(const OscillatoryLaw& law, const GainMatrix& K,
                                              double sin_phase, const State& x,
                                              const Reference& ref);

/// d(delta)/dx of oscillatory_tvc with gains K (zero where delta is clipped; a
/// saturated dT contributes 0), at time t.
State oscillatory_tvc_gradient(const OscillatoryLaw& law, const GainMatrix& K, double t,
                               const GimbalCommand& command);

/// The averaged law (eq. 47) with gains K at time t:
/// u = [clip(delta_bar_ref + K_delta e), sat(dT_ref + K_dT e)].
Input averaged_command(const OscillatoryLaw& law, const GainMatrix& K, double t, const State& x,
                       const Reference& ref);

/// du/dx of averaged_command (rows zeroed where saturated).
GainMatrix averaged_command_jacobian(const OscillatoryLaw& law, const GainMatrix& K, double t,
                                     const State& x, const Reference& ref);

/// dT_min of the law's vehicle (eq. 27): the amplitude may use all of delta_max.
double law_thrust_increment_min(const OscillatoryLaw& law);

/// The gimbal angle of the law, A sin(w t) + delta_bar clipped to +/- delta_max (eq. 46).
[[gnu::always_inline]] inline double gimbal_angle(const OscillatoryLaw& law, double amplitude,
                                                  double sin_phase, double delta_bar) {
  const double limit = law.vehicle.delta_max;
  return std::clamp(amplitude * sin_phase + delta_bar, -limit, limit);
}

[[gnu::always_inline]] inline ThrustCommand thrust_command(double thrust_increment,
                                                          const LawThrust& thrust,
                                                          ThrustFactorModel model) {
  ThrustCommand c;
  c.thrust_increment = std::clamp(thrust_increment, thrust.thrust_increment_min, 0.0);
  c.saturated = c.thrust_increment != thrust_increment;
  c.amplitude = oscillation_amplitude(c.thrust_increment, thrust.thrust, model);
  return c;
}

[[gnu::always_inline]] inline GimbalCommand oscillatory_tvc_at_phase(
    const OscillatoryLaw& law, const GainMatrix& K, double sin_phase, const State& x,
    const Reference& ref, const LawThrust& thrust) {
  const State e = ref.x - x;
  GimbalCommand c;
  const ThrustCommand tc = thrust_command(
      ref.u[input::kThrustIncrement] + K.row(input::kThrustIncrement).dot(e), thrust,
      law.thrust_factor_model);
  c.thrust_increment = tc.thrust_increment;
  c.thrust_increment_saturated = tc.saturated;
  c.amplitude = tc.amplitude;
  c.delta_bar = ref.u[input::kDeltaBar] + K.row(input::kDeltaBar).dot(e);
  c.delta = gimbal_angle(law, c.amplitude, sin_phase, c.delta_bar);
  c.delta_limited = c.delta != c.amplitude * sin_phase + c.delta_bar;
  return c;
}

[[gnu::always_inline]] inline GimbalCommand oscillatory_tvc_at_phase(
    const OscillatoryLaw& law, const GainMatrix& K, double sin_phase, const State& x,
    const Reference& ref) {
  const double dT_min = !law.thrust_modulation            ? 0.0
                        : std::isnan(law.thrust_increment_min) ? law_thrust_increment_min(law)
                                                               : law.thrust_increment_min;
  return oscillatory_tvc_at_phase(law, K, sin_phase, x, ref,
                                  LawThrust{law.vehicle.thrust, dT_min});
}

}  // namespace unthrottled
