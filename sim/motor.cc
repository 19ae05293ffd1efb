#include "unthrottled/sim/motor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

namespace unthrottled {
namespace {

// One linear piece of the curve: T(tau) = thrust0 + slope tau for tau in [0, h], starting
// at `start` with `impulse0` delivered so far.
struct Piece {
  double start, end, h, thrust0, slope, impulse0;
};

std::vector<Piece> pieces(const ThrustCurve& curve) {
  const CurveTable table(curve);
  const auto& t = table.knot_time();
  std::vector<Piece> out;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    out.push_back({t[i], t[i + 1], t[i + 1] - t[i], table.knot_thrust()[i],
                   table.slope(static_cast<int>(i)), table.knot_impulse()[i]});
  return out;
}

double piece_impulse(const Piece& p, double tau) {
  return p.impulse0 + p.thrust0 * tau + 0.5 * p.slope * tau * tau;
}

// Real roots of a tau^2 + b tau + c = 0 strictly inside (lo, hi), by the cancellation-free
// formula (a = 0 and tiny a both handled: the small root comes from c / q).
void roots_inside(double a, double b, double c, double lo, double hi, std::vector<double>* out) {
  auto keep = [&](double r) {
    if (std::isfinite(r) && r > lo && r < hi) out->push_back(r);
  };
  if (a == 0.0) {
    if (b != 0.0) keep(-c / b);
    return;
  }
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0) return;
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  if (q == 0.0) {  // b = 0 and c = 0: double root at 0
    keep(0.0);
    return;
  }
  keep(q / a);
  keep(c / q);
}

// Mass depletion per unit impulse, kg / (N s).
double depletion_rate(const ThrustCurve& curve) {
  return curve.propellant_mass / total_impulse(curve);
}

}  // namespace

std::string curve_problem(const ThrustCurve& curve) {
  std::ostringstream why;
  if (curve.points.empty()) return "no thrust points";
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    const ThrustPoint& p = curve.points[i];
    if (!std::isfinite(p.time) || !std::isfinite(p.thrust)) {
      why << "point " << i << " is not finite";
      return why.str();
    }
    if (i == 0 && p.time < 0.0) return "first time is negative";
    if (i > 0 && !(p.time > curve.points[i - 1].time)) {
      why << "point " << i << ": time not increasing";
      return why.str();
    }
    if (p.thrust < 0.0) {
      why << "point " << i << ": negative thrust";
      return why.str();
    }
  }
  if (curve.points.back().thrust != 0.0) return "last thrust is not 0";
  if (total_impulse(curve) <= 0.0) return "total impulse is not positive";
  if (!(curve.propellant_mass >= 0.0)) return "negative propellant mass";
  return "";
}

std::vector<ThrustPoint> curve_knots(const ThrustCurve& curve) {
  std::vector<ThrustPoint> knots;
  knots.reserve(curve.points.size() + 1);
  if (curve.points.empty() || curve.points.front().time > 0.0) knots.push_back({0.0, 0.0});
  knots.insert(knots.end(), curve.points.begin(), curve.points.end());
  return knots;
}

CurveTable::CurveTable(const ThrustCurve& curve) {
  knot_time_.clear();
  knot_thrust_.clear();
  knot_impulse_.clear();
  for (const ThrustPoint& p : curve_knots(curve)) {
    if (knot_time_.empty()) {
      knot_impulse_.push_back(0.0);
    } else {
      const double dt = p.time - knot_time_.back();
      knot_impulse_.push_back(knot_impulse_.back() + 0.5 * dt * (p.thrust + knot_thrust_.back()));
    }
    knot_time_.push_back(p.time);
    knot_thrust_.push_back(p.thrust);
  }
}

int CurveTable::piece(double tau) const {
  const auto it = std::upper_bound(knot_time_.begin(), knot_time_.end(), tau);
  return static_cast<int>(it - knot_time_.begin()) - 1;
}

double CurveTable::thrust(double tau) const {
  if (tau < 0.0 || tau >= burn_time()) return 0.0;
  const int k = piece(tau);
  return knot_thrust_[k] + slope(k) * (tau - knot_time_[k]);
}

double CurveTable::impulse(double tau) const {
  if (tau <= 0.0) return 0.0;
  if (tau >= burn_time()) return total_impulse();
  const int k = piece(tau);
  const double s = tau - knot_time_[k];
  return knot_impulse_[k] + s * (knot_thrust_[k] + 0.5 * slope(k) * s);
}

double thrust_at(const ThrustCurve& curve, double t) { return CurveTable(curve).thrust(t); }

double total_impulse(const ThrustCurve& curve) { return CurveTable(curve).total_impulse(); }

double impulse_at(const ThrustCurve& curve, double t) { return CurveTable(curve).impulse(t); }

double burn_time(const ThrustCurve& curve) {
  return curve.points.empty() ? 0.0 : curve.points.back().time;
}

double average_thrust(const ThrustCurve& curve) {
  return total_impulse(curve) / burn_time(curve);
}

PeakThrust peak_thrust(const ThrustCurve& curve) {
  PeakThrust peak;
  for (const ThrustPoint& p : curve.points)
    if (p.thrust > peak.thrust) peak = {p.thrust, p.time};
  return peak;
}

TimeInterval thrust_above_fraction_of_peak(const ThrustCurve& curve, double fraction) {
  assert(fraction > 0.0 && fraction < 1.0);
  const double level = fraction * peak_thrust(curve).thrust;
  const std::vector<ThrustPoint> k = curve_knots(curve);
  TimeInterval span;
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k[i].thrust < level) continue;
    span.start = i == 0 ? k[0].time
                        : k[i - 1].time + (level - k[i - 1].thrust) /
                                              (k[i].thrust - k[i - 1].thrust) *
                                              (k[i].time - k[i - 1].time);
    break;
  }
  for (std::size_t i = k.size(); i-- > 0;) {
    if (k[i].thrust < level) continue;
    // k.back().thrust is 0 < level, so i + 1 exists.
    span.end = k[i].time + (k[i].thrust - level) / (k[i].thrust - k[i + 1].thrust) *
                               (k[i + 1].time - k[i].time);
    break;
  }
  return span;
}

double mass_at(const ThrustCurve& curve, double loaded_mass, double t) {
  return loaded_mass - curve.propellant_mass * impulse_at(curve, t) / total_impulse(curve);
}

double inertia_at(const ThrustCurve& curve, double loaded_mass, double loaded_inertia,
                  double t) {
  return loaded_inertia * mass_at(curve, loaded_mass, t) / loaded_mass;
}

double thrust_to_weight_at(const ThrustCurve& curve, double loaded_mass, double gravity,
                           double t) {
  return thrust_at(curve, t) / (mass_at(curve, loaded_mass, t) * gravity);
}

RatioRange thrust_to_weight_range(const ThrustCurve& curve, double loaded_mass, double gravity,
                                  const TimeInterval& window) {
  const double k = depletion_rate(curve);
  const double lo = std::max(window.start, 0.0), hi = std::min(window.end, burn_time(curve));
  RatioRange range{std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()};
  auto consider = [&](double t) {
    const double r = thrust_to_weight_at(curve, loaded_mass, gravity, t);
    range.min = std::min(range.min, r);
    range.max = std::max(range.max, r);
  };
  consider(lo);
  consider(hi);
  for (const Piece& p : pieces(curve)) {
    if (p.end < lo || p.start > hi) continue;
    if (p.start >= lo) consider(p.start);
    if (p.end <= hi) consider(p.end);
    // d/dtau (T/m) = 0 <=> slope m + k T^2 = 0, a quadratic in tau (see header).
    const double s = p.slope, t0 = p.thrust0;
    std::vector<double> roots;
    roots_inside(0.5 * k * s * s, k * s * t0, s * (loaded_mass - k * p.impulse0) + k * t0 * t0,
                 std::max(0.0, lo - p.start), std::min(p.h, hi - p.start), &roots);
    for (double tau : roots) consider(p.start + tau);
  }
  return range;
}

std::vector<TimeInterval> thrust_to_weight_intervals(const ThrustCurve& curve,
                                                     double loaded_mass, double gravity,
                                                     double lower, double upper) {
  const double k = depletion_rate(curve);
  std::vector<TimeInterval> out;
  for (const Piece& p : pieces(curve)) {
    // T - c m g = 0 with T = t0 + s tau, m = m_L - k (I0 + t0 tau + s tau^2 / 2).
    std::vector<double> cuts{0.0, p.h};
    for (double c : {lower, upper}) {
      const double cg = c * gravity;
      roots_inside(0.5 * cg * k * p.slope, p.slope + cg * k * p.thrust0,
                   p.thrust0 - cg * (loaded_mass - k * p.impulse0), 0.0, p.h, &cuts);
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
      const double u = cuts[j], v = cuts[j + 1];
      if (!(v > u)) continue;
      const double mid = 0.5 * (u + v);
      const double thrust = p.thrust0 + p.slope * mid;
      const double mass = loaded_mass - k * piece_impulse(p, mid);
      const double ratio = thrust / (mass * gravity);
      if (!(ratio > lower && ratio < upper)) continue;
      const double start = u == 0.0 ? p.start : p.start + u;
      const double end = v == p.h ? p.end : p.start + v;
      if (!out.empty() && out.back().end == start) out.back().end = end;
      else out.push_back({start, end});
    }
  }
  return out;
}

ThrustCurve scale_thrust(const ThrustCurve& curve, double scale) {
  assert(scale > 0.0);
  ThrustCurve out = curve;
  for (ThrustPoint& p : out.points) p.thrust *= scale;
  return out;
}

ThrustCurve stretch_burn_time(const ThrustCurve& curve, double stretch) {
  assert(stretch > 0.0);
  ThrustCurve out = curve;
  for (ThrustPoint& p : out.points) {
    p.time *= stretch;
    p.thrust /= stretch;
  }
  return out;
}

double time_since_ignition(double t, double ignition_time, double ignition_delay) {
  return t - ignition_time - ignition_delay;
}

ThrustCurve disperse(const ThrustCurve& curve, const MotorDispersion& dispersion) {
  return stretch_burn_time(scale_thrust(curve, dispersion.thrust_scale),
                           dispersion.burn_time_stretch);
}

char impulse_class(double total_impulse) {
  double upper = 2.5;
  if (!(total_impulse > 1.25)) return '?';
  for (char c = 'A'; c <= 'Z'; ++c, upper *= 2.0)
    if (total_impulse <= upper) return c;
  return '?';
}

}  // namespace unthrottled
