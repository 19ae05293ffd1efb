find_package(NLopt REQUIRED)
unthrottled_add_library(campaign
  random.cc
  motor_dispersion.cc
  dispersed_closed_loop.cc
  spatial_dispersed_loop.cc
  spatial_monte_carlo.cc
  monte_carlo.cc
  landing_window.cc
  spatial_landing_window.cc
  tuner.cc)
unthrottled_precompile_headers(campaign <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector>)
target_link_libraries(unthrottled_campaign PUBLIC unthrottled::controller unthrottled::sim
                      PRIVATE unthrottled::parallel NLopt::nlopt)
