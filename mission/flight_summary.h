// What summary.json says about one closed-loop flight.
#pragma once

#include <nlohmann/json.hpp>

#include "unthrottled/controller/flight.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// Summary: model, stop_reason, touchdown {t, px, vx, vz, theta_deg} (null without
/// touchdown), final state, peaks of |theta|, |q|, |delta| in degrees, steps, and the law
/// (gains, setpoint, feed-forward) so plots can split the inputs into their parts.
nlohmann::ordered_json flight_summary(const Scenario& scenario, const FlightSetup& setup,
                                      const FlightRecord& flight);

}  // namespace unthrottled
