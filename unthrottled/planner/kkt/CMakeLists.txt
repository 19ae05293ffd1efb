# The sparse LDL^T for Ipopt's KKT systems and its MA27 calling convention (SuiteSparse AMD +
# LDL). Internal to the planner: its headers are not installed.
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/ldl.h REQUIRED)
find_library(SUITESPARSE_AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSE_LDL_LIBRARY ldl REQUIRED)
add_library(unthrottled_kkt STATIC sparse_ldl.cc ma27_abi.cc)
target_include_directories(unthrottled_kkt PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(unthrottled_kkt SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(unthrottled_kkt PRIVATE ${SUITESPARSE_LDL_LIBRARY} ${SUITESPARSE_AMD_LIBRARY})
install(TARGETS unthrottled_kkt EXPORT unthrottledTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
