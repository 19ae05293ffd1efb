# Distributed work items over MPI ranks and threads (issue 8). MPI's C API only, and only
# inside this library's .cc files: the rest of the program never includes mpi.h.
enable_language(C)  # FindMPI looks for the C API with the C compiler
find_package(MPI REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
add_library(parallel
  world.cc
  chunk_store.cc
  progress.cc
  item_runner.cc)
target_link_libraries(parallel PUBLIC Threads::Threads PRIVATE MPI::MPI_C nlohmann_json::nlohmann_json)
target_include_directories(parallel PUBLIC ${PROJECT_SOURCE_DIR})
# The C API from C++: leave out the deprecated C++ bindings that mpi.h would pull in.
target_compile_definitions(parallel PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
