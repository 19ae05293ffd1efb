find_package(benchmark REQUIRED)
# One program per bench/*.cc: bench_*.cc are Google Benchmark programs; any other is a plain
# measurement program with its own main (run once over many problems, not timed in a loop).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(source ${BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name MATCHES "^bench_")
    target_link_libraries(${name} PRIVATE app_lib benchmark::benchmark benchmark::benchmark_main)
  else()
    target_link_libraries(${name} PRIVATE app_lib)
  endif()
  target_compile_definitions(${name} PRIVATE UNTHROTTLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The independent plan checker, tests/support/plan_feasibility.h, for planner_robustness.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
