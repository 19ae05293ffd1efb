// Reading a planned reference (the planner's reference.csv): for the tracking law, checked
// against the scenario's vehicle, or as the planner's initial guess.
#pragma once

#include <string>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/controller/spatial_reference.h"
#include "unthrottled/planner/plan_problem.h"

namespace unthrottled {

/// Reads `file` (columns t,px,pz,vx,vz,theta,q,delta_bar,dT,A, SI, angles in rad; more
/// columns are ignored). Fails with `FILE:LINE: what` (InputError) on a missing
/// column, fewer than 2 rows, time not strictly increasing, non-finite values, dT outside
/// [dT_min, 0] or |delta_bar| + A well above delta_max for this vehicle, or an A column that
/// disagrees with A(dT) for this scenario's thrust (a reference for another vehicle). With
/// a motor in the scenario the file must have the motor plan's `tau` column (t - t_ign):
/// the reference gets the motor lit at that ignition time, and T(t) replaces T above.
ReferenceTrajectory load_reference(const std::string& file, const Scenario& scenario);

/// A spatial plan's reference.csv (columns t, px, py, pz, vx, vy, vz, qw, qx, qy, qz, wx, wy,
/// wz, delta_bar_1, delta_bar_2, dT, A; more are ignored) for the spatial scenario's vehicle,
/// with the same checks (|delta_bar| the 2-norm), unit quaternions and, with a motor, the
/// `tau` column as above. InputError `FILE:LINE: what`.
spatial::ReferenceTrajectory load_spatial_reference(const std::string& file, const Scenario& scenario);

/// A previous plan's reference.csv as an initial guess (columns t,px,pz,vx,vz,theta,q,
/// delta_bar,dT; t starts at 0 and increases). A motor plan's `tau` column gives its
/// ignition time. Throws InputError `FILE:LINE: what`.
GuessTrajectory load_guess(const std::string& file);

}  // namespace unthrottled
