#include "unthrottled/controller/spatial_flight.h"

#include <stdexcept>

namespace unthrottled::spatial {
namespace {

// The state of `System` with `body` first and the rest (actuator at rest, integrators) 0.
template <class System, class Body>
typename System::Vector extended(const Body& body) {
  typename System::Vector x = System::Vector::Zero();
  x.template head<Body::RowsAtCompileTime>() = body;
  return x;
}

}  // namespace

FlightRecord fly(const FlightSetup& setup) {
  if (setup.integral && setup.tracking)
    throw std::invalid_argument("fly: integral action regulates to a setpoint; it has no tracking form");
  const LoopParts parts{setup.plant, setup.law, setup.reference, setup.tracking, setup.plant_motor};
  auto record = [&](const auto& system, const auto& x0) {
    const auto result = simulate(system, 0.0, x0, setup.options);
    return flight_record<FlightRecord, kStateDim>(
        setup.model, result, [&](std::size_t i) { return system.sample(result.t[i], result.x[i]); });
  };
  const IntegralAction* integral = setup.integral.get();
  switch (setup.model) {
    case PlantModel::kFull: {
      const FullClosedLoop loop{parts, {}};
      if (!integral) return record(loop, setup.initial_state);
      using Loop = IntegralClosedLoop<FullClosedLoop>;
      return record(Loop{loop, {}, *integral}, extended<Loop>(setup.initial_state));
    }
    case PlantModel::kAveraged: {
      const AveragedClosedLoop loop{parts};
      if (!integral) return record(loop, setup.initial_state);
      using Loop = AveragedIntegralClosedLoop;
      return record(Loop{loop, *integral}, extended<Loop>(setup.initial_state));
    }
    case PlantModel::kActuator: {
      if (!setup.actuator) throw std::invalid_argument("fly: the actuator model needs an actuator");
      const ActuatorClosedLoop loop{parts, {}, *setup.actuator};
      ActuatorClosedLoop::Vector x0 = extended<ActuatorClosedLoop>(setup.initial_state);
      // The first command: the integral action's (xi = 0: the state gains) or the plain law's.
      const Guidance g = guidance_at(setup.law, setup.reference, setup.tracking.get(), 0.0);
      const GainMatrix& gains = integral ? integral->state_gains : g.gains;
      const Command c = oscillatory_tvc_at_phase(setup.law, gains, oscillation_phase(setup.law, 0.0),
                                                 setup.initial_state, g.reference,
                                                 law_thrust_at(setup.law, 0.0));
      x0[state::kDelta1Act] = c.delta[0];
      x0[state::kDelta2Act] = c.delta[1];
      if (!integral) return record(loop, x0);
      using Loop = IntegralClosedLoop<ActuatorClosedLoop>;
      return record(Loop{loop, {}, *integral}, extended<Loop>(x0));
    }
  }
  throw std::invalid_argument("fly: unknown plant model");
}

}  // namespace unthrottled::spatial
