# Whole jobs on a scenario as library calls: plan (orchestration, samples, plan.json),
# simulate, track and fly (flights and their comparison with the plan), and the JSON the
# program's files hold.
find_package(nlohmann_json 3 REQUIRED)
unthrottled_add_library(mission
  plan_run.cc
  compare.cc
  compare_log.cc
  spatial_compare_log.cc
  flight_summary.cc
  mission.cc
  analysis_json.cc
  spatial_analysis_json.cc
  motor_report.cc
  window_tables.cc
  window_run.cc
  spatial_window_run.cc
  montecarlo_run.cc
  spatial_montecarlo_run.cc
  spatial_plan_run.cc
  spatial_fly.cc
  spatial_guided_fly.cc
  tune_objectives.cc
  number_text.cc
  c_export.cc
  c_export_text.cc)
unthrottled_precompile_headers(mission <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector> <nlohmann/json.hpp>)
target_link_libraries(unthrottled_mission PUBLIC unthrottled::scenario unthrottled::analysis unthrottled::planner
                      unthrottled::campaign unthrottled::parallel
                      unthrottled::controller unthrottled::sim nlohmann_json::nlohmann_json)
