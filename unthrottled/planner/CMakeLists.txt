find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_subdirectory(kkt)
set(UNTHROTTLED_INTERNAL_DIRS kkt)
unthrottled_add_library(planner
  transcription.cc
  transcription_derivatives.cc
  transcription_solution.cc
  motor_phase.cc
  planned_trajectory.cc
  planner.cc
  ipopt_solver.cc)
unthrottled_precompile_headers(planner <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector>)
target_link_libraries(unthrottled_planner PUBLIC unthrottled::sim
                      PRIVATE PkgConfig::IPOPT unthrottled_kkt)
