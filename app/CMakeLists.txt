file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
# A module's commands are built only with the module (see UNTHROTTLED_SKIP_MODULES).
if(NOT TARGET analysis)
  list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_analysis.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/floquet_record.cc)
endif()
if(NOT TARGET campaign)
  list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_montecarlo.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/cmd_tune.cc ${CMAKE_CURRENT_SOURCE_DIR}/cmd_window.cc)
endif()
if(NOT TARGET planner)
  list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_plan.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/plan_run.cc ${CMAKE_CURRENT_SOURCE_DIR}/cmd_fly.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/cmd_window.cc)
endif()
# Everything but main() is a library so tests can drive the commands in-process.
add_library(app_lib OBJECT ${APP_SOURCES})
target_link_libraries(app_lib PUBLIC controller sim parallel yaml-cpp CLI11::CLI11
                      nlohmann_json::nlohmann_json)
foreach(module analysis planner campaign)
  if(TARGET ${module})
    target_link_libraries(app_lib PUBLIC ${module})
  endif()
endforeach()
add_executable(unthrottled main.cc)
target_link_libraries(unthrottled PRIVATE app_lib)
set_target_properties(unthrottled PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
