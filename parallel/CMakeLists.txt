# Work items over MPI ranks and threads. Only the plugin libunthrottled_mpi.so links libmpi
# (its C API); a program that asks for MPI (parallel::init_world) loads it when launched as
# an MPI rank, so plain runs never load libmpi. Without MPI at build time there is no
# plugin and every run is a plain one.
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
enable_language(C)  # FindMPI looks for the C API with the C compiler
find_package(MPI COMPONENTS C)

set(UNTHROTTLED_INTERNAL_HEADERS comm.h mpi_transport.h)  # the plugin's ABI and its use
unthrottled_add_library(parallel
  world.cc
  chunk_store.cc
  progress.cc
  item_runner.cc
  worker_pool.cc
  atomic_file.cc)
target_link_libraries(unthrottled_parallel PUBLIC Threads::Threads ${CMAKE_DL_LIBS}
                      PRIVATE nlohmann_json::nlohmann_json)

if(MPI_C_FOUND)
  add_library(unthrottled_mpi MODULE mpi_transport.cc)
  target_include_directories(unthrottled_mpi PRIVATE ${UNTHROTTLED_INCLUDE_TREE})
  target_link_libraries(unthrottled_mpi PRIVATE MPI::MPI_C)
  # The C API from C++: leave out the deprecated C++ bindings that mpi.h would pull in.
  target_compile_definitions(unthrottled_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  # Beside the unthrottled executable, where world.cc looks first.
  set_target_properties(unthrottled_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  install(TARGETS unthrottled_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # Where world.cc looks after the executable's folder: the build's plugin, then the
  # installed one (a program outside the build, e.g. Python, finds it there).
  target_compile_definitions(unthrottled_parallel PRIVATE
    UNTHROTTLED_MPI_PLUGIN_PATH="$<TARGET_FILE:unthrottled_mpi>"
    UNTHROTTLED_MPI_PLUGIN_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:unthrottled_mpi>")
  add_dependencies(unthrottled_parallel unthrottled_mpi)
else()
  message(STATUS "unthrottled: no MPI found: campaigns run on one process (threads only)")
  target_compile_definitions(unthrottled_parallel PRIVATE
    UNTHROTTLED_MPI_PLUGIN_PATH="" UNTHROTTLED_MPI_PLUGIN_INSTALLED="")
endif()
