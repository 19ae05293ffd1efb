// runs.csv's columns of a spatial campaign and a spatial run as its row
// (mission/montecarlo_run.h holds the job, the records and the files).
#pragma once

#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/mission/montecarlo_run.h"

namespace unthrottled {

/// The draws (scales, initial state with angles in degrees, actuator, misalignment in
/// degrees, wind, roll torque, delay, and the motor's thrust scale, burn-time stretch and
/// ignition delay as the planar columns: 1, 1, 0 without a motor) and the outcome (stop
/// time, final p, v, tilt and roll in degrees, position error, speed, tilt and largest tilt
/// in degrees) of a spatial run.
const RunColumns& spatial_run_columns();

RunRow spatial_run_row(const spatial::RunOutcome& o);

}  // namespace unthrottled
