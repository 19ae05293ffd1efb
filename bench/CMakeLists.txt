find_package(benchmark REQUIRED)
# One benchmark program per bench/*.cc.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(source ${BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if((name STREQUAL "bench_floquet" AND NOT TARGET analysis) OR
     (name STREQUAL "bench_planner" AND NOT TARGET planner) OR
     (name STREQUAL "bench_campaign" AND NOT TARGET campaign))
    continue()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE app_lib benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE UNTHROTTLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
