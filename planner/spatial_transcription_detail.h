// Internal to the spatial planner: the per-point functions of spatial_transcription.h,
// written once on a scalar type so the values (double) and the exact first and second
// derivatives (second-order jets over a point's curved variables) come from one text.
#pragma once

#include <cmath>
#include <type_traits>

#include "unthrottled/planner/collocation_scheme_detail.h"
#include "unthrottled/planner/second_order.h"
#include "unthrottled/planner/spatial_transcription.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled::spatial::planner_detail {

using unthrottled::planner_detail::Jet;
using unthrottled::planner_detail::chain;
using unthrottled::planner_detail::DefectTerm;
using unthrottled::planner_detail::defect_weights;
using unthrottled::planner_detail::emit_defect_columns;
using unthrottled::planner_detail::set_rate_bounds;

// A point's variables enter nonlinearly only from the attitude on: p' = v is linear and
// nothing else depends on p or v. The jets seed the 9 curved ones, local indices 6..14 (s,
// psi, w, delta_bar_1, delta_bar_2, sigma); Transcription's constructor checks this at a
// generic point.
inline constexpr int kCurvedFirst = plan_state::kSx;
inline constexpr int kCurvedCount = Transcription::kStride - kCurvedFirst;
using CurvedJet = Jet<kCurvedCount>;
// With a motor the jets also seed tau, the time since ignition, through T, m, J.
inline constexpr int kTauSlot = kCurvedCount;
using MotorCurvedJet = Jet<kCurvedCount + 1>;

// a(A) as a function of sigma = A^2, with its slope and curvature in sigma: analytic at
// sigma = 0 (a is even), where d a / d sigma = a''(0) / 2 is not 0, so full thrust is a
// strictly active bound in sigma where it is a flat one in A. Below g^2 sigma = 1e-4 the
// Taylor series to sigma^3 (the closed form's curvature (a'' - a'/A) / (4 A^2) cancels there;
// the series' first omitted terms are below 1e-12 of each value).
struct FactorOfSquare {
  double value, slope, curvature;
};
inline FactorOfSquare factor_of_square(double sigma, ThrustFactorModel model) {
  const double g2 = model.amplitude_gain * model.amplitude_gain;
  if (g2 * sigma < 1e-4) {
    // shape(x) = 1 + c1 x^2 + c2 x^4 + c3 x^6 + ..., x^2 = g^2 sigma
    double c1 = -0.25, c2 = 1.0 / 48.0, c3 = -1.0 / 1440.0;  // (1 + cos x) / 2
    if (model.shape == ThrustFactorShape::kBessel) c2 = 1.0 / 64.0, c3 = -1.0 / 2304.0;
    if (model.shape == ThrustFactorShape::kCosine) c1 = -0.5, c2 = 1.0 / 24.0, c3 = -1.0 / 720.0;
    const double x2 = g2 * sigma;
    return {1.0 + x2 * (c1 + x2 * (c2 + x2 * c3)), g2 * (c1 + x2 * (2.0 * c2 + 3.0 * x2 * c3)),
            g2 * g2 * (2.0 * c2 + 6.0 * x2 * c3)};
  }
  const double a = std::sqrt(sigma);
  const double d1 = thrust_factor_derivative(a, model), d2 = thrust_factor_second_derivative(a, model);
  return {thrust_factor(a, model), d1 / (2.0 * a), (d2 - d1 / a) / (4.0 * sigma)};
}

// a(sqrt(sigma)) on a scalar.
template <class S>
S factor_of(const S& sigma, ThrustFactorModel model) {
  if constexpr (std::is_same_v<S, double>) {
    return factor_of_square(sigma, model).value;
  } else {
    const FactorOfSquare f = factor_of_square(sigma.v, model);
    return chain(sigma, f.value, f.slope, f.curvature);
  }
}

// Even functions of the tilt angle theta = |s| as functions of t = theta^2 (analytic there,
// so the jets stay exact upright, at theta = 0): Taylor series below t = 1e-3 (the first
// omitted terms are below 1e-18 of each value and 1e-13 of its second derivative), where
// the closed forms lose digits to cancellation; the closed forms through sqrt(t) above.
//   c = cos(theta / 2), s = sin(theta / 2) / theta        (the swing's quaternion)
//   gamma = theta / sin(theta), delta = (1 - gamma) / t    (the tilt vector's kinematics)
//   kappa = tan(theta / 2) / theta                         (the roll's kinematics)
template <class T>
struct TiltFunctions {
  T c, s, gamma, delta, kappa;
};
template <class T>
TiltFunctions<T> tilt_functions(const T& t) {
  double value;
  if constexpr (std::is_same_v<T, double>) value = t;
  else value = t.v;
  if (value < 1e-3) {
    const T t2 = t * t, t3 = t2 * t, t4 = t2 * t2;
    return {1.0 - t / 8.0 + t2 / 384.0 - t3 / 46080.0 + t4 / 10321920.0,
            0.5 - t / 48.0 + t2 / 3840.0 - t3 / 645120.0 + t4 / 185794560.0,
            1.0 + t / 6.0 + 7.0 * t2 / 360.0 + 31.0 * t3 / 15120.0 + 127.0 * t4 / 604800.0,
            -(1.0 / 6.0 + 7.0 * t / 360.0 + 31.0 * t2 / 15120.0 + 127.0 * t3 / 604800.0 + 73.0 * t4 / 3421440.0),
            0.5 + t / 24.0 + t2 / 240.0 + 17.0 * t3 / 40320.0 + 31.0 * t4 / 725760.0};
  }
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta = sqrt(t);
  const T half_sin = sin(0.5 * theta), half_cos = cos(0.5 * theta);
  const T gamma = theta / sin(theta);
  return {half_cos, half_sin / theta, gamma, (1.0 - gamma) / t, half_sin / (half_cos * theta)};
}

// One point's variables on a scalar type.
template <class S>
struct PointVariables {
  PlanStateT<S> x;
  S delta_bar_1, delta_bar_2, amplitude_squared;  ///< rad, rad, rad^2
};

inline PointVariables<double> point_values(const double* z, int point) {
  const double* b = z + Transcription::kStride * point;
  PointVariables<double> v;
  v.x = Eigen::Map<const PlanState>(b);
  v.delta_bar_1 = b[Transcription::kDeltaBar1];
  v.delta_bar_2 = b[Transcription::kDeltaBar2];
  v.amplitude_squared = b[Transcription::kAmplitudeSquared];
  return v;
}

// A point's variables as jets J (CurvedJet, or MotorCurvedJet whose tau slot the
// propulsion seeds) over the curved ones.
template <class J = CurvedJet>
PointVariables<J> point_jets(const double* z, int point) {
  const double* b = z + Transcription::kStride * point;
  PointVariables<J> v;
  for (int i = 0; i < kPlanStateDim; ++i) v.x[i] = i < kCurvedFirst ? J(b[i]) : J::variable(b[i], i - kCurvedFirst);
  v.delta_bar_1 = J::variable(b[Transcription::kDeltaBar1], Transcription::kDeltaBar1 - kCurvedFirst);
  v.delta_bar_2 = J::variable(b[Transcription::kDeltaBar2], Transcription::kDeltaBar2 - kCurvedFirst);
  v.amplitude_squared = J::variable(b[Transcription::kAmplitudeSquared], Transcription::kAmplitudeSquared - kCurvedFirst);
  return v;
}

// The path rows and the effort depend on a point's variables through s and the inputs only:
// their jets seed those 5 (local columns kInputJetColumns), a third of a CurvedJet's size;
// with a motor the effort's jets also seed tau (slot kInputTauSlot, through T and m).
inline constexpr int kInputJetCount = 5;
inline constexpr int kInputJetColumns[kInputJetCount] = {plan_state::kSx, plan_state::kSy, Transcription::kDeltaBar1,
                                                         Transcription::kDeltaBar2, Transcription::kAmplitudeSquared};
inline constexpr int kInputTauSlot = kInputJetCount;
using InputJet = Jet<kInputJetCount>;
using MotorInputJet = Jet<kInputJetCount + 1>;
// The seed of local column c in an InputJet (-1: not seeded).
constexpr int input_seed(int column) {
  for (int k = 0; k < kInputJetCount; ++k)
    if (kInputJetColumns[k] == column) return k;
  return -1;
}

template <class J = InputJet>
PointVariables<J> point_input_jets(const double* z, int point) {
  const double* b = z + Transcription::kStride * point;
  PointVariables<J> v;
  for (int i = 0; i < kPlanStateDim; ++i) v.x[i] = J(b[i]);
  v.x[plan_state::kSx] = J::variable(b[plan_state::kSx], input_seed(plan_state::kSx));
  v.x[plan_state::kSy] = J::variable(b[plan_state::kSy], input_seed(plan_state::kSy));
  v.delta_bar_1 = J::variable(b[Transcription::kDeltaBar1], input_seed(Transcription::kDeltaBar1));
  v.delta_bar_2 = J::variable(b[Transcription::kDeltaBar2], input_seed(Transcription::kDeltaBar2));
  v.amplitude_squared = J::variable(b[Transcription::kAmplitudeSquared], input_seed(Transcription::kAmplitudeSquared));
  return v;
}

// dT = T (a(A) - 1) of sigma = A^2 at thrust T (a double or a jet of the same type).
template <class S, class P>
S thrust_increment(const S& amplitude_squared, const P& thrust, ThrustFactorModel factor) {
  return thrust * (factor_of(amplitude_squared, factor) - 1.0);
}
template <class S>
S thrust_increment(const S& amplitude_squared, const PlanProblem& problem, ThrustFactorModel factor) {
  return thrust_increment(amplitude_squared, problem.vehicle.thrust, factor);
}

// T, m, J at tau after ignition for the loaded inertia (the motor's inertia fields are the
// scale of J: spatial_motor_phase.h's planning_motor), as values or as jets J of seed `slot`.
inline Propulsion<double> propulsion_values(const PropulsionDerivatives& p, const Eigen::Vector3d& loaded_inertia) {
  return {p.thrust, p.mass, p.inertia * loaded_inertia};
}
template <class J>
Propulsion<J> propulsion_jets(const PropulsionDerivatives& p, const Eigen::Vector3d& loaded_inertia, int slot) {
  Propulsion<J> r{J::of_seed(slot, p.thrust, p.thrust_rate, p.thrust_curvature),
                  J::of_seed(slot, p.mass, p.mass_rate, p.mass_curvature), {}};
  for (int i = 0; i < 3; ++i)
    r.inertia[i] = J::of_seed(slot, p.inertia * loaded_inertia[i], p.inertia_rate * loaded_inertia[i],
                              p.inertia_curvature * loaded_inertia[i]);
  return r;
}

// The spatial state (quaternion attitude) of a planner state: q = q_swing(s) (x) q_twist(psi)
// (sim/attitude.h's attitude_quaternion).
// f: the tilt functions of |s|^2 (tilt_functions), which point_dynamics shares.
template <class S>
StateT<S> spatial_state(const PlanStateT<S>& x, const TiltFunctions<S>& f) {
  using std::cos;
  using std::sin;
  const S a0 = f.c, a1 = f.s * x[plan_state::kSx], a2 = f.s * x[plan_state::kSy];
  const S b0 = cos(0.5 * x[plan_state::kRoll]), b3 = sin(0.5 * x[plan_state::kRoll]);
  StateT<S> y;
  for (int i = 0; i < 6; ++i) y[state::kPx + i] = x[plan_state::kPx + i];  // p, v
  y[state::kQw] = a0 * b0;
  y[state::kQx] = a1 * b0 + a2 * b3;
  y[state::kQy] = a2 * b0 - a1 * b3;
  y[state::kQz] = a0 * b3;
  for (int i = 0; i < 3; ++i) y[state::kWx + i] = x[plan_state::kWx + i];
  return y;
}
template <class S>
StateT<S> spatial_state(const PlanStateT<S>& x) {
  return spatial_state(
      x, tilt_functions(x[plan_state::kSx] * x[plan_state::kSx] + x[plan_state::kSy] * x[plan_state::kSy]));
}

// The attitude's share of x': the spatial state (quaternion) of x and the kinematics of the
// tilt vector and the roll, from the body rates turned by the roll into the swing frame,
// w~ = R_z(psi) w: s' = gamma w~_h + delta s (s . w~_h), psi' = w_z + kappa (s x w~_h)_z
// (docs/model.md, "Planning in 3-D"; test SpatialPlanner.PlanStateKinematicsMatchTheQuaternion).
template <class S>
struct AttitudePart {
  StateT<S> y;
  S sx_rate, sy_rate, roll_rate;
};
template <class S>
AttitudePart<S> attitude_part(const PlanStateT<S>& x) {
  using std::cos;
  using std::sin;
  const S sx = x[plan_state::kSx], sy = x[plan_state::kSy], roll = x[plan_state::kRoll];
  const TiltFunctions<S> g = tilt_functions(sx * sx + sy * sy);  // once for q and s'
  AttitudePart<S> a;
  a.y = spatial_state(x, g);
  const S cr = cos(roll), sr = sin(roll);
  const S wx = x[plan_state::kWx], wy = x[plan_state::kWy];
  const S tx = cr * wx - sr * wy, ty = sr * wx + cr * wy;  // w~_h
  const S radial = g.delta * (sx * tx + sy * ty);
  a.sx_rate = g.gamma * tx + radial * sx;
  a.sy_rate = g.gamma * ty + radial * sy;
  a.roll_rate = x[plan_state::kWz] + g.kappa * (sx * ty - sy * tx);
  return a;
}

// The attitude's share depends on s, psi and w alone, the curved variables 0..5: on a
// CurvedJet it is evaluated on jets over those 6 and lifted (a jet over 6 is half the size).
inline constexpr int kAttitudeJetCount = plan_state::kWz - kCurvedFirst + 1;
using AttitudeJet = Jet<kAttitudeJetCount>;
template <int D>
Jet<D> lifted(const AttitudeJet& a) {
  Jet<D> j(a.v);
  j.g.template head<kAttitudeJetCount>() = a.g;
  j.h.template topLeftCorner<kAttitudeJetCount, kAttitudeJetCount>() = a.h;
  return j;
}
template <int D>
  requires(D > kAttitudeJetCount)
AttitudePart<Jet<D>> attitude_part(const PlanStateT<Jet<D>>& x) {
  using CurvedJet = Jet<D>;
  PlanStateT<AttitudeJet> seeded;
  for (int i = 0; i < kPlanStateDim; ++i)
    seeded[i] = i < kCurvedFirst ? AttitudeJet(x[i].v) : AttitudeJet::variable(x[i].v, i - kCurvedFirst);
  const AttitudePart<AttitudeJet> a = attitude_part(seeded);
  AttitudePart<CurvedJet> r;
  for (int i = 0; i < 6; ++i) r.y[state::kPx + i] = x[plan_state::kPx + i];  // p, v
  for (int i : {state::kQw, state::kQx, state::kQy, state::kQz}) r.y[i] = lifted<D>(a.y[i]);
  for (int i = 0; i < 3; ++i) r.y[state::kWx + i] = x[plan_state::kWx + i];
  r.sx_rate = lifted<D>(a.sx_rate);
  r.sy_rate = lifted<D>(a.sy_rate);
  r.roll_rate = lifted<D>(a.roll_rate);
  return r;
}

// x' of the planner state under [delta_bar, dT(sigma), 0] at thrust, mass and inertia
// `propulsion` (doubles, or jets of the same type): p', v' and w' from sim's spatial averaged
// dynamics, s' and psi' from attitude_part.
template <class S, class P>
PlanStateT<S> point_dynamics(const PointVariables<S>& p, const Propulsion<P>& propulsion, const PlanProblem& problem,
                             ThrustFactorModel factor) {
  InputT<S> u;
  u[input::kDeltaBar1] = p.delta_bar_1;
  u[input::kDeltaBar2] = p.delta_bar_2;
  u[input::kThrustIncrement] = thrust_increment(p.amplitude_squared, propulsion.thrust, factor);
  u[input::kRollTorque] = S(0.0);
  const AttitudePart<S> a = attitude_part(p.x);
  const StateT<S> f = averaged_dynamics<S, P>(a.y, u, problem.vehicle, propulsion);
  PlanStateT<S> dx;
  for (int i = 0; i < 6; ++i) dx[plan_state::kPx + i] = f[state::kPx + i];  // p', v'
  for (int i = 0; i < 3; ++i) dx[plan_state::kWx + i] = f[state::kWx + i];
  dx[plan_state::kSx] = a.sx_rate;
  dx[plan_state::kSy] = a.sy_rate;
  dx[plan_state::kRoll] = a.roll_rate;
  return dx;
}
// With the vehicle's constant thrust.
template <class S>
PlanStateT<S> point_dynamics(const PointVariables<S>& p, const PlanProblem& problem, ThrustFactorModel factor) {
  return point_dynamics<S, double>(p, constant_propulsion(problem.vehicle), problem, factor);
}

// |s|^2 - bound <= 0: the tilt of z_b from vertical, |s|, within sqrt(bound).
template <class S>
S tilt_row(const PlanStateT<S>& x, double bound) {
  return x[plan_state::kSx] * x[plan_state::kSx] + x[plan_state::kSy] * x[plan_state::kSy] - bound;
}

// The mean within the gimbal cone, |delta_bar|^2 - delta_max^2 <= 0.
template <class S>
S mean_row(const PointVariables<S>& p, double delta_max) {
  return p.delta_bar_1 * p.delta_bar_1 + p.delta_bar_2 * p.delta_bar_2 - delta_max * delta_max;
}

// A + |delta_bar| <= delta_max as a polynomial in sigma = A^2 and delta_bar: with the mean in
// the cone, |delta_bar|^2 <= (delta_max - A)^2 is 2 delta_max A <= P = delta_max^2 + sigma -
// |delta_bar|^2 (P >= 0), squared: 4 delta_max^2 sigma - P^2 <= 0. Its gradient vanishes only
// at the cone's apex (A = delta_max, delta_bar = 0), where no smooth row can have one.
template <class S>
S coupling_row(const PointVariables<S>& p, double delta_max) {
  const double d2 = delta_max * delta_max;
  const S room = d2 + p.amplitude_squared - (p.delta_bar_1 * p.delta_bar_1 + p.delta_bar_2 * p.delta_bar_2);
  return 4.0 * d2 * p.amplitude_squared - room * room;
}

// wx^2 + wy^2.
template <class S>
S tilt_rate_squared(const PlanStateT<S>& x) {
  return x[plan_state::kWx] * x[plan_state::kWx] + x[plan_state::kWy] * x[plan_state::kWy];
}

// The effort's thrust term of the problem (spatial_transcription.h, ThrustTerm).
inline ThrustTerm thrust_term(const PlanProblem& problem, ThrustFactorModel factor) {
  const PlannerSettings& s = problem.settings;
  if (s.objective != PlanObjective::kCentered) return {s.effort_weights[1], 0.0};
  const double k = -unthrottled::thrust_increment_min(1.0, problem.vehicle.delta_max, factor);
  const double reference = problem.motor ? problem.motor->total_impulse() / problem.motor->burn_time()
                                         : problem.vehicle.thrust;
  const double scale = 0.5 * k * reference;
  return {s.centering_weight / (scale * scale), 0.5 * k};
}

// The effort integrand w_db |delta_bar|^2 + w (dT - r)^2 + w_theta |s|^2 at T, m of
// `propulsion` (doubles, or jets of the same type).
template <class S, class P>
S effort_integrand(const PointVariables<S>& p, const Propulsion<P>& propulsion, const PlanProblem& problem,
                   ThrustFactorModel factor, const ThrustTerm& term) {
  const PlannerSettings& s = problem.settings;
  const double g = problem.vehicle.gravity;
  const S increment = thrust_increment(p.amplitude_squared, propulsion.thrust, factor);
  const S thrust_error = term.half_range > 0.0 ? increment + term.half_range * propulsion.thrust
                                               : increment - (propulsion.mass * g - propulsion.thrust);
  return s.effort_weights[0] * (p.delta_bar_1 * p.delta_bar_1 + p.delta_bar_2 * p.delta_bar_2) +
         term.weight * (thrust_error * thrust_error) + s.attitude_weight * (tilt_row(p.x, 0.0));
}

}  // namespace unthrottled::spatial::planner_detail
