# The installed package: find_package(unthrottled [COMPONENTS ...]) through
# unthrottledConfig.cmake and its version file, and pkg-config's unthrottled.pc.
include(CMakePackageConfigHelpers)
get_property(UNTHROTTLED_COMPONENTS GLOBAL PROPERTY UNTHROTTLED_COMPONENTS)
configure_package_config_file(cmake/unthrottledConfig.cmake.in
  ${PROJECT_BINARY_DIR}/unthrottledConfig.cmake
  INSTALL_DESTINATION ${UNTHROTTLED_CMAKE_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/unthrottledConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/unthrottledConfig.cmake
              ${PROJECT_BINARY_DIR}/unthrottledConfigVersion.cmake
        DESTINATION ${UNTHROTTLED_CMAKE_DIR})

# pkg-config: every library, most dependent first (static archives).
set(UNTHROTTLED_PC_LIBS "")
foreach(component mission scenario guidance campaign analysis planner controller sim parallel)
  if(component IN_LIST UNTHROTTLED_COMPONENTS)
    string(APPEND UNTHROTTLED_PC_LIBS " -lunthrottled_${component}")
    if(component STREQUAL planner)
      string(APPEND UNTHROTTLED_PC_LIBS " -lunthrottled_kkt")
    endif()
  endif()
endforeach()
configure_file(cmake/unthrottled.pc.in ${PROJECT_BINARY_DIR}/unthrottled.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/unthrottled.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
