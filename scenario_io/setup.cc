#include "unthrottled/scenario/setup.h"

#include "unthrottled/scenario/scenario_dispersions.h"

#include <numbers>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/controller/spatial_lqr.h"

namespace unthrottled {

LqrResult scenario_lqr(const Scenario& s) {
  return hover_lqr(s.vehicle, s.controller.q_diag, s.controller.r_diag);
}

std::shared_ptr<const Motor> scenario_motor(const Scenario& s) {
  return s.motor ? std::make_shared<const Motor>(*s.motor) : nullptr;
}

OscillatoryLaw scenario_law(const Scenario& s, const GainMatrix& gains) {
  OscillatoryLaw law = make_oscillatory_law(s.vehicle, gains, s.controller.nu_hz,
                                            s.controller.thrust_factor_model);
  law.motor = scenario_motor(s);
  return law;
}

std::shared_ptr<const Tracking> scenario_tracking(const Scenario& s, const LqrResult& hover,
                                                  ReferenceTrajectory reference) {
  auto tracking = std::make_shared<Tracking>();
  if (s.tracking.gains == TrackingSettings::Gains::kConstant) {
    tracking->gains = constant_gain_schedule(gain_matrix(hover));
  } else {
    StateMatrix terminal = hover.P;
    if (!s.tracking.terminal_weight.empty())
      terminal = Eigen::Map<const State>(s.tracking.terminal_weight.data()).asDiagonal();
    tracking->gains = time_varying_lqr(reference, s.controller.q_diag, s.controller.r_diag,
                                       terminal, s.tracking.riccati_substeps);
  }
  tracking->reference = std::move(reference);
  return tracking;
}

std::shared_ptr<const GuidancePlan> scenario_guidance_plan(const Scenario& s, const LqrResult& hover,
                                                           const PlanProblem& problem,
                                                           const PlanResult& result) {
  if (!s.guidance) throw InputError(s.file + ": guidance: the scenario has no guidance section");
  auto plan = std::make_shared<GuidancePlan>();
  plan->settings = *s.guidance;
  plan->problem = problem;
  plan->initial = result;
  if (s.dispersions && s.dispersions->model == DispersedModel::kActuator) plan->actuator = s.actuator;
  // The constant gains of each reference are the hover LQR of the vehicle it was planned
  // for (the estimated one in flight, the truth one for the oracle): the pre-flight
  // reference's vehicle is the scenario's, so its gains are `hover`.
  plan->make_tracking = [s, hover](ReferenceTrajectory reference) {
    const Vehicle& v = reference.vehicle;
    const bool nominal = v.thrust == s.vehicle.thrust && v.mass == s.vehicle.mass &&
                         v.inertia == s.vehicle.inertia && v.lever_arm == s.vehicle.lever_arm;
    const LqrResult design =
        nominal ? hover : hover_lqr(v, s.controller.q_diag, s.controller.r_diag);
    return scenario_tracking(s, design, std::move(reference));
  };
  return plan;
}

FlightSetup scenario_flight(const Scenario& s, PlantModel model, const OscillatoryLaw& law) {
  if (model == PlantModel::kActuator && !s.actuator)
    throw InputError(s.file + ": --model actuator needs an 'actuator' section in the scenario");
  FlightSetup f;
  f.model = model;
  f.plant = s.vehicle;
  f.plant_motor = law.motor;
  f.law = law;
  f.reference = hover_reference(s.vehicle, s.setpoint);
  f.actuator = s.actuator;
  if (s.controller.integral_weights && model == PlantModel::kFull)
    f.integral = std::make_shared<const IntegralAction>(integral_action_lqr(
        s.vehicle, s.controller.q_diag, s.controller.r_diag, *s.controller.integral_weights));
  f.initial_state = s.initial_state;
  f.options.step = s.step;
  f.options.t_max = s.t_max;
  f.options.stop_at_touchdown = s.stop_at_touchdown;
  f.sampling = s.controller.sampling;
  return f;
}

LqrResult scenario_spatial_lqr(const Scenario& s) {
  if (!s.spatial) throw InputError(s.file + ": the scenario has no spatial section");
  return spatial::hover_lqr(s.spatial->vehicle, s.spatial->q_diag, s.spatial->r_diag);
}

spatial::FlightSetup scenario_spatial_flight(const Scenario& s, PlantModel model) {
  if (model == PlantModel::kActuator && !s.actuator)
    throw InputError(s.file + ": --model actuator needs an 'actuator' section in the scenario");
  const SpatialSettings& sp = *s.spatial;  // scenario_spatial_lqr checked it
  const spatial::GainMatrix gains = spatial::gain_matrix(sp.vehicle, scenario_spatial_lqr(s));
  spatial::FlightSetup f;
  f.model = model;
  f.plant = sp.vehicle;
  f.law = spatial::make_law(sp.vehicle, gains, s.controller.nu_hz, s.controller.thrust_factor_model,
                            sp.oscillation);
  f.law.motor = scenario_motor(s);  // nominal T(t); the truth flies the same motor
  f.plant_motor = f.law.motor;
  f.reference = spatial::hover_reference(sp.vehicle, sp.setpoint_position, sp.setpoint_roll);
  f.reference.r.segment<3>(spatial::error::kVx) = sp.setpoint_velocity;
  if (s.controller.integral_weights) {  // the horizontal weight on px and py alike
    const Eigen::Vector2d& w = *s.controller.integral_weights;
    f.integral = std::make_shared<const spatial::IntegralAction>(spatial::integral_action_lqr(
        sp.vehicle, sp.q_diag, sp.r_diag, spatial::Integrals(w[0], w[0], w[1])));
  }
  f.actuator = s.actuator;
  f.initial_state = sp.initial_state;
  f.options.step = s.step;
  f.options.t_max = s.t_max;
  f.options.stop_at_touchdown = s.stop_at_touchdown;
  return f;
}

spatial::FlightSetup scenario_spatial_hover(const Scenario& s, PlantModel model) {
  spatial::FlightSetup f = scenario_spatial_flight(s, model);
  f.reference.r.segment<3>(spatial::error::kVx).setZero();
  return f;
}

spatial::CampaignSetup scenario_spatial_campaign(const Scenario& s) {
  const spatial::FlightSetup f = scenario_spatial_flight(s, PlantModel::kFull);
  const SpatialSettings& sp = *s.spatial;
  spatial::CampaignSetup c;
  c.vehicle = f.plant;
  c.law = f.law;
  c.reference = f.reference;
  c.integral = f.integral;
  c.actuator = s.actuator;
  c.initial_state = f.initial_state;
  c.options = f.options;
  c.dispersions = spatial::matched(scenario_dispersions(s));
  c.dispersions.attitude[2] = sp.spreads.roll;
  c.dispersions.rate[2] = sp.spreads.roll_rate;
  c.dispersions.roll_torque = sp.spreads.roll_torque;
  c.target = sp.setpoint_position.head<2>();
  return c;
}

}  // namespace unthrottled
