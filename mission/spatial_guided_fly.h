// Guided flights of the spatial lander: the pre-flight spatial plan flown on the spatial
// dispersed loop (campaign/spatial_dispersed_loop.h) against a truth vehicle, tracked open
// loop or re-planned in flight (guidance/spatial_guidance.h) with the scenario's
// `guidance:` settings (the defaults where it has none).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "unthrottled/guidance/spatial_guidance.h"
#include "unthrottled/mission/spatial_plan_run.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {

/// What every guided flight of the scenario shares: its guidance settings, the pre-flight
/// problem and solved plan, the scenario's tracking law. Throws InputError where the plan
/// did not solve.
std::shared_ptr<const spatial::GuidancePlan> spatial_guidance_plan(const Scenario& s, const SpatialPlanRun& run);

struct SpatialGuidedFlight {
  spatial::DispersedFlight flight;
  std::vector<spatial::ReplanRecord> replans;  ///< empty when flown open loop
  spatial::ForceEstimate estimate;             ///< the estimator's at touchdown (guided)
  double position_error = 0.0;  ///< m, horizontal distance from the plan's target at the end
  double speed = 0.0;           ///< m/s, |v| at the end
};

/// The scenario's full model (ideal gimbal) with the truth vehicle `truth`, the nominal law
/// tracking `initial` (null: the pre-flight plan of `plan`), the law sampling at every RK4 step.
spatial::DispersedClosedLoop spatial_guided_loop(const Scenario& s, const spatial::GuidancePlan& plan,
                                                 const spatial::Vehicle& truth,
                                                 std::shared_ptr<const spatial::Tracking> initial = nullptr);

/// The plan of `plan` flown by the scenario's full model (ideal gimbal, no noise or delay)
/// against the truth vehicle `truth` from the scenario's initial state: with `guided`
/// re-planned in flight (a re-plan the touchdown vz window leaves no landing widened for
/// `touchdown_speed_max`, m/s, where given), else tracking the pre-flight plan; the flight
/// starts on `initial` where given (a reference read from a file).
SpatialGuidedFlight fly_spatial_guided(const Scenario& s, std::shared_ptr<const spatial::GuidancePlan> plan,
                                       const spatial::Vehicle& truth, bool guided,
                                       std::optional<double> touchdown_speed_max = std::nullopt,
                                       std::shared_ptr<const spatial::Tracking> initial = nullptr);

/// The guided flight of `fly` on a spatial scenario with a guidance section: the nominal
/// truth (the scenario's vehicle) re-planned in flight, the speed bound of the scenario's
/// touchdown criteria (its dispersions section) for widened re-plans. As JSON: the stop,
/// the touchdown's horizontal distance and speed, the re-plans (each t, status, applied,
/// warm, widened, iterations, horizon) and the final estimate. `initial`: the tracking the
/// flight starts on (null: the plan's; `track` gives its reference's).
nlohmann::ordered_json spatial_guided_json(const Scenario& s, const SpatialPlanRun& run,
                                           std::shared_ptr<const spatial::Tracking> initial = nullptr);

/// replans.csv of a spatial guided flight: t,t_active,status,applied,warm_iterate,widened,
/// iterations,solve_ms,horizon_s,touchdown_time_s,thrust_scale,thrust_scale_sigma,force_x_n,
/// force_y_n,force_z_n. solve_ms is the wall time (the only column that differs between two
/// runs of the same flight).
std::string spatial_replans_csv(const std::vector<spatial::ReplanRecord>& replans);

/// trajectory.csv of a dispersed spatial flight: t, the 13 state names, delta_bar_1,
/// delta_bar_2, A, delta_1, delta_2 (the gimbal `loop` commands at the step start) and
/// roll_torque: the truth at every step start with the held command, and the touchdown.
std::string spatial_dispersed_trajectory_csv(const std::vector<spatial::DispersedSample>& trace,
                                             const spatial::DispersedClosedLoop& loop);

/// The guided flight of `fly --dispersed-run run --seed seed`: run `run` of the scenario's
/// campaign (montecarlo's draws, sensor noise and delay; the default spreads without a
/// dispersions section, as the planar one) flown guided from the solved plan
/// `plan` and, on the same truth, tracking it open loop. Writes trajectory.csv (guided),
/// open_loop_trajectory.csv and replans.csv into `dir` (atomically). As JSON: truth, run,
/// seed, the guided and open_loop outcomes (stop, time, position error, speed, tilt,
/// success), the re-plans' summary (replans_summary_json) and the guided trajectory against
/// the plan (spatial_comparison_json).
nlohmann::ordered_json fly_spatial_dispersed_guided(const Scenario& s, const SpatialPlanRun& plan, int run,
                                                    std::uint64_t seed, const std::string& dir);

}  // namespace unthrottled
