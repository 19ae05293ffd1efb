// A plant flown by a flight computer (controller/discrete_law.h) as a sampled system for
// sim/simulate.h: at each control sample (an RK4 step start) the computer reads the
// quantized state and returns a command; at each servo update the servo takes the latest
// command's angle, quantized; the angle (or, for the averaged model, the mean input) is held
// until the next update. The full, averaged and actuator plants of controller/closed_loop.h.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/discrete_law.h"
#include "unthrottled/controller/flight.h"

namespace unthrottled {

/// The truth side of a sampled flight.
struct SampledPlant {
  PlantModel model = PlantModel::kFull;
  Vehicle plant;                             ///< truth vehicle (loaded, with a motor)
  std::shared_ptr<const Motor> plant_motor;  ///< set: truth T(t), m(t), J(t)
  std::optional<Actuator> actuator;          ///< required for PlantModel::kActuator
  double delta_max = 0.0;                    ///< rad, the servo's travel

  Vehicle plant_at(double t) const { return plant_motor ? plant_motor->vehicle_at(plant, t) : plant; }
};

class SampledLoop {
 public:
  static constexpr int kDim = 8;  ///< [x (6), delta_act, delta_act'] (the last two unused without actuator)
  using Vector = Eigen::Matrix<double, kDim, 1>;

  /// `computer` must outlive the loop. Throws std::invalid_argument for kActuator without
  /// an actuator.
  SampledLoop(SampledPlant plant, FlightComputer* computer, DiscreteLawSettings settings,
              SampleClock clock);

  /// Takes the samples of t = 0 from the body state x0 and returns the loop state (the
  /// actuator at rest at the first servo angle).
  Vector initial_state(const State& x0);
  void begin_step(double t, const Vector& x);
  Vector derivative(double t, const Vector& x) const;
  /// The command held over each step so far, in step order.
  const std::vector<ControlSample>& held() const { return held_log_; }

 private:
  void sample(double t, const State& body);

  SampledPlant plant_;
  FlightComputer* computer_;
  DiscreteLawSettings settings_;
  SampleClock clock_;
  long step_ = 0;
  bool primed_ = false;   // the samples of step 0 were taken by initial_state
  GimbalCommand latest_;  // the computer's last command
  double servo_ = 0.0;    // rad, the angle the servo holds
  std::vector<ControlSample> held_log_;
};

/// Flies `setup` with its discrete law (setup.sampling.discrete()): the C++ law of
/// LawComputer through the sensor and servo of setup.sampling.
FlightRecord fly_sampled(const FlightSetup& setup);

/// Flies `setup`'s plant with `computer` in place of the C++ law (same sampling, sensor,
/// servo and loop as fly_sampled): software in the loop.
FlightRecord fly_with_computer(const FlightSetup& setup, FlightComputer* computer);

}  // namespace unthrottled
