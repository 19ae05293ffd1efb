// The `planner:` section of a scenario: validating it in PlannerSettings, and the
// PlanProblem of a scenario. Its keys, units, defaults and bounds are described in
// the scenario key table (scenario_keys.h, printed as docs/scenarios.md). With a `motor:`
// section the plan coasts from the initial state to an ignition time it chooses, then
// flies the powered descent; a motor plan starts from the ignition guess
// (planner/motor_phase.h) unless initial_guess is file.
#pragma once

#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/planner/spatial_plan.h"

namespace unthrottled {

struct Scenario;

/// The section's checks across keys and against the scenario (its vehicle, motor and initial
/// state), after read_keys read its keys into `p`; reads final_time_s, which fixes tf_min and
/// tf_max. Throws InputError `FILE:LINE: planner.key: what` (exit 2).
void check_planner_settings(YamlReader& reader, const Scenario& s, PlannerSettings* p);

/// The planning problem of a scenario; throws InputError if it has no planner section.
PlanProblem scenario_plan_problem(const Scenario& s);

/// The default initial guess: the averaged closed-loop LQR flight (hover LQR, setpoint
/// regulation, PlantModel::kAveraged) from the scenario's start; it lands, so it is a
/// nearly feasible guess. Samples at the RK4 steps, t from 0.
GuessTrajectory scenario_lqr_guess(const Scenario& s);

/// The planning problem of a spatial scenario (planner/spatial_plan.h): its spatial vehicle,
/// oscillation and initial state with the planner section, and its motor if it has one (the
/// spatial vehicle then holds the loaded mass and inertia); throws InputError without either.
spatial::PlanProblem scenario_spatial_plan_problem(const Scenario& s);

/// The spatial LQR guess: the averaged regulation flight of scenario_spatial_flight.
spatial::GuessTrajectory scenario_spatial_lqr_guess(const Scenario& s);

}  // namespace unthrottled
