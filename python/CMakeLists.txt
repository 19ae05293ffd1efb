# The Python package `unthrottled`: the C++ extension _core (pybind11) and the pure-Python
# layer beside it, assembled in build/python/unthrottled/ (PYTHONPATH=build/python) and
# installed under UNTHROTTLED_PYTHON_DIR.
set(package_dir ${PROJECT_BINARY_DIR}/python/unthrottled)
# No link-time optimization for the extension (pybind11's default when this is unset): the
# libraries it links are not LTO objects, so it buys nothing and its serial link is slow.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(unthrottled_python MODULE bindings.cc bindings_results.cc bindings_analyses.cc
                    bindings_motor.cc bindings_window.cc bindings_montecarlo.cc)
target_link_libraries(unthrottled_python PRIVATE unthrottled::mission unthrottled::analysis
                      unthrottled::campaign unthrottled::parallel)
# Compiled three files at a time (a unity build): pybind11's and numpy's headers and inline
# code once per batch instead of once per file.
set_target_properties(unthrottled_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 3)

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unthrottled/*.py)
set(copied "")
foreach(source ${python_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
    DEPENDS ${source})
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(unthrottled_python_files ALL DEPENDS ${copied})
add_dependencies(unthrottled_python unthrottled_python_files)

set(UNTHROTTLED_PYTHON_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/dist-packages
    CACHE STRING "Where `cmake --install` puts the unthrottled Python package (below the prefix)")
install(TARGETS unthrottled_python LIBRARY DESTINATION ${UNTHROTTLED_PYTHON_DIR}/unthrottled)
install(FILES ${python_sources} DESTINATION ${UNTHROTTLED_PYTHON_DIR}/unthrottled)
