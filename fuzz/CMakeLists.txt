# The libFuzzer target for the two user-file loaders (UNTHROTTLED_BUILD_FUZZ, clang only), built
# in the sanitizer build beside the test suite (scripts/fuzz.sh): the scenario library, whose
# loaders it fuzzes, gets libFuzzer's coverage instrumentation; the other libraries are the
# sanitizer build's as they are.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "UNTHROTTLED_BUILD_FUZZ needs clang (libFuzzer); CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER}")
endif()
target_compile_options(unthrottled_scenario PRIVATE -fsanitize=fuzzer-no-link)
add_executable(fuzz_loaders fuzz_loaders.cc)
target_link_libraries(fuzz_loaders PRIVATE unthrottled::scenario)
target_compile_definitions(fuzz_loaders PRIVATE FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(fuzz_loaders PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(fuzz_loaders PRIVATE -fsanitize=fuzzer)
