find_package(Eigen3 3.4 REQUIRED NO_MODULE)
unthrottled_add_library(sim
  thrust_factor.cc
  dynamics.cc
  vehicle.cc
  motor.cc
  propulsion.cc
  spatial_dynamics.cc
  attitude.cc
  gimbal_oscillation.cc)
unthrottled_precompile_headers(sim <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector>)
target_link_libraries(unthrottled_sim PUBLIC Eigen3::Eigen)
