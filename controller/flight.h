// One closed-loop flight: the oscillatory law with a chosen plant model, integrated by
// fixed-step RK4 until touchdown or t_max, with the law's outputs logged at every step.
#pragma once

#include <optional>
#include <vector>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/integral_action.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled {

struct FlightSetup {
  PlantModel model = PlantModel::kFull;
  Vehicle plant;                    ///< truth vehicle (loaded, with a motor)
  std::shared_ptr<const Motor> plant_motor;  ///< set: truth T(t), m(t), J(t) of a solid motor
  OscillatoryLaw law;
  Reference reference;
  std::optional<Actuator> actuator;  ///< required for PlantModel::kActuator
  std::shared_ptr<const Tracking> tracking;  ///< set: follow a planned reference
  std::shared_ptr<const IntegralAction> integral;  ///< set (kFull, no tracking): IntegralClosedLoop
  State initial_state = State::Zero();
  SimulationOptions options;
};

struct FlightRecord {
  PlantModel model = PlantModel::kFull;
  std::vector<double> t;              ///< s
  std::vector<State> x;               ///< body state at t
  std::vector<ControlSample> control;  ///< law outputs at t (applied angle for the actuator)
  StopReason stop_reason = StopReason::kTMax;
  long steps = 0;
};

/// Flies `setup`; the actuator starts at rest at the law's first command.
/// Throws std::invalid_argument for kActuator without an actuator.
FlightRecord fly(const FlightSetup& setup);

namespace detail {
/// The one way a flight is recorded, for every lander model: `system` flown from x0 by the
/// RK4 loop, each sample's body state (the first kBodyDim components) and law outputs.
template <class Record, int kBodyDim, class System>
Record record_flight(const System& system, const typename System::Vector& x0, PlantModel model,
                     const SimulationOptions& options) {
  const auto result = simulate(system, 0.0, x0, options);
  Record out;
  out.model = model;
  out.stop_reason = result.stop_reason;
  out.steps = result.steps;
  out.t = result.t;
  out.x.reserve(result.x.size());
  out.control.reserve(result.x.size());
  for (std::size_t i = 0; i < result.x.size(); ++i) {
    out.x.push_back(result.x[i].template head<kBodyDim>());
    out.control.push_back(system.sample(result.t[i], result.x[i]));
  }
  return out;
}
}  // namespace detail

}  // namespace unthrottled
