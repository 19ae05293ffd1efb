// The solid-motor phase structure of the landing problem: the ballistic coast
// from the initial state to ignition, the motor's T, m, J with their derivatives in the time
// since ignition (for the transcription's exact Jacobian and Hessian), and the ignition guess.
#pragma once

#include <vector>

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// T, m, J of a burning motor and their first and second derivatives with respect to the
/// time since ignition tau. The thrust is piecewise linear in tau, so its curvature is 0
/// (inside a piece; the kinks at the curve's knots have none); the mass follows
/// m' = -c T, m'' = -c T' with c = m_prop / I_total, and the inertia, when scaled with the
/// mass, J = (J_loaded / m_loaded) m.
struct PropulsionDerivatives {
  double thrust = 0.0, thrust_rate = 0.0, thrust_curvature = 0.0;     ///< N, N/s, N/s^2
  double mass = 0.0, mass_rate = 0.0, mass_curvature = 0.0;           ///< kg, kg/s, kg/s^2
  double inertia = 0.0, inertia_rate = 0.0, inertia_curvature = 0.0;  ///< kg m^2 (/s, /s^2)
};

/// A motor's thrust curve as the planner sees it: the piecewise-linear T(tau) with each
/// interior knot rounded over tau_k +/- e_k (the curve averaged over a window of width 2 e_k,
/// which leaves the linear pieces unchanged away from the knots and gives a quadratic blend,
/// continuous in T', across each), e_k = min(smoothing, 0.45 x the pieces beside the knot);
/// and the mass and inertia burning with that thrust (m = m_loaded - m_prop I(tau) / I_total
/// with I the integral of the blended curve). Without the rounding the powered duration
/// moves the collocation points across ~30 kinks per second of t_p, where the NLP is not
/// differentiable and Ipopt can cycle. The blend changes T by at most |jump of T'| e_k / 4
/// at a knot and the impulse by |jump| e_k^2 / 6 (G25, e = 20 ms: <= 0.5 N, <= 5 mN s).
/// smoothing = 0 gives the exact curve.
class PlanningMotor {
 public:
  PlanningMotor(const Motor& motor, const Vehicle& loaded, double smoothing);

  /// T, m, J and their tau derivatives, tau s after ignition (0 <= tau < burn_time()).
  PropulsionDerivatives at(double tau) const;
  double burn_time() const { return knot_time_.back(); }
  double average_thrust() const { return total_impulse_ / burn_time(); }
  double peak_thrust() const { return peak_thrust_; }

 private:
  std::vector<double> knot_time_, knot_thrust_, slope_, half_width_, impulse_shift_;
  std::vector<double> knot_impulse_;  ///< of the exact curve at the knots
  double total_impulse_ = 0.0, peak_thrust_ = 0.0;
  double loaded_mass_ = 0.0, loaded_inertia_ = 0.0;
  double burn_per_impulse_ = 0.0;  ///< m_prop / I_total, kg / (N s)
  double inertia_per_mass_ = 0.0;  ///< 0 without inertia scaling
};

/// What the transcriptions call a motor problem's time variables in their reports.
inline constexpr const char* kPoweredDurationName =
    "powered duration in [tf_min, min(tf_max, burn time - burnout_margin)]";
inline constexpr const char* kIgnitionTimeName =
    "ignition time in [ignition_time_min, ignition_time_max] before the coast lands";

/// Constant thrust: the vehicle's T, m, J with zero derivatives.
PropulsionDerivatives constant_propulsion(const Vehicle& vehicle);

/// The unpowered flight (the averaged dynamics with T = dT = 0, solved exactly): x after
/// `dt` s (either sign), px + vx dt, pz + vz dt - g dt^2/2, vx, vz - g dt, theta + q dt, q.
State ballistic_state(const State& x, double dt, double gravity);

/// d ballistic_state(x, dt) / d dt.
State ballistic_rate(const State& x, double dt, double gravity);

/// When the coast from x (x[pz] >= 0) reaches pz = 0, s.
double ground_contact_time(const State& x, double gravity);

/// The ignition-time window of a motor problem: settings' [ignition_time_min,
/// ignition_time_max] cut at the coast's ground contact. lower > upper if empty.
struct IgnitionWindow {
  double lower = 0.0, upper = 0.0;
};
IgnitionWindow ignition_window(const PlanProblem& problem);

/// Longest powered duration of a motor problem: min(tf_max, burn time - burnout_margin).
double powered_duration_max(const PlanProblem& problem);

/// Initial guess for a motor problem: the ignition time at which a vertical descent at
/// mid-range thrust (dT = dT_min(t)/2, leaving room both ways) from the coast reaches the
/// middle of the touchdown vz window at pz = 0 (bisection on simulated descents, RK4 with
/// the motor's T(t), m(t)), and px along a cubic from the ignition point to the target.
/// Samples from t = 0 (coast, zero inputs), ignition_time set.
GuessTrajectory ignition_guess(const PlanProblem& problem);

}  // namespace unthrottled
