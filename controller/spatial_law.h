// The oscillatory-TVC law for the spatial lander (docs/model.md, "The spatial law"): the
// planar law's equations on the spatial model's reduced coordinates (sim/attitude.h).
// e = r_ref - r(x); u = u_ref + K e gives the mean gimbal deflection in the swing frame
// (the body with its roll taken out), the mean thrust increment and the roll torque;
// dT_cmd = sat(u_dT) and A = A(dT_cmd) as in the planar law (controller/oscillatory_law.h,
// thrust_command); the mean deflection is turned by the roll into the body's gimbal axes,
// the oscillation (sim/gimbal_oscillation.h) is added about it, and the gimbal limit
// applied. With the body in the x-z plane and the inner-axis oscillation this is the
// planar law (test SpatialLaw.PlanarEmbedding*).
#pragma once

#include <limits>
#include <memory>

#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/gimbal_oscillation.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {

struct Law {
  Vehicle vehicle;  ///< the law's nominal model (thrust, limits, roll actuator)
  GainMatrix gains = GainMatrix::Zero();
  double omega = 2.0 * 3.141592653589793 * 3.0;  ///< w = 2 pi nu, rad/s
  /// a(A) of the single-axis oscillations; the conical one uses cos A (thrust_factor_of).
  ThrustFactorModel thrust_factor_model = ThrustFactorModel::kPaper;
  Oscillation oscillation = Oscillation::kInnerAxis;
  double thrust_increment_min = std::numeric_limits<double>::quiet_NaN();  ///< cached dT_min
  /// set: nominal thrust T(t) of a solid motor, so A(dT) and dT_min = T(t) (a(A_max) - 1)
  /// follow it; before ignition and after burnout T = 0 leaves dT = 0 and A = 0 (the mean
  /// deflection is still commanded, with no thrust to steer by), as the planar law.
  std::shared_ptr<const Motor> motor;
  bool thrust_modulation = true;       ///< false: plain TVC (A = 0, dT = 0)

  /// The factor model the oscillation realizes (cos A for the conical one).
  ThrustFactorModel factor_model() const { return thrust_factor_of(oscillation, thrust_factor_model); }
};

/// The law for `vehicle` at nu_hz (Hz) with gains K, its dT_min precomputed.
Law make_law(const Vehicle& vehicle, const GainMatrix& gains, double nu_hz, ThrustFactorModel model,
             Oscillation oscillation);

/// What the law tracks: reduced coordinates r (sim/attitude.h) and the feed-forward input.
struct Reference {
  Error r = Error::Zero();
  Input u = Input::Zero();
};

/// Regulation to hover at `position` with roll `roll` (rad), feed-forward hover_input.
Reference hover_reference(const Vehicle& v, const Eigen::Vector3d& position, double roll = 0.0);

struct Command {
  Gimbal delta = Gimbal::Zero();      ///< gimbal angles, rad, within the gimbal limit
  Gimbal delta_bar = Gimbal::Zero();  ///< mean angles in the body's gimbal axes, rad
  double thrust_increment = 0.0;      ///< dT_cmd, N
  double amplitude = 0.0;             ///< A(dT_cmd), rad
  double roll_torque = 0.0;           ///< N m (0 without a roll actuator)
  bool delta_limited = false;
  bool thrust_increment_saturated = false;
  bool mean_clipped = false;  ///< the conical oscillation's share scaled the mean onto the cone
};

/// sin and cos of w t, w t reduced to one period first.
Phase oscillation_phase(const Law& law, double t);

/// The nominal thrust and dT_min at time t.
LawThrust law_thrust_at(const Law& law, double t);

/// The law at phase `phase` and state x with gains K.
Command oscillatory_tvc_at_phase(const Law& law, const GainMatrix& K, const Phase& phase,
                                 const State& x, const Reference& ref, const LawThrust& thrust);

/// The averaged law: u = [the mean gimbal angles in body axes, limited; sat(dT); tau_roll].
Input averaged_command(const Law& law, const GainMatrix& K, double t, const State& x,
                       const Reference& ref);

/// The averaged law's input with what the conditional integration of integral action
/// judges (controller/spatial_integral_action.h): the mean angles before the gimbal limit,
/// A of sat(dT), and the saturations.
struct AveragedCommand {
  Input u = Input::Zero();
  Gimbal mean = Gimbal::Zero();  ///< body gimbal axes, rad, before the gimbal limit
  double amplitude = 0.0;        ///< A(sat(dT)), rad
  bool thrust_increment_saturated = false;
  bool mean_clipped = false;     ///< as Command::mean_clipped
};
AveragedCommand averaged_law(const Law& law, const GainMatrix& K, double t, const State& x,
                             const Reference& ref);

/// Whether the oscillation about `mean` (body gimbal axes) with amplitude A stays inside
/// the gimbal limit at every phase: the single-axis ones at their far extreme
/// mean + (|mean_i| + A) e_i (exact: both limits are convex and symmetric), the conical one
/// as the circle of radius A about the mean in gimbal angles (its first order in A), always
/// when it shares the cone (A is fitted to the room the mean leaves).
bool oscillation_fits(const Law& law, const Gimbal& mean, double amplitude);

}  // namespace unthrottled::spatial
