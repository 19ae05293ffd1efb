cmake_minimum_required(VERSION 3.25)
project(unthrottled VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Build type and flags are the project's own choice only when it is the top-level project;
# inside a parent project (add_subdirectory, FetchContent) the parent decides. None of
# them is part of the installed targets' interface.
if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  # -O2 keeps results identical across compilers' vectorization choices; no -march=native
  # so the same scenario gives the same bytes on every machine of this kind.
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
  add_compile_options(-Wall -Wextra -Wpedantic)
  # libm calls need not set errno (nothing reads it): GCC may then use its builtins in the
  # RK4 hot loop. Values are bit-identical (checked on the paper landing's trajectory.csv).
  add_compile_options(-fno-math-errno)
endif()

option(UNTHROTTLED_BUILD_APP "Build the unthrottled command-line program" ON)
option(UNTHROTTLED_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(UNTHROTTLED_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
# The heavy third-party headers (CLI11, nlohmann/json, GoogleTest, Eigen) parsed once per
# target instead of once per file: about half of each CLI and test file's compile time.
option(UNTHROTTLED_PRECOMPILE_HEADERS "Precompile the program's and the tests' library headers"
       ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)
include(cmake/UnthrottledLibrary.cmake)
# Sources include their headers as "unthrottled/<module>/x.h", the installed form; the
# build tree's include/unthrottled/<module> links to each module's folder.
set(UNTHROTTLED_INCLUDE_TREE ${PROJECT_BINARY_DIR}/include)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# One library per top-level folder (the scenario library's is scenario_io/, beside the
# scenario files in scenarios/), dependencies one way:
# sim <- controller <- planner/analysis <- campaign <- guidance <- scenario <- mission;
# parallel stands alone. Each module finds the packages it needs itself.
add_subdirectory(sim lib/sim)
add_subdirectory(controller lib/controller)
add_subdirectory(parallel lib/parallel)
add_subdirectory(analysis lib/analysis)
add_subdirectory(planner lib/planner)
add_subdirectory(campaign lib/campaign)
add_subdirectory(guidance lib/guidance)
add_subdirectory(scenario_io lib/scenario)
add_subdirectory(mission lib/mission)
if(UNTHROTTLED_BUILD_APP)
  add_subdirectory(app)
endif()
include(cmake/UnthrottledPackage.cmake)

# Python bindings (python/): on by default where Debian's pybind11 is installed, for the
# interpreter it belongs to (/usr/bin/python3, not one found first on PATH).
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the bindings are built for")
endif()
find_package(pybind11 2.6 CONFIG QUIET)
option(UNTHROTTLED_BUILD_PYTHON "Build the Python module (needs pybind11)" ${pybind11_FOUND})
if(UNTHROTTLED_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(UNTHROTTLED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UNTHROTTLED_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The loaders' libFuzzer target (scripts/fuzz.sh; clang with the sanitizers).
option(UNTHROTTLED_BUILD_FUZZ "Build the libFuzzer target of the file loaders (clang)" OFF)
if(UNTHROTTLED_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
