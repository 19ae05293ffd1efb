# Fuzz build (scripts/fuzz.sh): the libraries the loaders need (the scenario library and
# what it links) compiled with -fsanitize=fuzzer-no-link,address,undefined by clang, and the
# libFuzzer target on top; no program, tests or benchmarks.
cmake_minimum_required(VERSION 3.25)
project(unthrottled_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(UNTHROTTLED_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(UNTHROTTLED_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(UNTHROTTLED_BUILD_APP OFF CACHE BOOL "" FORCE)
set(UNTHROTTLED_BUILD_PYTHON OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. unthrottled)
add_executable(fuzz_loaders fuzz_loaders.cc)
target_link_libraries(fuzz_loaders PRIVATE unthrottled::scenario)
target_compile_definitions(fuzz_loaders PRIVATE FUZZ_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_options(fuzz_loaders PRIVATE -fsanitize=fuzzer)
