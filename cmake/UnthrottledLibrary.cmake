# unthrottled_add_library(NAME SOURCES...): the library target unthrottled_NAME, used as
# unthrottled::NAME inside the build and by consumers of the installed package (component
# NAME of find_package(unthrottled), in its own export set unthrottled_NAMETargets). In the
# build its folder is reached as unthrottled/NAME/ through a link in UNTHROTTLED_INCLUDE_TREE. Its
# public headers are the folder's *.h (installed under include/unthrottled/NAME/) except
# those matching *_detail.h, the internal sub-folders named in UNTHROTTLED_INTERNAL_DIRS and
# the internal headers named in UNTHROTTLED_INTERNAL_HEADERS.
set(UNTHROTTLED_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/unthrottled)
function(unthrottled_add_library name)
  set(target unthrottled_${name})
  add_library(${target} ${ARGN})
  add_library(unthrottled::${name} ALIAS ${target})
  # Compiled four files at a time (a unity build): the shared headers' inline code is
  # generated once per batch. Names in one file's anonymous namespace must not repeat another's.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME unthrottled_${name}
                        UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  file(MAKE_DIRECTORY ${UNTHROTTLED_INCLUDE_TREE}/unthrottled)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${UNTHROTTLED_INCLUDE_TREE}/unthrottled/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${UNTHROTTLED_INCLUDE_TREE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  install(TARGETS ${target} EXPORT unthrottled_${name}Targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT unthrottled_${name}Targets NAMESPACE unthrottled::
    FILE unthrottled_${name}Targets.cmake DESTINATION ${UNTHROTTLED_CMAKE_DIR})
  set(excludes PATTERN "*_detail.h" EXCLUDE)
  foreach(dir ${UNTHROTTLED_INTERNAL_DIRS})
    list(APPEND excludes PATTERN "${dir}" EXCLUDE)
  endforeach()
  foreach(header ${UNTHROTTLED_INTERNAL_HEADERS})
    list(APPEND excludes PATTERN "${header}" EXCLUDE)
  endforeach()
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/unthrottled/${name}
    FILES_MATCHING PATTERN "*.h" ${excludes})
  set_property(GLOBAL APPEND PROPERTY UNTHROTTLED_COMPONENTS ${name})
endfunction()

# unthrottled_precompile_headers(NAME HEADERS...): the heavy third-party headers most of
# library NAME's files include, parsed once for the library instead of once per file
# (UNTHROTTLED_PRECOMPILE_HEADERS; private to the build, not part of the installed targets).
function(unthrottled_precompile_headers name)
  if(UNTHROTTLED_PRECOMPILE_HEADERS)
    target_precompile_headers(unthrottled_${name} PRIVATE ${ARGN})
  endif()
endfunction()
