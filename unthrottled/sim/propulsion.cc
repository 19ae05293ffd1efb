#include "unthrottled/sim/propulsion.h"

#include <algorithm>
#include <stdexcept>

namespace unthrottled {

Motor::Motor(const ThrustCurve& curve, double ignition_time, bool scale_inertia)
    : curve_(curve), ignition_time_(ignition_time), scale_inertia_(scale_inertia) {
  const std::string problem = curve_problem(curve);
  if (!problem.empty()) throw std::invalid_argument("motor " + curve.name + ": " + problem);
  knot_time_.clear();
  knot_thrust_.clear();
  knot_impulse_.clear();
  for (const ThrustPoint& p : curve_knots(curve)) {
    if (!knot_time_.empty()) {
      const double dt = p.time - knot_time_.back();
      knot_impulse_.push_back(knot_impulse_.back() + 0.5 * dt * (p.thrust + knot_thrust_.back()));
    } else {
      knot_impulse_.push_back(0.0);
    }
    knot_time_.push_back(p.time);
    knot_thrust_.push_back(p.thrust);
  }
}

int Motor::piece(double tau) const {
  const auto it = std::upper_bound(knot_time_.begin(), knot_time_.end(), tau);
  return static_cast<int>(it - knot_time_.begin()) - 1;
}

double Motor::thrust(double t) const {
  const double tau = t - ignition_time_;
  if (tau < 0.0 || tau >= burn_time()) return 0.0;
  const int k = piece(tau);
  const double slope =
      (knot_thrust_[k + 1] - knot_thrust_[k]) / (knot_time_[k + 1] - knot_time_[k]);
  return knot_thrust_[k] + slope * (tau - knot_time_[k]);
}

double Motor::impulse(double t) const {
  const double tau = t - ignition_time_;
  if (tau <= 0.0) return 0.0;
  if (tau >= burn_time()) return total_impulse();
  const int k = piece(tau);
  const double s = tau - knot_time_[k];
  const double slope =
      (knot_thrust_[k + 1] - knot_thrust_[k]) / (knot_time_[k + 1] - knot_time_[k]);
  return knot_impulse_[k] + s * (knot_thrust_[k] + 0.5 * slope * s);
}

MotorSample Motor::sample(const Vehicle& loaded, double t) const {
  MotorSample s;
  const double tau = t - ignition_time_;
  if (tau >= 0.0 && tau < burn_time()) {
    const int k = piece(tau);
    s.thrust_rate = (knot_thrust_[k + 1] - knot_thrust_[k]) / (knot_time_[k + 1] - knot_time_[k]);
    s.thrust = knot_thrust_[k] + s.thrust_rate * (tau - knot_time_[k]);
  }
  const double burn_per_impulse = curve_.propellant_mass / total_impulse();  // kg / (N s)
  s.mass = loaded.mass - burn_per_impulse * impulse(t);
  s.mass_rate = -burn_per_impulse * s.thrust;
  const double inertia_per_mass = scale_inertia_ ? loaded.inertia / loaded.mass : 0.0;
  s.inertia = scale_inertia_ ? inertia_per_mass * s.mass : loaded.inertia;
  s.inertia_rate = inertia_per_mass * s.mass_rate;
  return s;
}

Vehicle Motor::vehicle_at(const Vehicle& loaded, double t) const {
  const MotorSample s = sample(loaded, t);
  Vehicle v = loaded;
  v.thrust = s.thrust;
  v.mass = s.mass;
  v.inertia = s.inertia;
  return v;
}

Motor Motor::with_ignition_time(double ignition_time) const {
  Motor m = *this;
  m.ignition_time_ = ignition_time;
  return m;
}

}  // namespace unthrottled
