// Closed loops of the spatial law (controller/spatial_law.h) with the three plant models:
// full dynamics, averaged dynamics under the averaged law, and full dynamics behind one
// second-order actuator per gimbal axis. Each is a system for the one RK4 loop
// (sim/simulate.h), its altitude component pz (kAltitude). The law regulates to `reference`
// with law.gains or, when `tracking` is set, follows a planned reference with a gain
// schedule (as the planar loops, controller/closed_loop.h). With `plant_motor` the truth
// thrust, mass and inertia (Jx, Jy, Jz alike) follow a solid motor at each stage's time
// (sim/propulsion.h spatial::vehicle_at; `plant` holds the loaded vehicle).
#pragma once

#include <memory>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/spatial_law.h"
#include "unthrottled/controller/spatial_reference.h"
#include "unthrottled/controller/spatial_tvlqr.h"
#include "unthrottled/sim/actuator.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/spatial_state.h"

namespace unthrottled::spatial {

/// Logged quantities of one evaluation of a closed loop.
struct ControlSample {
  Gimbal delta = Gimbal::Zero();      ///< gimbal angles applied to the body, rad
  Gimbal delta_bar = Gimbal::Zero();  ///< mean angles from the law, body gimbal axes, rad
  double thrust_increment = 0.0;      ///< dT, N
  double amplitude = 0.0;             ///< A, rad
  double roll_torque = 0.0;           ///< N m
};

/// A planned reference with its gain schedule, for tracking.
struct Tracking {
  ReferenceTrajectory reference;
  GainSchedule gains;
};

/// What the law follows at time t: the reference and the gains.
struct Guidance {
  Reference reference;
  GainMatrix gains;
};

/// Guidance at t: `tracking` when set, else (reference, law.gains).
Guidance guidance_at(const Law& law, const Reference& reference, const Tracking* tracking, double t);

/// What every closed loop holds: the truth vehicle (with its motor, when it has one), the
/// law and what it follows.
struct LoopParts {
  Vehicle plant;
  Law law;
  Reference reference;
  std::shared_ptr<const Tracking> tracking = nullptr;  ///< set: follow a planned reference
  std::shared_ptr<const Motor> plant_motor = nullptr;  ///< set: truth T(t), m(t), J(t)

  /// The truth vehicle at time t.
  Vehicle plant_at(double t) const { return plant_motor ? vehicle_at(*plant_motor, plant, t) : plant; }
};

struct FullClosedLoop : LoopParts, SharedPhaseSteps<FullClosedLoop> {
  static constexpr int kDim = kStateDim;
  static constexpr int kAltitude = state::kPz;
  using Vector = State;
  using Matrix = StateMatrix;

  Vector derivative(double t, const Vector& x) const;
  Vector derivative_at_phase(double t, const Phase& phase, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
  /// x' at time t and the logged sample under the law's command c (the integral loop's too).
  Vector derivative_under(double t, const Command& c, const Vector& x) const;
  ControlSample sample_under(const Command& c, const Vector& x) const;
};

struct AveragedClosedLoop : LoopParts {
  static constexpr int kDim = kStateDim;
  static constexpr int kAltitude = state::kPz;
  using Vector = State;
  using Matrix = StateMatrix;

  Vector derivative(double t, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
  /// x' and the logged sample at t under the averaged input u.
  Vector derivative_under(double t, const Input& u, const Vector& x) const;
  ControlSample sample_under(double t, const Input& u) const;
};

/// State [x (13), delta_1, delta_2, delta_1', delta_2'] (state::kDelta1Act ...).
struct ActuatorClosedLoop : LoopParts, SharedPhaseSteps<ActuatorClosedLoop> {
  static constexpr int kDim = kStateDim + 2 * kGimbalDim;
  static constexpr int kAltitude = state::kPz;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  Actuator actuator;

  Vector derivative(double t, const Vector& x) const;
  Vector derivative_at_phase(double t, const Phase& phase, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
  Vector derivative_under(double t, const Command& c, const Vector& x) const;
  ControlSample sample_under(const Command& c, const Vector& x) const;
};

}  // namespace unthrottled::spatial
