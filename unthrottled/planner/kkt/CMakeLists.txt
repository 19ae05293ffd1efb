# The sparse LDL^T for Ipopt's KKT systems (static 1x1/2x2 pivots, SuiteSparse AMD order) and
# its MA27 calling convention. Internal to the planner: its headers are not installed.
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/amd.h REQUIRED)
find_library(SUITESPARSE_AMD_LIBRARY amd REQUIRED)
add_library(unthrottled_kkt STATIC sparse_ldl.cc block_ldl.cc ma27_abi.cc)
target_include_directories(unthrottled_kkt PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(unthrottled_kkt SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(unthrottled_kkt PRIVATE ${SUITESPARSE_AMD_LIBRARY})
install(TARGETS unthrottled_kkt EXPORT unthrottledTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
