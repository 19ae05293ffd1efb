// One closed-loop flight of the spatial lander: the spatial law with a chosen plant model,
// integrated by the one RK4 loop until touchdown or t_max, the law's outputs logged.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/spatial_closed_loop.h"
#include "unthrottled/controller/spatial_integral_action.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {

struct FlightSetup {
  PlantModel model = PlantModel::kFull;
  Vehicle plant;  ///< truth vehicle (loaded, with a plant_motor)
  std::shared_ptr<const Motor> plant_motor;  ///< set: truth T(t), m(t), J(t) of a solid motor
  Law law;  ///< law.motor: its nominal T(t)
  Reference reference;
  std::optional<Actuator> actuator;  ///< required for PlantModel::kActuator (both axes)
  std::shared_ptr<const Tracking> tracking;  ///< set: follow a planned reference
  /// set: the law with integral action (every model), its integrators starting at 0
  std::shared_ptr<const IntegralAction> integral;
  State initial_state = upright_at_rest(Eigen::Vector3d::Zero());
  SimulationOptions options;
};

struct FlightRecord {
  PlantModel model = PlantModel::kFull;
  std::vector<double> t;               ///< s
  std::vector<State> x;                ///< body state at t
  std::vector<ControlSample> control;  ///< law outputs at t (applied angles for the actuator)
  StopReason stop_reason = StopReason::kTMax;
  long steps = 0;
};

/// Flies `setup`; the actuators start at rest at the law's first command. The record holds
/// the body states (the integrators are not logged, as in the planar flight).
/// Throws std::invalid_argument for kActuator without an actuator.
FlightRecord fly(const FlightSetup& setup);

}  // namespace unthrottled::spatial
