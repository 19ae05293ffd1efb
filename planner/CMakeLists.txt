find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_subdirectory(kkt)
set(UNTHROTTLED_INTERNAL_DIRS kkt)
# The compressed transcription's and the second-order derivatives' internals (reached through
# collocation_nlp.h's make_collocation and transcription.h); *_detail.h are internal anyway.
set(UNTHROTTLED_INTERNAL_HEADERS compressed_transcription.h compressed_form_impl.h second_order.h
    spatial_transcription.h spatial_compressed.h)
unthrottled_add_library(planner
  transcription.cc
  transcription_derivatives.cc
  transcription_solution.cc
  compressed_transcription.cc
  collocation_nlp.cc
  motor_phase.cc
  planned_trajectory.cc
  spatial_plan.cc
  spatial_transcription.cc
  spatial_transcription_derivatives.cc
  spatial_compressed.cc
  spatial_transcription_solution.cc
  spatial_motor_phase.cc
  planner.cc
  solve.cc
  interior_point.cc
  interior_point_step.cc
  interior_point_kkt.cc
  ipopt_solver.cc
  ipopt_timers.cc)
# Compiled on its own: IpoptSolver's private state holds a type of the file's anonymous
# namespace, which GCC reports (-Wsubobject-linkage) once the file is included in a batch.
set_source_files_properties(ipopt_solver.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
unthrottled_precompile_headers(planner <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector>)
target_link_libraries(unthrottled_planner PUBLIC unthrottled::sim
                      PRIVATE PkgConfig::IPOPT unthrottled_kkt)
