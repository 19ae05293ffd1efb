find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
# Everything but main() is a library so tests can drive the commands in-process.
add_library(app_lib OBJECT ${APP_SOURCES})
target_link_libraries(app_lib PUBLIC unthrottled::mission unthrottled::scenario unthrottled::analysis
                      unthrottled::planner unthrottled::campaign unthrottled::guidance unthrottled::controller
                      unthrottled::sim unthrottled::parallel CLI11::CLI11
                      nlohmann_json::nlohmann_json)
if(UNTHROTTLED_PRECOMPILE_HEADERS)
  target_precompile_headers(app_lib PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>)
endif()
add_executable(unthrottled main.cc)
target_link_libraries(unthrottled PRIVATE app_lib)
set_target_properties(unthrottled PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS unthrottled RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
