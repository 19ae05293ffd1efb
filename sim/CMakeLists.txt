add_library(sim
  thrust_factor.cc
  dynamics.cc
  vehicle.cc
  motor.cc
  propulsion.cc)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC Eigen3::Eigen)
