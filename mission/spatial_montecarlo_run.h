// The spatial campaign's job and runs: regulation to the setpoint, or with a planner
// section the plan tracked open loop, guided in flight (guidance/spatial_guidance.h) or by
// the oracle's truth plan (guidance/spatial_guided_run.h); runs.csv's spatial columns and a
// spatial run as its row (mission/montecarlo_run.h holds the records and the files).
#pragma once

#include <cstdint>
#include <optional>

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

/// The plan a guided spatial solid-motor flight commands its ignition from: the scenario's
/// planned for its motor with T(t) scaled by guidance.design_thrust_scale; where the plan's
/// touchdown vz window leaves a weak design motor no landing, in the widened window
/// (motor_replan.h) from the planner's ignition guess (the planar design plan's).
SpatialPlanRun spatial_design_plan(const Scenario& s, double speed_max);

/// The scenario's campaign tracking the solved plan `plan` with the scenario's tracking
/// gains (spatial_tracking, as `fly` flies it; integral action off) and judged against the
/// planner's target; with a motor the law's is the scenario's lit at the plan's ignition.
spatial::CampaignSetup spatial_tracking_campaign(const Scenario& s, const SpatialPlanRun& plan);

/// The job of a spatial scenario (montecarlo_job checks the oracle flags first): its
/// campaign; with a planner section the landing planned once (plan_spatial_scenario), every
/// run tracking it with the scenario's tracking gains and judged against the planner's
/// target, guided when the scenario has a guidance section (unless no_guidance) or flown by
/// an oracle; with a motor the guided flights and the oracle after ignition command the
/// ignition of spatial_design_plan where guidance.design_thrust_scale != 1.
MonteCarloJob spatial_montecarlo_job(const Scenario& s, std::optional<OracleKnowledge> oracle, bool no_guidance);

/// Run `run` of the spatial job with `seed` as its runs.csv row (with its extras).
RunRow fly_spatial_montecarlo_row(const MonteCarloJob& job, std::uint64_t seed, int run);

}  // namespace unthrottled
