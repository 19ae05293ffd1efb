#include "unthrottled/controller/spatial_flight.h"

#include <stdexcept>

namespace unthrottled::spatial {

FlightRecord fly(const FlightSetup& setup) {
  const LoopParts parts{setup.plant, setup.law, setup.reference, setup.tracking};
  auto record = [&](const auto& system, const auto& x0) {
    const auto result = simulate(system, 0.0, x0, setup.options);
    return flight_record<FlightRecord, kStateDim>(
        setup.model, result, [&](std::size_t i) { return system.sample(result.t[i], result.x[i]); });
  };
  switch (setup.model) {
    case PlantModel::kFull: return record(FullClosedLoop{parts, {}}, setup.initial_state);
    case PlantModel::kAveraged: return record(AveragedClosedLoop{parts}, setup.initial_state);
    case PlantModel::kActuator: {
      if (!setup.actuator) throw std::invalid_argument("fly: the actuator model needs an actuator");
      const ActuatorClosedLoop system{parts, {}, *setup.actuator};
      ActuatorClosedLoop::Vector x0 = ActuatorClosedLoop::Vector::Zero();
      x0.head<kStateDim>() = setup.initial_state;
      const Guidance g = guidance_at(setup.law, setup.reference, setup.tracking.get(), 0.0);
      const Command c = oscillatory_tvc_at_phase(setup.law, g.gains, oscillation_phase(setup.law, 0.0),
                                                 setup.initial_state, g.reference,
                                                 law_thrust_at(setup.law, 0.0));
      x0[state::kDelta1Act] = c.delta[0];
      x0[state::kDelta2Act] = c.delta[1];
      return record(system, x0);
    }
  }
  throw std::invalid_argument("fly: unknown plant model");
}

}  // namespace unthrottled::spatial
