// A solid motor installed in the vehicle: thrust T(t), mass m(t) and pitch inertia J(t) as
// functions of flight time, for the dynamics, the law, LQR/TVLQR and the planner.
// Wraps a ThrustCurve (sim/motor.h) and its CurveTable, so one evaluation is a binary search
// and a few flops.
#pragma once

#include <vector>

#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/spatial_vehicle.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// Thrust, mass and inertia at one instant, with their time derivatives.
struct MotorSample {
  double thrust = 0.0;        ///< T, N
  double thrust_rate = 0.0;   ///< dT/dt, N/s (the slope of the piece t lies on)
  double mass = 0.0;          ///< m, kg
  double mass_rate = 0.0;     ///< dm/dt = -m_prop T / I_total, kg/s
  double inertia = 0.0;       ///< J, kg m^2
  double inertia_rate = 0.0;  ///< dJ/dt, kg m^2/s
};

class Motor {
 public:
  Motor() = default;
  /// `curve` must satisfy curve_problem(curve).empty(). The vehicle's loaded mass and
  /// inertia (motor included, before ignition) come with each call below.
  Motor(const ThrustCurve& curve, double ignition_time = 0.0, bool scale_inertia = true);

  const ThrustCurve& curve() const { return curve_; }
  double ignition_time() const { return ignition_time_; }  ///< s, flight time of ignition
  double burn_time() const { return table_.burn_time(); }  ///< s, from ignition
  double burnout_time() const { return ignition_time_ + burn_time(); }  ///< s, flight time
  bool scale_inertia() const { return scale_inertia_; }
  double total_impulse() const { return table_.total_impulse(); }

  /// T at flight time t, N: 0 before ignition and after burnout.
  double thrust(double t) const;
  /// I(t), N s delivered by flight time t.
  double impulse(double t) const;
  /// T, m, J and their rates at flight time t for a vehicle `loaded` at ignition.
  MotorSample sample(const Vehicle& loaded, double t) const;
  /// The vehicle at flight time t: `loaded` with thrust T(t), mass m(t), inertia J(t).
  Vehicle vehicle_at(const Vehicle& loaded, double t) const;

  /// The same motor lit at another flight time.
  Motor with_ignition_time(double ignition_time) const;

 private:
  ThrustCurve curve_;
  CurveTable table_;
  double ignition_time_ = 0.0;
  bool scale_inertia_ = true;
};

namespace spatial {
/// The spatial vehicle at flight time t: `loaded` (motor included, before ignition) with
/// thrust T(t), mass m(t) and, where the motor scales inertia, each of Jx, Jy, Jz in
/// proportion to m(t) (J / m held, as the planar J(t)).
Vehicle vehicle_at(const Motor& motor, const Vehicle& loaded, double t);
}  // namespace spatial

}  // namespace unthrottled
