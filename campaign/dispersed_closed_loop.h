// The oscillatory-TVC law (eqs. 41-46) flying a perturbed truth vehicle, with what the
// nominal closed loops of controller/closed_loop.h leave out: a constant disturbance force
// (wind), a gimbal misalignment bias, sensor noise on the state the law sees, and a control
// delay. The law is a sampled-data controller at the RK4 step: at each step start t_k it
// reads the measurement y_k = x(t_k - d) + n_k (d a whole number of steps, n_k white
// noise), and holds its state feedback (amplitude A and mean angle delta_sf) over the step,
// while the oscillation A sin(w t) stays continuous inside the RK4 stages. With a discrete
// law (`sampling`, controller/discrete_law.h) it samples at the control rate instead, on the
// quantized measurement, and the servo holds the commanded angle between its updates. The gimbal angle
// acting on the body is delta_cmd + misalignment, directly or through the second-order
// actuator. The wind is the truth vehicle's force (Vehicle::force_x, force_z), as in every
// model. State [x (6), delta_act, delta_act'] (the last two unused without actuator).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/random.h"
#include "unthrottled/campaign/sampled_dispersed_loop.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/discrete_law.h"
#include "unthrottled/sim/actuator.h"
#include "unthrottled/sim/simulate.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/vehicle.h"

namespace unthrottled {

/// The law's output held over one control step: A and delta_sf under the oscillation
/// A sin(w t) of the RK4 stages, or, for a discrete law, the servo's held angle.
struct HeldCommand {
  double amplitude = 0.0;  ///< A(dT_cmd), rad
  double delta_bar = 0.0;  ///< delta_sf, rad
  bool angle_held = false;  ///< discrete law: the gimbal holds `angle`
  double angle = 0.0;       ///< rad, the servo's angle (angle_held)
  double commanded_angle = 0.0;  ///< rad, the law's gimbal angle at its last sample (discrete law)
};

class StepSupervisor;
struct DispersedSample;

struct DispersedClosedLoop {
  static constexpr int kDim = 8;
  static constexpr int kBodyDim = kStateDim;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Body = State;
  using Held = HeldCommand;
  using Noise = State;  ///< 1-sigma per state component
  using Supervisor = StepSupervisor;
  using Sample = DispersedSample;

  Vehicle plant;                  ///< truth vehicle, with the wind as its force_x, force_z
  OscillatoryLaw law;             ///< its vehicle is the nominal one
  Reference reference;
  std::shared_ptr<const Tracking> tracking;  ///< set: follow a planned reference
  std::optional<Actuator> actuator;          ///< truth actuator; empty: ideal gimbal
  double misalignment = 0.0;                 ///< rad, added to the commanded angle
  std::shared_ptr<const Motor> plant_motor;  ///< set: truth T(t), m(t), J(t) of a solid motor
  DiscreteLawSettings sampling;              ///< discrete(): the law at its control rate

  /// The truth vehicle at time t.
  Vehicle plant_at(double t) const { return plant_motor ? plant_motor->vehicle_at(plant, t) : plant; }
  /// The law's held command from the measured state at sample time t.
  HeldCommand command(double t, const State& measured) const;
  /// The same into `held` (A, delta_sf and the commanded angle; the servo's angle kept).
  void command(double t, const State& measured, HeldCommand* held) const;
  /// The discrete law's servo update: it takes the commanded angle, quantized and limited.
  void servo_update(HeldCommand* held) const;
  /// What the law sees of the body state `delayed`: white noise of 1-sigma `noise` per
  /// component (drawn from `random` in component order), then the sensor's quantization.
  State measurement(const State& delayed, const State& noise, RunRandom* random) const;
  /// The body state x0 with the actuator at rest at the held command's angle.
  Vector at_rest(const State& x0, const HeldCommand& held) const;
  /// x' at time t under the held command.
  Vector derivative(double t, const Vector& x, const HeldCommand& c) const;
  /// x' with sin(w t) given, under the held command, for the truth vehicle plant_at(t).
  Vector derivative_at_phase(double sin_phase, const Vector& x, const HeldCommand& c,
                             const Vehicle& plant_now) const;
  /// One RK4 step of h from (t, x) under c (the oscillation phase advances inside).
  Vector step(double t, const Vector& x, double h, const HeldCommand& c) const;
  /// The same with k1 = f(t, x) under c already known.
  Vector step(double t, const Vector& x, double h, const HeldCommand& c, const Vector& k1) const;
};

/// A sample-and-hold element at the control step start t_k, called before the law's
/// command with the measurement y_k the law sees: it may change what the law follows
/// (loop->tracking, loop->reference, loop->law), never the truth plant. Guidance that
/// re-plans in flight is one.
class StepSupervisor {
 public:
  virtual ~StepSupervisor() = default;
  virtual void sample(double t, const State& measured, DispersedClosedLoop* loop) = 0;
};

/// The truth at one step start of a dispersed flight, with the command held over the step.
struct DispersedSample {
  double t = 0.0;              ///< s
  State x = State::Zero();     ///< truth body state
  HeldCommand command;
};

/// What one dispersed flight ends with; max_tilt is the largest |theta|.
using DispersedFlight = DispersedFlightOf<State>;

/// Flies `loop` from the body state x0 (actuator at rest at the first command) with the
/// fixed-step loop of sim/simulate.h (steps of options.step up to options.t_max, touchdown
/// and divergence as there), the law sampling and holding at each step start.
/// Sensor noise of 1-sigma `noise` per component is drawn from `random` at every control
/// sample (every step for the continuous law); `delay_steps` >= 0 delays the measurement
/// by whole RK4 steps (the first state is used before it exists).
/// A `supervisor` (may be null) runs at every step start on a copy of `loop`; `trace`
/// (may be null) receives every step start and the touchdown state.
DispersedFlight fly_dispersed(const DispersedClosedLoop& loop, const State& x0,
                              const SimulationOptions& options, const State& noise,
                              int delay_steps, RunRandom* random,
                              StepSupervisor* supervisor = nullptr,
                              std::vector<DispersedSample>* trace = nullptr);

}  // namespace unthrottled
