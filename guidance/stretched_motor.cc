#include "unthrottled/guidance/stretched_motor.h"

namespace unthrottled {
namespace {

// The nominal curve's time of the stretched motor's flight time t = t_ign + tau.
double stretched_time(const Motor& motor, double t, double stretch) {
  return motor.ignition_time() + (t - motor.ignition_time()) / stretch;
}

}  // namespace

StretchedThrust stretched_thrust(const Motor& motor, const Vehicle& loaded, double t, double stretch) {
  const double s = stretch;
  const double tau = t - motor.ignition_time();
  const MotorSample m = motor.sample(loaded, stretched_time(motor, t, s));
  const double g = m.thrust / m.mass;
  const double g_rate = (m.thrust_rate * m.mass - m.thrust * m.mass_rate) / (m.mass * m.mass);
  return {g / s, -(g + g_rate * tau / s) / (s * s)};
}

double stretched_mass(const Motor& motor, const Vehicle& loaded, double t, double stretch) {
  return motor.vehicle_at(loaded, stretched_time(motor, t, stretch)).mass;
}

}  // namespace unthrottled
