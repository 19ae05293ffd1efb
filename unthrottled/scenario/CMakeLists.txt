# Scenario files: loading, validation (FILE:LINE: key: bound errors as InputError), RASP
# motor files, and the step from a validated scenario to the libraries' objects.
find_package(yaml-cpp REQUIRED)
unthrottled_add_library(scenario
  yaml_reader.cc
  scenario_keys.cc
  motor_file.cc
  scenario.cc
  scenario_dispersions.cc
  scenario_planner.cc
  scenario_window.cc
  setup.cc)
target_link_libraries(unthrottled_scenario PUBLIC unthrottled::controller unthrottled::sim
                      unthrottled::campaign unthrottled::planner yaml-cpp)
