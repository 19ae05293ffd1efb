// Files of a closed-loop flight: trajectory.csv (one row per RK4 step) and summary.json.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/controller/flight.h"

namespace unthrottled {

/// CSV with header t,px,pz,vx,vz,theta,q,delta,delta_bar,dT,A (SI, angles in rad).
std::string trajectory_csv(const FlightRecord& flight);

/// Summary: model, stop_reason, touchdown {t, px, vx, vz, theta_deg} (null without
/// touchdown), final state, peaks of |theta|, |q|, |delta| in degrees, steps, and the law
/// (gains, setpoint, feed-forward) so plots can split the inputs into their parts.
nlohmann::ordered_json flight_summary(const Scenario& scenario, const FlightSetup& setup,
                                      const FlightRecord& flight);

/// Writes both files into `dir` (created if needed).
void write_flight(const std::string& dir, const Scenario& scenario, const FlightSetup& setup,
                  const FlightRecord& flight);

}  // namespace unthrottled
