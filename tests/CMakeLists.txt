find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per tests/*_test.cc, linked against every library of the project.
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE app_lib GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    UNTHROTTLED_BINARY="$<TARGET_FILE:unthrottled>"
    UNTHROTTLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} unthrottled)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endforeach()
