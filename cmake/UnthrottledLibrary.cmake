# unthrottled_add_library(NAME SOURCES...): the library target unthrottled_NAME, used as
# unthrottled::NAME inside the build and by consumers of the installed package. Its public
# headers are the folder's *.h (installed under include/unthrottled/NAME/) except those
# matching *_detail.h and the internal sub-folders named in UNTHROTTLED_INTERNAL_DIRS.
function(unthrottled_add_library name)
  set(target unthrottled_${name})
  add_library(${target} ${ARGN})
  add_library(unthrottled::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME unthrottled_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  install(TARGETS ${target} EXPORT unthrottledTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(excludes PATTERN "*_detail.h" EXCLUDE)
  foreach(dir ${UNTHROTTLED_INTERNAL_DIRS})
    list(APPEND excludes PATTERN "${dir}" EXCLUDE)
  endforeach()
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/unthrottled/${name}
    FILES_MATCHING PATTERN "*.h" ${excludes})
endfunction()
