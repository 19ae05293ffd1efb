// What summary.json says about one closed-loop flight.
#pragma once

#include <nlohmann/json.hpp>

#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// Summary: model, stop_reason, touchdown {t, px, vx, vz, theta_deg} (null without
/// touchdown), final state, peaks of |theta|, |q|, |delta| in degrees, steps, and the law
/// (gains, setpoint, feed-forward) so plots can split the inputs into their parts.
nlohmann::ordered_json flight_summary(const Scenario& scenario, const FlightSetup& setup,
                                      const FlightRecord& flight);

/// The same for a spatial flight: touchdown {t, px, py, vx, vy, vz, tilt_deg, roll_deg,
/// miss_m (horizontal distance to the setpoint), speed_m_s}, final state, peaks of the tilt,
/// the roll rate and |delta|, steps, and the law's gains (rows delta_bar_1, delta_bar_2,
/// dT, roll torque on the 12 error coordinates) and setpoint.
nlohmann::ordered_json spatial_flight_summary(const Scenario& scenario,
                                              const spatial::FlightSetup& setup,
                                              const spatial::FlightRecord& flight);

}  // namespace unthrottled
