# The sparse LDL^T for Ipopt's KKT systems and its MA27 calling convention (SuiteSparse AMD + LDL).
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/ldl.h REQUIRED)
find_library(SUITESPARSE_AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSE_LDL_LIBRARY ldl REQUIRED)
add_library(kkt sparse_ldl.cc ma27_abi.cc)
target_include_directories(kkt PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(kkt SYSTEM PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(kkt PRIVATE ${SUITESPARSE_LDL_LIBRARY} ${SUITESPARSE_AMD_LIBRARY})
