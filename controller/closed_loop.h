// Closed loops of the oscillatory-TVC law with the three plant models of the paper
// (Sec. 3.2): full dynamics, averaged dynamics (eq. 47), and full dynamics behind the
// second-order gimbal actuator. Each is a system for sim/simulate.h and sim/rk4.h, with
// the exact Jacobian of its vector field for variational equations. The law regulates to
// `reference` with law.gains, or, when `tracking` is set, follows a planned reference with
// a gain schedule. With `plant_motor` the truth thrust, mass and inertia follow a solid
// motor (T(t), m(t), J(t); `plant` holds the loaded vehicle).
#pragma once

#include <memory>
#include <string>

#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/controller/tvlqr.h"
#include "unthrottled/sim/actuator.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// The three plant models a flight can use.
enum class PlantModel { kFull, kAveraged, kActuator };

const char* to_string(PlantModel model);
/// Parses "full" | "averaged" | "actuator"; returns false on anything else.
bool parse_plant_model(const std::string& word, PlantModel* model);

/// A planned reference with its gain schedule, for tracking.
struct Tracking {
  ReferenceTrajectory reference;
  GainSchedule gains;
};

/// Logged quantities of one evaluation of a closed loop.
struct ControlSample {
  double delta = 0.0;             ///< gimbal angle applied to the body, rad
  double delta_bar = 0.0;         ///< mean angle from the law, rad
  double thrust_increment = 0.0;  ///< dT, N
  double amplitude = 0.0;         ///< A, rad
};

/// What the law follows at time t: the reference and the gains.
struct Guidance {
  Reference reference;
  GainMatrix gains;
};

/// Guidance at t: `tracking` when set, else (reference, law.gains).
Guidance guidance_at(const OscillatoryLaw& law, const Reference& reference,
                     const Tracking* tracking, double t);

/// What every closed loop holds: the truth vehicle (with its motor, when it has one), the
/// law, and what the law follows.
struct LoopParts {
  Vehicle plant;
  OscillatoryLaw law;
  Reference reference;
  std::shared_ptr<const Tracking> tracking = nullptr;  ///< set: follow a planned reference
  std::shared_ptr<const Motor> plant_motor = nullptr;  ///< set: truth T(t), m(t), J(t)

  /// The truth vehicle at time t.
  Vehicle plant_at(double t) const { return plant_motor ? plant_motor->vehicle_at(plant, t) : plant; }
};

/// The RK4 step of a loop `Loop` whose time dependence goes through the oscillation phase
/// (oscillation_phase(loop.law, t): sin(w t), or its sin and cos): the two middle stages
/// share one evaluation of it (see sim/rk4.h for the step's contract).
template <class Loop>
struct SharedPhaseSteps {
  /// RK4 step from (t, x) with k1 = f(t, x) given.
  template <class Vector>
  Vector rk4_step(double t, const Vector& x, double h, const Vector& k1) const {
    return step(t, x, h, k1, static_cast<Vector*>(nullptr));
  }
  /// The same, also returning f(t + h, x_next) with the last stage's phase.
  template <class Vector>
  Vector rk4_step(double t, const Vector& x, double h, const Vector& k1, Vector* f_end) const {
    return step(t, x, h, k1, f_end);
  }

 private:
  template <class Vector>
  Vector step(double t, const Vector& x, double h, const Vector& k1, Vector* f_end) const {
    const Loop& loop = static_cast<const Loop&>(*this);
    const double t_mid = t + 0.5 * h, t_end = t + h;
    const auto s_mid = oscillation_phase(loop.law, t_mid);
    const auto s_end = oscillation_phase(loop.law, t_end);
    const Vector x_next = rk4_combine(
        x, h, k1, [&](const Vector& y) { return loop.derivative_at_phase(t_mid, s_mid, y); },
        [&](const Vector& y) { return loop.derivative_at_phase(t_end, s_end, y); });
    if (f_end) *f_end = loop.derivative_at_phase(t_end, s_end, x_next);
    return x_next;
  }
};

/// Full dynamics (eq. 12) under the law (eq. 46). `plant` is the truth vehicle.
struct FullClosedLoop : LoopParts, SharedPhaseSteps<FullClosedLoop> {
  static constexpr int kDim = 6;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  Vector derivative(double t, const Vector& x) const;
  Matrix jacobian(double t, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
  /// f at t with sin(w t) given; derivative(t, x) = derivative_at_phase(t, sin(w t), x).
  Vector derivative_at_phase(double t, double sin_phase, const Vector& x) const;
};

/// Averaged dynamics (eq. 35) under the averaged law (eq. 47).
struct AveragedClosedLoop : LoopParts {
  static constexpr int kDim = 6;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  Vector derivative(double t, const Vector& x) const;
  Matrix jacobian(double t, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
};

/// Full dynamics with the gimbal behind a second-order actuator; state
/// [x (6), delta_act, delta_act'] (state::kDeltaAct, state::kDeltaActRate).
struct ActuatorClosedLoop : LoopParts, SharedPhaseSteps<ActuatorClosedLoop> {
  static constexpr int kDim = 8;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  Actuator actuator;

  Vector derivative(double t, const Vector& x) const;
  Matrix jacobian(double t, const Vector& x) const;
  ControlSample sample(double t, const Vector& x) const;
  Vector derivative_at_phase(double t, double sin_phase, const Vector& x) const;
};

}  // namespace unthrottled
