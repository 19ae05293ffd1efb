# Scenario files: loading, validation (FILE:LINE: key: bound errors as InputError), RASP
# motor files, planned references (CSV), and the step from a validated scenario to the
# libraries' objects.
find_package(yaml-cpp REQUIRED)
unthrottled_add_library(scenario
  yaml_reader.cc
  scenario_keys.cc
  scenario_key_rows.cc
  scenario_key_rows_planner.cc
  scenario_key_rows_campaign.cc
  scenario_key_rows_spatial.cc
  scenario_spatial.cc
  motor_file.cc
  scenario.cc
  scenario_dispersions.cc
  scenario_planner.cc
  scenario_window.cc
  setup.cc
  csv_table.cc
  reference_file.cc)
unthrottled_precompile_headers(scenario <Eigen/Core> <algorithm> <cmath> <functional> <memory> <string> <vector>)
target_link_libraries(unthrottled_scenario PUBLIC unthrottled::controller unthrottled::sim
                      unthrottled::campaign unthrottled::planner unthrottled::guidance
                      yaml-cpp)
