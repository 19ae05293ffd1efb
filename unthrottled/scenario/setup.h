// From a validated scenario to the objects the libraries work on: the hover LQR design,
// the oscillatory law, and the setup of a closed-loop flight.
#pragma once

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/oscillatory_law.h"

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

/// Setpoint regulation flight of the scenario with `model` (hover feed-forward); the truth
/// plant has the law's motor.
FlightSetup scenario_flight(const Scenario& s, PlantModel model, const OscillatoryLaw& law);

}  // namespace unthrottled
