#include "unthrottled/controller/sampled_loop.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled {

SampledLoop::SampledLoop(SampledPlant plant, FlightComputer* computer,
                         DiscreteLawSettings settings, SampleClock clock)
    : plant_(std::move(plant)), computer_(computer), settings_(settings), clock_(clock) {
  if (plant_.model == PlantModel::kActuator && !plant_.actuator)
    throw std::invalid_argument("sampled flight: the actuator model needs an actuator");
}

void SampledLoop::sample(double t, const State& body) {
  if (clock_.control_at(step_))
    latest_ = computer_->step(t, quantize_state(body, settings_.sensor_step));
  if (clock_.servo_at(step_)) servo_ = servo_angle(settings_, plant_.delta_max, latest_.delta);
  const double applied = plant_.model == PlantModel::kAveraged ? latest_.delta_bar : servo_;
  held_log_.push_back({applied, latest_.delta_bar, latest_.thrust_increment, latest_.amplitude});
  ++step_;
}

SampledLoop::Vector SampledLoop::initial_state(const State& x0) {
  sample(0.0, x0);
  primed_ = true;
  Vector x = Vector::Zero();
  x.head<kStateDim>() = x0;
  if (plant_.model == PlantModel::kActuator) x[state::kDeltaAct] = servo_;
  return x;
}

void SampledLoop::begin_step(double t, const Vector& x) {
  if (primed_) {
    primed_ = false;
    return;
  }
  sample(t, x.head<kStateDim>());
}

SampledLoop::Vector SampledLoop::derivative(double t, const Vector& x) const {
  const State body = x.head<kStateDim>();
  const Vehicle v = plant_.plant_at(t);
  Vector dx = Vector::Zero();
  switch (plant_.model) {
    case PlantModel::kFull:
      dx.head<kStateDim>() = full_dynamics<double>(body, servo_, v);
      break;
    case PlantModel::kAveraged: {  // the mean input held, its angle within the limit
      const Input u(std::clamp(latest_.delta_bar, -plant_.delta_max, plant_.delta_max),
                    latest_.thrust_increment);
      dx.head<kStateDim>() = averaged_dynamics<double>(body, u, v);
      break;
    }
    case PlantModel::kActuator:
      dx.head<kStateDim>() = full_dynamics<double>(body, x[state::kDeltaAct], v);
      dx[state::kDeltaAct] = x[state::kDeltaActRate];
      dx[state::kDeltaActRate] = actuator_acceleration(*plant_.actuator, servo_,
                                                       x[state::kDeltaAct], x[state::kDeltaActRate]);
      break;
  }
  return dx;
}

FlightRecord fly_with_computer(const FlightSetup& setup, FlightComputer* computer) {
  SampledPlant plant{setup.model, setup.plant, setup.plant_motor, setup.actuator,
                     setup.law.vehicle.delta_max};
  SampledLoop loop(std::move(plant), computer, setup.sampling,
                   sample_clock(setup.sampling, setup.options.step));
  const SampledLoop::Vector x0 = loop.initial_state(setup.initial_state);
  const auto result = simulate(loop, 0.0, x0, setup.options);
  // The command held over the step from each state (the last state: the last one held).
  const std::vector<ControlSample>& held = loop.held();
  return flight_record(setup.model, result, [&](std::size_t i) {
    ControlSample c = held[std::min(i, held.size() - 1)];
    if (setup.model == PlantModel::kActuator) c.delta = result.x[i][state::kDeltaAct];  // applied
    return c;
  });
}

FlightRecord fly_sampled(const FlightSetup& setup) {
  const bool integral = setup.integral && !setup.tracking && !setup.plant_motor &&
                        setup.model == PlantModel::kFull;  // as fly() for the continuous law
  LawComputer computer(setup.law, setup.reference, setup.tracking,
                       integral ? setup.integral : nullptr, setup.sampling.control_period());
  return fly_with_computer(setup, &computer);
}

}  // namespace unthrottled
