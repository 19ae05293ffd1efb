// Files of a guided flight: replans.csv (one row per re-plan) and the flown trajectory.csv
// of the dispersed closed loop's truth, and the summary fields of the re-plans; the guided
// flight of `fly` and `track` (beside the open-loop one on the same truth).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/guidance/in_flight_guidance.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// t,t_active,status,applied,iterations,solve_ms,horizon_s,touchdown_time_s,thrust_scale,
/// thrust_scale_sigma,force_x_n,force_z_n,widened (1: planned with the widened touchdown vz
/// window of a weak motor),burn_time_stretch,burn_time_stretch_sigma (a solid motor's
/// estimated s; 1, 0 without a motor). solve_ms is the measured wall time (the only column that differs
/// between two runs of the same flight).
std::string replans_csv(const std::vector<ReplanRecord>& replans);

/// t,px,pz,vx,vz,theta,q,delta_bar,A,delta: the truth at every step start with the held
/// command (delta at the step start), and the touchdown state.
std::string guided_trajectory_csv(const std::vector<DispersedSample>& trace, const OscillatoryLaw& law);

/// replans, failures, applied, iterations and solve_ms (wall) p50/p95/p99.
nlohmann::ordered_json replans_json(const std::vector<ReplanRecord>& replans);

/// Which truth a guided flight flies: the nominal one (dispersed_run < 0) or run
/// `dispersed_run` of the scenario's dispersions drawn with `seed` (as montecarlo draws it).
struct GuidedTruth {
  int dispersed_run = -1;
  std::uint64_t seed = 1;
};

/// The guided flight of the scenario's guidance section (and, on the same truth, the
/// open-loop one) in the dispersed closed loop. The flight starts on `tracking` (the
/// pre-flight reference the law follows); the re-plans start from `run` (its problem and
/// solution). With a motor and guidance.design_thrust_scale != 1 the guided flight instead
/// commands and follows the design motor's plan (as montecarlo_job builds it). Writes
/// trajectory.csv, open_loop_trajectory.csv and replans.csv into `guided_dir`; returns truth, guided and open_loop outcomes, replans (with a motor also
/// ignition: planned_s, estimated_s and thrust_scale of the ignition fit), and the comparison
/// of the guided trajectory with the reference samples in `planned_csv`.
nlohmann::ordered_json fly_guided(const Scenario& s, const PlanRun& run,
                                  const std::shared_ptr<const Tracking>& tracking,
                                  const GuidedTruth& truth, const std::string& planned_csv,
                                  const std::string& guided_dir);

/// The guided flight's lines on stdout: per law (open_loop, guided) stop, time, position
/// error, speed and success, then the re-plan count and failures, from fly_guided's JSON.
void print_guided_summary(const nlohmann::ordered_json& guidance);

}  // namespace unthrottled
