#include "unthrottled/controller/flight.h"

#include <stdexcept>

#include "unthrottled/controller/sampled_loop.h"

namespace unthrottled {
namespace {

template <class System>
FlightRecord record(const System& system, const typename System::Vector& x0,
                    const FlightSetup& setup) {
  const auto result = simulate(system, 0.0, x0, setup.options);
  return flight_record(setup.model, result,
                       [&](std::size_t i) { return system.sample(result.t[i], result.x[i]); });
}

}  // namespace

FlightRecord fly(const FlightSetup& setup) {
  if (setup.sampling.discrete()) return fly_sampled(setup);
  switch (setup.model) {
    case PlantModel::kFull:
      if (setup.integral && !setup.tracking && !setup.plant_motor) {  // integrators start at 0
        IntegralClosedLoop::Vector x0 = IntegralClosedLoop::Vector::Zero();
        x0.head<kStateDim>() = setup.initial_state;
        return record(IntegralClosedLoop{setup.plant, setup.law, setup.reference, *setup.integral}, x0, setup);
      }
      return record(FullClosedLoop{{setup.plant, setup.law, setup.reference, setup.tracking,
                                    setup.plant_motor},
                                   {}},
                    setup.initial_state, setup);
    case PlantModel::kAveraged:
      return record(AveragedClosedLoop{setup.plant, setup.law, setup.reference, setup.tracking,
                                       setup.plant_motor},
                    setup.initial_state, setup);
    case PlantModel::kActuator: {
      if (!setup.actuator) throw std::invalid_argument("fly: the actuator model needs an actuator");
      const ActuatorClosedLoop system{
          {setup.plant, setup.law, setup.reference, setup.tracking, setup.plant_motor},
          {},
          *setup.actuator};
      ActuatorClosedLoop::Vector x0;
      x0.head<kStateDim>() = setup.initial_state;
      const Guidance g = guidance_at(setup.law, setup.reference, setup.tracking.get(), 0.0);
      x0[state::kDeltaAct] = oscillatory_tvc_at_phase(setup.law, g.gains,
                                                      oscillation_phase_sin(setup.law, 0.0),
                                                      setup.initial_state, g.reference,
                                                      law_thrust_at(setup.law, 0.0))
                                 .delta;
      x0[state::kDeltaActRate] = 0.0;
      return record(system, x0, setup);
    }
  }
  throw std::invalid_argument("fly: unknown plant model");
}

}  // namespace unthrottled
