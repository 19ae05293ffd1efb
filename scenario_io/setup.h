// From a validated scenario to the objects the libraries work on: the hover LQR design,
// the oscillatory law, and the setup of a closed-loop flight.
#pragma once

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/guidance/in_flight_guidance.h"

namespace unthrottled {

/// Hover LQR of the scenario's vehicle and weights (eqs. 49-53).
LqrResult scenario_lqr(const Scenario& s);

/// The scenario's motor as the law, plant and reference share it (null without one).
std::shared_ptr<const Motor> scenario_motor(const Scenario& s);

/// The law with the scenario's frequency, thrust-factor model and the given gains, and the
/// scenario's motor as its nominal thrust.
OscillatoryLaw scenario_law(const Scenario& s, const GainMatrix& gains);

/// The tracking guidance of the scenario for `reference`: the hover gains (`constant`) or
/// TVLQR along it (`tvlqr`, terminal weight the hover CARE solution unless given).
std::shared_ptr<const Tracking> scenario_tracking(const Scenario& s, const LqrResult& hover,
                                                  ReferenceTrajectory reference);

/// What every guided flight of the scenario shares: its guidance section, the pre-flight
/// problem and solution, and the scenario's tracking (constant or TVLQR gains) of each
/// re-planned reference. Throws InputError without a guidance section.
std::shared_ptr<const GuidancePlan> scenario_guidance_plan(const Scenario& s, const LqrResult& hover,
                                                           const PlanProblem& problem,
                                                           const PlanResult& result);

/// Setpoint regulation flight of the scenario with `model` (hover feed-forward); the truth
/// plant has the law's motor.
FlightSetup scenario_flight(const Scenario& s, PlantModel model, const OscillatoryLaw& law);

/// Hover LQR of a spatial scenario's vehicle and weights (controller/spatial_lqr.h).
LqrResult scenario_spatial_lqr(const Scenario& s);

/// Setpoint regulation flight of a spatial scenario with `model`: the spatial law with the
/// hover LQR gains, the scenario's oscillation and frequency; with a motor, the law's nominal
/// and the plant's truth T(t), m(t), J(t) are the scenario's motor. Throws InputError for a
/// planar scenario or kActuator without an actuator section.
spatial::FlightSetup scenario_spatial_flight(const Scenario& s, PlantModel model);

/// The Monte Carlo campaign of a spatial scenario: its regulation law to the setpoint (the
/// full model's flight setup), the `dispersions:` section's spreads on every axis alike
/// (spatial::matched, the motor's included) with the `spatial.dispersions` roll spreads, the
/// setpoint's px, py as the target.
spatial::CampaignSetup scenario_spatial_campaign(const Scenario& s);

/// scenario_spatial_flight held at the setpoint as hover (its velocity 0): what `floquet`
/// analyses.
spatial::FlightSetup scenario_spatial_hover(const Scenario& s, PlantModel model);

}  // namespace unthrottled
