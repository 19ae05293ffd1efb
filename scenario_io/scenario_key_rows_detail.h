// The rows of the scenario key table (scenario_keys.cc), one function per part of a
// scenario file, and the helpers they share. Internal to the scenario library.
#pragma once

#include <numbers>
#include <string>
#include <vector>

#include "unthrottled/scenario/scenario_keys.h"
#include "unthrottled/sim/state.h"
#include "unthrottled/sim/units.h"

namespace unthrottled::key_rows {

inline KeyBound above(double lo) { return {KeyBound::Kind::kAbove, lo, 0.0}; }
inline KeyBound at_least(double lo) { return {KeyBound::Kind::kAtLeast, lo, 0.0}; }
inline KeyBound open(double lo, double hi) { return {KeyBound::Kind::kOpen, lo, hi}; }
inline KeyBound closed(double lo, double hi) { return {KeyBound::Kind::kClosed, lo, hi}; }
inline KeyBound open_closed(double lo, double hi) { return {KeyBound::Kind::kOpenClosed, lo, hi}; }

using namespace fields;  // the rows' field bindings (key_field.h)

// The keys of a state mapping and their units; the angles are degrees in the file.
inline const char* const kStateKeys[kStateDim] = {"px", "pz", "vx", "vz", "theta_deg", "q_deg_s"};
inline const char* const kStateUnits[kStateDim] = {"m", "m", "m/s", "m/s", "deg", "deg/s"};
/// Entry i of the State a state mapping reads into (radians from degrees for the angles).
inline KeyField state_entry(int i) { return element<State>(i, i >= state::kTheta ? kDeg : 1.0); }

/// name, description, vehicle, motor, controller, initial_state, setpoint, actuator,
/// simulation, tracking (scenario_key_rows.cc).
void add_vehicle_and_flight(std::vector<ScenarioKey>& t);
/// planner (scenario_key_rows_planner.cc).
void add_planner(std::vector<ScenarioKey>& t);
/// dispersions, window, guidance (scenario_key_rows_campaign.cc).
void add_campaigns(std::vector<ScenarioKey>& t);
/// spatial (scenario_key_rows_spatial.cc).
void add_spatial(std::vector<ScenarioKey>& t);

}  // namespace unthrottled::key_rows
