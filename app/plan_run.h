// Running the planner on a scenario and turning its result into files and references:
// shared by `plan`, `fly` and campaigns that fly a planned reference.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "unthrottled/scenario/scenario.h"
#include "unthrottled/controller/reference_trajectory.h"
#include "unthrottled/planner/planner.h"

namespace unthrottled {

struct PlanRun {
  PlanProblem problem;
  PlanResult result;
  InitialGuessKind guess = InitialGuessKind::kLqrFlight;
};

/// Plans the scenario from its configured initial guess, or from `warm_start` (a previous
/// reference.csv) when not empty. A failed solve is reported in result.status, not thrown;
/// bad input (no planner section, unreadable guess file) throws CliError exit 2.
PlanRun plan_scenario(const Scenario& s, const std::string& warm_start = "", bool verbose = false);

/// Throws CliError with exit code 3 naming Ipopt's status and the constraint most violated
/// when the solve failed, after removing reference.csv and plan.json from `dir`.
void require_solved(const Scenario& s, const PlanRun& run, const std::string& dir);

/// The reference samples: samples_per_segment rows per segment on [0, tf], from the
/// transcription's own interpolant; columns t,px,pz,vx,vz,theta,q,delta_bar,dT,A. With a
/// motor, t is flight time from 0: the coast (ballistic, inputs and A 0) up to the planned
/// ignition, then the powered phase; extra columns tau (t - ignition time), T and m (the
/// motor lit at the planned ignition; A from T(t)).
std::string reference_csv(const PlanRun& run);

/// plan.json: status, iterations, objective, tf, timings, defects, sizes, final state; with
/// a motor also ignition_time, powered_duration, touchdown_time, burnout_time,
/// ignition_altitude, ignition_speed, ignition_state, touchdown_thrust and touchdown_mass.
nlohmann::ordered_json plan_json(const Scenario& s, const PlanRun& run);

/// Writes DIR/reference.csv and DIR/plan.json (atomically).
void write_plan(const std::string& dir, const Scenario& s, const PlanRun& run);

/// The same samples as reference_csv, as a tracking reference for the scenario's vehicle
/// (with a motor: the motor lit at the planned ignition time).
ReferenceTrajectory planned_reference(const Scenario& s, const PlanRun& run);

}  // namespace unthrottled
