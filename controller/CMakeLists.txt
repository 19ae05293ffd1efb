unthrottled_add_library(controller
  lqr.cc
  oscillatory_law.cc
  closed_loop.cc
  flight.cc
  reference_trajectory.cc
  tvlqr.cc
  integral_action.cc
  pitch_swing.cc
  discrete_law.cc
  sampled_loop.cc
  spatial_law.cc
  spatial_lqr.cc
  spatial_closed_loop.cc
  spatial_integral_action.cc
  spatial_flight.cc
  spatial_reference.cc
  spatial_tvlqr.cc)
unthrottled_precompile_headers(controller <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector>)
target_link_libraries(unthrottled_controller PUBLIC unthrottled::sim)
