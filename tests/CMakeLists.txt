find_package(GTest REQUIRED)
include(GoogleTest)

# Two test programs: tests/<module>/*_test.cc (the libraries, called directly) and
# tests/cli/*_test.cc (tests that start the program), each linked against every library of
# the project: one link per program instead of one per file (each sanitizer link takes
# seconds). ctest runs each test in its own process (gtest_discover_tests), in parallel;
# `ctest -L unit` or `ctest -L cli` runs one kind. Shared helpers are in tests/support/.
file(GLOB_RECURSE UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER UNIT_TEST_SOURCES EXCLUDE REGEX "/tests/(cli|consumer)/")
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cc)
if(NOT TARGET unthrottled_mpi)  # built without MPI: no mpirun campaigns to test
  list(REMOVE_ITEM UNIT_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/campaign/mpi_test.cc)
endif()
foreach(kind unit cli)
  if(kind STREQUAL "unit")
    set(program unthrottled_tests)
    set(sources ${UNIT_TEST_SOURCES})
  else()
    set(program unthrottled_cli_tests)
    set(sources ${CLI_TEST_SOURCES})
  endif()
  add_executable(${program} ${sources})
  # Compiled eight files at a time (a unity build): GoogleTest's, Eigen's and the JSON
  # library's inline code is generated once per batch instead of once per file. Names in
  # one file's anonymous namespace must not repeat another's.
  set_target_properties(${program} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if(UNTHROTTLED_PRECOMPILE_HEADERS)
    target_precompile_headers(${program} PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense>)
  endif()
  target_link_libraries(${program} PRIVATE app_lib GTest::gtest GTest::gtest_main ${CMAKE_DL_LIBS})
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${program} PRIVATE
    UNTHROTTLED_BINARY="$<TARGET_FILE:unthrottled>"
    UNTHROTTLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${program} unthrottled)
  gtest_discover_tests(${program} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${kind})
endforeach()
# planner/kkt_schedule_test.cc checks the KKT factorization against SuiteSparse LDL's own one.
target_link_libraries(unthrottled_tests PRIVATE ${SUITESPARSE_LDL_LIBRARY})

# Campaigns on a private one-node Slurm cluster (srun --mpi=pmix, the sbatch script, stop and
# resume); skipped where Slurm or munge is not installed. Release builds only: it passes with
# a sanitizer build too (tests/lsan_openmpi.supp in LSAN_OPTIONS) but takes six times the CPU,
# and there the same runner code is checked through mpirun (tests/campaign/mpi_test.cc).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME SlurmCluster.SrunAndSbatchCampaigns
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.py
                   --binary $<TARGET_FILE:unthrottled>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(SlurmCluster.SrunAndSbatchCampaigns PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The reader's script that redraws the paper's figures from the program's outputs (needs
# Debian's python3-matplotlib): it must run through and draw every figure. Release suite only.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME PaperFiguresScript
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/paper_figures.sh ${CMAKE_CURRENT_BINARY_DIR}/paper_figures)
  set_tests_properties(PaperFiguresScript PROPERTIES
                       ENVIRONMENT "UNTHROTTLED=$<TARGET_FILE:unthrottled>" TIMEOUT 300)
endif()

# The installed package from outside: install into a temporary prefix, build tests/consumer
# with find_package(unthrottled) and the compiler and flags of this build only (no flags in a
# Release build; the sanitizer's in build-sanitize, whose archives need its runtime), then
# plan and fly the paper landing with it.
if(UNTHROTTLED_BUILD_APP)
  add_test(NAME package_consumer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install_and_build.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR}/scenarios/paper_landing.yaml
            -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
            "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
            "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
            "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 600)
endif()

# The Python bindings' pytest suite (python/tests), with the module of this build. pytest's
# exit code 5 (no test collected) is a failure too: ctest requires 0.
if(UNTHROTTLED_BUILD_PYTHON)
  add_test(NAME python_bindings
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests
            --ignore=${PROJECT_SOURCE_DIR}/python/tests/test_examples.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The two python/examples scripts, headless, checked against the CLI's files.
  add_test(NAME python_examples
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${PROJECT_SOURCE_DIR}/python/tests/test_examples.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_bindings python_examples PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;UNTHROTTLED_BINARY=$<TARGET_FILE:unthrottled>"
    TIMEOUT 600)
  # `pip install --no-build-isolation .` into a temporary venv (pyproject.toml, setup.py),
  # offline, then one plan through the installed module. The install reuses this build tree
  # (its CMake step then only checks that _core is up to date and copies it, instead of
  # configuring and building the libraries again in a fresh tree). Needs Debian's
  # python3-venv, python3-setuptools and python3-wheel (scripts/deps.sh).
  add_test(NAME python_pip_install
    COMMAND ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_install_test.py
            --binary $<TARGET_FILE:unthrottled>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_pip_install PROPERTIES
    ENVIRONMENT "UNTHROTTLED_CMAKE_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 600)
endif()
