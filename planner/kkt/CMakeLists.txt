# The sparse LDL^T for Ipopt's KKT systems and its MA27 calling convention (SuiteSparse AMD, CAMD +
# LDL). Internal to the planner: its headers are not installed; the static library is (the
# planner links it), in the planner's export set.
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/ldl.h REQUIRED)
find_library(SUITESPARSE_AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSE_LDL_LIBRARY ldl REQUIRED)
find_library(SUITESPARSE_CAMD_LIBRARY camd REQUIRED)
add_library(unthrottled_kkt STATIC sparse_ldl.cc ldl_schedule.cc ma27_abi.cc)
# The numeric factorization and the solves repeat SuiteSparse LDL's arithmetic operation by
# operation (their tests compare L, D and x bit for bit): no multiply-add contraction, whatever a parent's flags.
set_source_files_properties(ldl_schedule.cc sparse_ldl.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_target_properties(unthrottled_kkt PROPERTIES EXPORT_NAME kkt)
target_include_directories(unthrottled_kkt PUBLIC $<BUILD_INTERFACE:${UNTHROTTLED_INCLUDE_TREE}>)
target_include_directories(unthrottled_kkt SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(unthrottled_kkt PRIVATE ${SUITESPARSE_LDL_LIBRARY} ${SUITESPARSE_AMD_LIBRARY}
                      ${SUITESPARSE_CAMD_LIBRARY})
install(TARGETS unthrottled_kkt EXPORT unthrottled_plannerTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
