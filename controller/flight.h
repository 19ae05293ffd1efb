// One closed-loop flight: the oscillatory law with a chosen plant model, integrated by
// fixed-step RK4 until touchdown or t_max, with the law's outputs logged at every step.
#pragma once

#include <optional>
#include <vector>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/discrete_law.h"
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
  DiscreteLawSettings sampling;  ///< discrete(): the sampled law of controller/sampled_loop.h
};

struct FlightRecord {
  PlantModel model = PlantModel::kFull;
  std::vector<double> t;              ///< s
  std::vector<State> x;               ///< body state at t
  std::vector<ControlSample> control;  ///< law outputs at t (applied angle for the actuator)
  StopReason stop_reason = StopReason::kTMax;
  long steps = 0;
};

/// The record of a flight of `model` from its simulation result, for every lander model:
/// the body states (the first kBodyDim components) and the control of sample i from
/// `control(i)`.
template <class Record = FlightRecord, int kBodyDim = kStateDim, class Vector, class Control>
Record flight_record(PlantModel model, const SimulationResult<Vector>& result, Control&& control) {
  Record out;
  out.model = model;
  out.stop_reason = result.stop_reason;
  out.steps = result.steps;
  out.t = result.t;
  out.x.reserve(result.x.size());
  out.control.reserve(result.x.size());
  for (std::size_t i = 0; i < result.x.size(); ++i) {
    out.x.push_back(result.x[i].template head<kBodyDim>());
    out.control.push_back(control(i));
  }
  return out;
}

/// Flies `setup`; the actuator starts at rest at the law's first command. A discrete law
/// (setup.sampling.discrete()) flies through fly_sampled (controller/sampled_loop.h).
/// Throws std::invalid_argument for kActuator without an actuator.
FlightRecord fly(const FlightSetup& setup);


}  // namespace unthrottled
