#include "unthrottled/sim/propulsion.h"

#include <algorithm>
#include <stdexcept>

namespace unthrottled {

Motor::Motor(const ThrustCurve& curve, double ignition_time, bool scale_inertia)
    : curve_(curve), ignition_time_(ignition_time), scale_inertia_(scale_inertia) {
  const std::string problem = curve_problem(curve);
  if (!problem.empty()) throw std::invalid_argument("motor " + curve.name + ": " + problem);
  table_ = CurveTable(curve);
}

double Motor::thrust(double t) const { return table_.thrust(t - ignition_time_); }

double Motor::impulse(double t) const { return table_.impulse(t - ignition_time_); }

MotorSample Motor::sample(const Vehicle& loaded, double t) const {
  MotorSample s;
  const double tau = t - ignition_time_;
  if (tau >= 0.0 && tau < burn_time()) {
    const int k = table_.piece(tau);
    s.thrust_rate = table_.slope(k);
    s.thrust = table_.knot_thrust()[k] + s.thrust_rate * (tau - table_.knot_time()[k]);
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

spatial::Vehicle spatial::vehicle_at(const Motor& motor, const spatial::Vehicle& loaded, double t) {
  unthrottled::Vehicle planar;  // the planar sample needs only the loaded mass and one inertia
  planar.mass = loaded.mass;
  planar.inertia = loaded.inertia[0];
  const MotorSample s = motor.sample(planar, t);
  spatial::Vehicle v = loaded;
  v.thrust = s.thrust;
  v.mass = s.mass;
  if (motor.scale_inertia()) v.inertia *= s.mass / loaded.mass;
  return v;
}

}  // namespace unthrottled
