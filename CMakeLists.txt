cmake_minimum_required(VERSION 3.25)
project(unthrottled VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O2 keeps results identical across compilers' vectorization choices; no -march=native so
# the same scenario gives the same bytes on every machine of this kind.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)
# libm calls need not set errno (nothing reads it): GCC may then use its builtins in the
# RK4 hot loop. Values are bit-identical (checked on the paper landing's trajectory.csv).
add_compile_options(-fno-math-errno)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)

include(GNUInstallDirs)
include(cmake/UnthrottledLibrary.cmake)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# One library per folder, dependencies one way:
# sim <- controller <- planner/analysis <- campaign <- guidance <- scenario; parallel stands
# alone.
add_subdirectory(unthrottled/sim lib/sim)
add_subdirectory(unthrottled/controller lib/controller)
add_subdirectory(unthrottled/parallel lib/parallel)
add_subdirectory(unthrottled/analysis lib/analysis)
add_subdirectory(unthrottled/planner lib/planner)
add_subdirectory(unthrottled/campaign lib/campaign)
add_subdirectory(unthrottled/guidance lib/guidance)
add_subdirectory(unthrottled/scenario lib/scenario)
add_subdirectory(app)

option(UNTHROTTLED_BUILD_TESTS "Build the GoogleTest suite" ON)
option(UNTHROTTLED_BUILD_BENCH "Build the Google Benchmark programs" ON)
if(UNTHROTTLED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UNTHROTTLED_BUILD_BENCH)
  add_subdirectory(bench)
endif()
