// The files of a plan: DIR/reference.csv and DIR/plan.json, and the CLI's refusal of a
// failed solve.
#pragma once

#include <string>

#include "unthrottled/mission/plan_run.h"
#include "unthrottled/mission/spatial_plan_run.h"

namespace unthrottled {

/// Throws CliError with exit code 3 (mission/plan_run.h's plan_failure) when the solve
/// failed, after removing reference.csv and plan.json from `dir`.
void require_solved(const Scenario& s, const PlanRun& run, const std::string& dir);
void require_solved(const Scenario& s, const SpatialPlanRun& run, const std::string& dir);

/// reference.csv: columns t,px,pz,vx,vz,theta,q,delta_bar,dT,A, with a motor also tau,T,m
/// (planned_samples), numbers in their shortest round-trip form.
std::string reference_csv(const PlanRun& run);

/// Writes DIR/reference.csv and DIR/plan.json (atomically).
void write_plan(const std::string& dir, const Scenario& s, const PlanRun& run);
/// The spatial plan's: reference.csv of spatial_reference_csv, plan.json.
void write_plan(const std::string& dir, const Scenario& s, const SpatialPlanRun& run);

}  // namespace unthrottled
