// Files of a closed-loop flight: trajectory.csv (one row per RK4 step) and summary.json
// (mission/flight_summary.h).
#pragma once

#include <string>

#include "unthrottled/controller/flight.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// CSV with header t,px,pz,vx,vz,theta,q,delta,delta_bar,dT,A (SI, angles in rad).
std::string trajectory_csv(const FlightRecord& flight);

/// Writes both files into `dir` (created if needed).
void write_flight(const std::string& dir, const Scenario& scenario, const FlightSetup& setup,
                  const FlightRecord& flight);

}  // namespace unthrottled
