// Files of a closed-loop flight: trajectory.csv (one row per RK4 step) and summary.json
// (mission/flight_summary.h).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "unthrottled/controller/flight.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// CSV with header t,px,pz,vx,vz,theta,q,delta,delta_bar,dT,A (SI, angles in rad).
std::string trajectory_csv(const FlightRecord& flight);

/// Writes both files into `dir` (created if needed).
void write_flight(const std::string& dir, const Scenario& scenario, const FlightSetup& setup,
                  const FlightRecord& flight);

/// CSV of a spatial flight: t, the 13 state components (spatial/spatial_state.h names),
/// tilt, roll (reduced attitude), delta_1, delta_2, delta_bar_1, delta_bar_2, dT, A,
/// roll_torque (SI, angles in rad).
std::string spatial_trajectory_csv(const spatial::FlightRecord& flight);

/// Writes trajectory.csv and summary.json of a spatial flight into `dir`; `guidance`, where
/// given, is summary.json's "guidance" (the guided flight of `track`).
void write_spatial_flight(const std::string& dir, const Scenario& scenario,
                          const spatial::FlightSetup& setup, const spatial::FlightRecord& flight,
                          const nlohmann::ordered_json* guidance = nullptr);

}  // namespace unthrottled
