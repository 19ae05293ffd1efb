// Solid rocket motors: a published thrust curve T(t) and the mass it burns.
// The curve is piecewise linear through its points; the propellant burns in proportion to
// the impulse delivered, m(t) = m_loaded - m_prop I(t) / I_total. All SI: s, N, N s, kg, m.
// Time t is measured from ignition. Reading `.eng` files is the app's job
// (unthrottled/scenario/motor_file.h); everything here works on a ThrustCurve value.
#pragma once

#include <string>
#include <vector>

namespace unthrottled {

struct ThrustPoint {
  double time = 0.0;    ///< s since ignition
  double thrust = 0.0;  ///< N
};

/// One motor. `points` are as published: strictly increasing times >= 0, thrusts >= 0, the
/// last thrust 0 (burnout). When the first point is not at t = 0 the curve starts at an
/// implicit (0, 0), as in the RASP format.
struct ThrustCurve {
  std::string name;
  std::string manufacturer;
  double diameter = 0.0;         ///< m
  double length = 0.0;           ///< m
  std::vector<double> delays;    ///< available ejection delays, s (empty: none listed)
  bool plugged = false;          ///< `P` in the delay list: no ejection charge
  double propellant_mass = 0.0;  ///< kg
  double loaded_mass = 0.0;      ///< motor mass before ignition, kg
  std::vector<ThrustPoint> points;
};

/// Why `curve` breaks the ThrustCurve contract (empty string: it does not). Every other
/// function here assumes a valid curve.
std::string curve_problem(const ThrustCurve& curve);

/// The knots of the piecewise-linear curve: `points`, preceded by (0, 0) when the first
/// point is later than t = 0.
std::vector<ThrustPoint> curve_knots(const ThrustCurve& curve);

/// The one evaluator of a curve: its knots (curve_knots) with the impulse delivered at each,
/// so T(tau) is a binary search and a lerp, and I(tau), piecewise quadratic, is exact.
class CurveTable {
 public:
  CurveTable() = default;  ///< no thrust at all
  /// Any curve; for one that breaks the contract the values are meaningless, not undefined.
  explicit CurveTable(const ThrustCurve& curve);

  double burn_time() const { return knot_time_.back(); }  ///< s, the last knot
  double total_impulse() const { return knot_impulse_.back(); }  ///< N s
  /// Index k with knot k <= tau < knot k + 1 (tau inside [0, burn_time)).
  int piece(double tau) const;
  /// dT/dtau on piece k, N/s.
  double slope(int k) const {
    return (knot_thrust_[k + 1] - knot_thrust_[k]) / (knot_time_[k + 1] - knot_time_[k]);
  }
  /// T(tau), N: 0 before 0 and from burn_time on (the last knot's thrust is 0).
  double thrust(double tau) const;
  /// I(tau) = integral_0^tau T, N s: 0 for tau <= 0, total_impulse() from burn_time on.
  double impulse(double tau) const;

  const std::vector<double>& knot_time() const { return knot_time_; }
  const std::vector<double>& knot_thrust() const { return knot_thrust_; }
  const std::vector<double>& knot_impulse() const { return knot_impulse_; }

 private:
  std::vector<double> knot_time_{0.0};     ///< s since ignition
  std::vector<double> knot_thrust_{0.0};   ///< N
  std::vector<double> knot_impulse_{0.0};  ///< N s delivered at each knot
};

/// T(t), N (CurveTable::thrust): linear interpolation between knots; 0 before t = 0 and after the last point.
/// A file's explicit first point (0, T0 > 0) is a step at ignition: T(0) = T0.
double thrust_at(const ThrustCurve& curve, double t);

/// I_total = integral of T dt, N s: exact for the piecewise-linear curve (trapezoids).
/// These free functions tabulate the curve per call (CurveTable): for analysis, not loops.
double total_impulse(const ThrustCurve& curve);

/// I(t) = integral_0^t T dt, N s: exact, 0 for t <= 0 and I_total after burnout.
double impulse_at(const ThrustCurve& curve, double t);

/// Burn time, s: the time of the last point (RASP convention: thrust 0 from then on).
double burn_time(const ThrustCurve& curve);

/// I_total / burn_time, N.
double average_thrust(const ThrustCurve& curve);

struct PeakThrust {
  double thrust = 0.0;  ///< N
  double time = 0.0;    ///< s, the first knot where it occurs
};
PeakThrust peak_thrust(const ThrustCurve& curve);

struct TimeInterval {
  double start = 0.0;  ///< s
  double end = 0.0;    ///< s
  double duration() const { return end - start; }
};

/// The span from the first to the last time the thrust is at `fraction` of the peak
/// (0 < fraction < 1), found exactly on the linear pieces. With fraction 0.05 this is the
/// burn time of the NFPA 1125 / NAR certification (and of ThrustCurveTool's `@Tb`).
TimeInterval thrust_above_fraction_of_peak(const ThrustCurve& curve, double fraction);

/// m(t) = m_loaded - m_prop I(t) / I_total, kg, for a vehicle of mass `loaded_mass` (motor
/// included) at ignition; equals m_loaded - m_prop from burnout on.
double mass_at(const ThrustCurve& curve, double loaded_mass, double t);

/// Pitch inertia scaled with the mass, J(t) = J_loaded m(t) / m_loaded (the motor's
/// propellant assumed to burn at the CG).
double inertia_at(const ThrustCurve& curve, double loaded_mass, double loaded_inertia, double t);

/// Thrust-to-weight T(t) / (m(t) g) with the mass depletion.
double thrust_to_weight_at(const ThrustCurve& curve, double loaded_mass, double gravity,
                           double t);

struct RatioRange {
  double min = 0.0;
  double max = 0.0;
};

/// Extremes of T(t) / (m(t) g) over `window`, exact: on each linear piece the ratio's
/// stationary points are the roots of a quadratic.
RatioRange thrust_to_weight_range(const ThrustCurve& curve, double loaded_mass, double gravity,
                                  const TimeInterval& window);

/// The maximal time intervals in which lower < T(t) / (m(t) g) < upper, with the mass
/// depletion, in increasing order. On each linear piece T - c m g is a quadratic in t (m
/// is quadratic there), so the crossings are its roots, not samples. Intervals that meet
/// at a knot are merged; isolated touching points (zero length) are dropped. For hover
/// with the oscillation, lower = 1 and upper = max_thrust_to_weight(delta_max) (eq. 29).
std::vector<TimeInterval> thrust_to_weight_intervals(const ThrustCurve& curve,
                                                     double loaded_mass, double gravity,
                                                     double lower, double upper);

// Dispersions for Monte Carlo: pure functions of the nominal curve.

/// Thrust multiplied by `scale` > 0 (impulse too; burn time unchanged).
ThrustCurve scale_thrust(const ThrustCurve& curve, double scale);

/// Times multiplied by `stretch` > 0 and thrusts divided by it: same total impulse, burn
/// time scaled by `stretch`.
ThrustCurve stretch_burn_time(const ThrustCurve& curve, double stretch);

/// Time since the actual ignition, for a motor commanded at `ignition_time` that lights
/// `ignition_delay` s late: t - ignition_time - ignition_delay (use with thrust_at, which
/// is 0 for negative times).
double time_since_ignition(double t, double ignition_time, double ignition_delay);

struct MotorDispersion {
  double thrust_scale = 1.0;
  double burn_time_stretch = 1.0;
  double ignition_delay = 0.0;  ///< s; applied through time_since_ignition
};

/// The curve with `thrust_scale` and `burn_time_stretch` applied (ignition_delay is a time
/// shift, see time_since_ignition).
ThrustCurve disperse(const ThrustCurve& curve, const MotorDispersion& dispersion);

/// The impulse class letter of a total impulse: 'A' for (1.25, 2.5] N s, doubling per
/// letter ('F': (40, 80], 'G': (80, 160]); '?' for 1.25 N s and below.
char impulse_class(double total_impulse);

}  // namespace unthrottled
