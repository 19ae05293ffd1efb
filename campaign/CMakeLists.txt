find_package(NLopt REQUIRED)
add_library(campaign
  random.cc
  dispersed_closed_loop.cc
  monte_carlo.cc
  landing_window.cc
  tuner.cc)
target_link_libraries(campaign PUBLIC controller sim Eigen3::Eigen PRIVATE NLopt::nlopt)
