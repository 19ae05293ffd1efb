unthrottled_add_library(guidance
  planned_reference.cc
  thrust_estimator.cc
  spatial_thrust_estimator.cc
  spatial_motor_replan.cc
  spatial_guidance.cc
  ignition_estimator.cc
  stretched_motor.cc
  motor_replan.cc
  in_flight_guidance.cc
  guided_run.cc
  spatial_guided_run.cc
  guided_window.cc)
unthrottled_precompile_headers(guidance <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector>)
target_link_libraries(unthrottled_guidance PUBLIC unthrottled::campaign unthrottled::planner
                      unthrottled::controller unthrottled::sim)
