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

add_subdirectory(sim)
add_subdirectory(controller)
# Work items over MPI ranks and threads (find_package(MPI COMPONENTS C) inside).
add_subdirectory(parallel)
# Optional modules are added when present, so each can land on its own;
# UNTHROTTLED_SKIP_MODULES leaves some out (e.g. while one is being written).
set(UNTHROTTLED_SKIP_MODULES "" CACHE STRING "Modules not to build (analysis;planner;campaign)")
foreach(module analysis planner campaign)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND
     NOT module IN_LIST UNTHROTTLED_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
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
