find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
# Everything but main() is a library so tests can drive the commands in-process.
add_library(app_lib OBJECT ${APP_SOURCES})
target_include_directories(app_lib PUBLIC ${PROJECT_SOURCE_DIR})  # "app/x.h"
target_link_libraries(app_lib PUBLIC unthrottled::mission unthrottled::scenario unthrottled::analysis
                      unthrottled::planner unthrottled::campaign unthrottled::guidance unthrottled::controller
                      unthrottled::sim unthrottled::parallel CLI11::CLI11
                      nlohmann_json::nlohmann_json)
if(UNTHROTTLED_PRECOMPILE_HEADERS)
  target_precompile_headers(app_lib PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>)
endif()
# Compiled eleven files at a time (a unity build): CLI11's and the JSON library's inline code
# is generated once per batch instead of once per command file (cmd_montecarlo.cc alone: 15 s
# CPU). Names in one file's anonymous namespace must not repeat another's.
set_target_properties(app_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 11)
add_executable(unthrottled main.cc)
target_link_libraries(unthrottled PRIVATE app_lib)
set_target_properties(unthrottled PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS unthrottled RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
