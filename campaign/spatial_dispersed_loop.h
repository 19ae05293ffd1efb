// The spatial law (controller/spatial_law.h) flying a perturbed spatial truth vehicle, the
// 3-D counterpart of dispersed_closed_loop.h: the truth vehicle carries the wind force, the
// two-axis misalignment and the roll-torque disturbance (sim/spatial_vehicle.h); the law sees
// the delayed state with sensor noise (position, velocity and body rates additive, the
// attitude turned by a small rotation about the body axes) and holds its mean gimbal angles,
// amplitude and roll torque over each RK4 step (sampled_dispersed_loop.h), the oscillation
// continuous inside the stages. State [x (13), delta_1, delta_2, delta_1', delta_2'] (the
// actuator part unused without an actuator). The spatial law here is continuous: a discrete
// law (rate_hz > 0) is refused where a scenario is read. With integral action the
// integrators are the law's own state, integrated from the sensed position by forward
// Euler over each control step (the held command's sample-and-hold; the discrete planar
// law's LawComputer integrates the same way), held in the HeldCommand. With a planned
// reference (`tracking`, what in-flight guidance replaces) the law tracks it instead.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/random.h"
#include "unthrottled/campaign/sampled_dispersed_loop.h"
#include "unthrottled/controller/discrete_law.h"
#include "unthrottled/controller/spatial_closed_loop.h"
#include "unthrottled/controller/spatial_integral_action.h"
#include "unthrottled/controller/spatial_law.h"
#include "unthrottled/sim/actuator.h"
#include "unthrottled/sim/propulsion.h"
#include "unthrottled/sim/simulate.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/spatial_vehicle.h"

namespace unthrottled::spatial {

/// The law's output held over one control step.
struct HeldCommand {
  Gimbal delta_bar = Gimbal::Zero();  ///< mean gimbal angles, body gimbal axes, rad
  double amplitude = 0.0;             ///< A(dT_cmd), rad
  double roll_torque = 0.0;           ///< N m (0 without a roll actuator)
  Integrals integrals = Integrals::Zero();  ///< xi after the sample (integral action), m s
};

/// 1-sigma white noise on what the law measures, drawn anew at every control sample.
struct SensorNoise {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, inertial axes
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< m/s, inertial axes
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();  ///< rad, a rotation about body x, y, z
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();      ///< rad/s, body rates
};

struct DispersedClosedLoop;

/// Runs at every control sample before the law, on the flight's own copy of the loop.
class StepSupervisor {
 public:
  virtual ~StepSupervisor() = default;
  virtual void sample(double t, const State& measured, DispersedClosedLoop* loop) = 0;
};

struct DispersedSample {
  double t = 0.0;
  State x = State::Zero();
  HeldCommand command;
};

struct DispersedClosedLoop {
  static constexpr int kBodyDim = kStateDim;
  static constexpr int kDim = kStateDim + 2 * kGimbalDim;
  static constexpr int kAltitude = state::kPz;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Body = State;
  using Held = HeldCommand;
  using Noise = SensorNoise;
  using Supervisor = StepSupervisor;
  using Sample = DispersedSample;

  Vehicle plant;                     ///< truth vehicle: wind, misalignment, roll torque
  std::shared_ptr<const Motor> plant_motor;  ///< set: truth T(t), m(t), J(t) of a solid motor
  Law law;                           ///< its vehicle is the nominal one
  Reference reference;
  std::optional<Actuator> actuator;  ///< truth actuator of each axis; empty: ideal gimbal
  DiscreteLawSettings sampling;      ///< continuous (the spatial law has no discrete form)
  std::shared_ptr<const IntegralAction> integral;  ///< set: the law with integral action
  /// set: the tracking law follows this plan (integral action, which regulates, is then off)
  std::shared_ptr<const Tracking> tracking;
  double control_period = 0.0;       ///< s, between the law's samples (the RK4 step)

  /// y = x + noise: position, velocity, rates additive, the attitude q (x) exp(n/2)
  /// (normals drawn in that order, components with 1-sigma 0 skipped).
  State measurement(const State& delayed, const SensorNoise& noise, RunRandom* random) const;
  /// The law's held command from the state it reads at sample time t; with integral action
  /// from held->integrals, which it then advances by control_period under the gate.
  void command(double t, const State& measured, HeldCommand* held) const;
  void servo_update(HeldCommand*) const {}  ///< no servo of its own (continuous law)
  /// The body state x0 with each actuator at rest at the held command's angle.
  Vector at_rest(const State& x0, const HeldCommand& held) const;
  /// The gimbal angles the law commands at oscillation phase `phase` under the held
  /// command, limited.
  Gimbal commanded_gimbal(const Phase& phase, const HeldCommand& held) const;
  /// The truth vehicle at time t (loaded `plant` with the motor's T, m, J).
  Vehicle plant_at(double t) const { return plant_motor ? vehicle_at(*plant_motor, plant, t) : plant; }
  Vector derivative(double t, const Vector& x, const HeldCommand& held) const;
  /// x' of the truth vehicle `truth` with the oscillation's phase at t given (the two
  /// middle RK4 stages share both).
  Vector derivative_at_phase(const Phase& phase, const Vector& x, const HeldCommand& held,
                             const Vehicle& truth) const;
  Vector step(double t, const Vector& x, double h, const HeldCommand& held, const Vector& k1) const;
};

/// What one dispersed spatial flight ends with; max_tilt the largest angle of z_b from vertical.
using DispersedFlight = DispersedFlightOf<State>;

/// Flies `loop` from x0 on the one RK4 loop (sim/simulate.h) with the law sampling and
/// holding at each step start; noise from `random`, the measurement `delay_steps` old.
DispersedFlight fly_dispersed(const DispersedClosedLoop& loop, const State& x0,
                              const SimulationOptions& options, const SensorNoise& noise,
                              int delay_steps, RunRandom* random,
                              StepSupervisor* supervisor = nullptr,
                              std::vector<DispersedSample>* trace = nullptr);

}  // namespace unthrottled::spatial
