// Files of a guided flight: replans.csv (one row per re-plan) and the flown trajectory.csv
// of the dispersed closed loop's truth, and the summary fields of the re-plans.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/guidance/in_flight_guidance.h"

namespace unthrottled {

/// t,t_active,status,applied,iterations,solve_ms,horizon_s,touchdown_time_s,thrust_scale,
/// thrust_scale_sigma,force_x_n,force_z_n. solve_ms is the measured wall time (the only
/// column that differs between two runs of the same flight).
std::string replans_csv(const std::vector<ReplanRecord>& replans);

/// t,px,pz,vx,vz,theta,q,delta_bar,A,delta: the truth at every step start with the held
/// command (delta at the step start), and the touchdown state.
std::string guided_trajectory_csv(const std::vector<DispersedSample>& trace, const OscillatoryLaw& law);

/// replans, failures, applied, iterations and solve_ms (wall) p50/p95/p99.
nlohmann::ordered_json replans_json(const std::vector<ReplanRecord>& replans);

}  // namespace unthrottled
