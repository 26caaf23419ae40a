# Install and export rules: `cmake --install` writes the libraries, the headers, a CMake
# package (find_package(topogrid) -> topogrid::core, topogrid::graph, topogrid::c) and a
# pkg-config file (topogrid.pc) for Makefile-based firmware. The build tree exports the same
# targets, so find_package(topogrid) also works with topogrid_DIR=<build dir>.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(topogrid_exported topogrid_core topogrid_graph)
set_target_properties(topogrid_core PROPERTIES EXPORT_NAME core)
set_target_properties(topogrid_graph PROPERTIES EXPORT_NAME graph)
if(TARGET topogrid_c)
  list(APPEND topogrid_exported topogrid_c)
  set_target_properties(topogrid_c PROPERTIES EXPORT_NAME c)
endif()

install(TARGETS ${topogrid_exported} EXPORT topogridTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir core/skeleton/include core/graph/include core/capi/include)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()

set(topogrid_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/topogrid)
set(TOPOGRID_PACKAGE_SYSTEM "${CMAKE_SYSTEM_NAME} ${CMAKE_SYSTEM_PROCESSOR}")
install(EXPORT topogridTargets NAMESPACE topogrid:: DESTINATION ${topogrid_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/topogridConfig.cmake.in
  ${PROJECT_BINARY_DIR}/topogridConfig.cmake INSTALL_DESTINATION ${topogrid_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/topogridConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/topogridConfig.cmake ${PROJECT_BINARY_DIR}/topogridConfigVersion.cmake
  DESTINATION ${topogrid_cmake_dir})
export(EXPORT topogridTargets NAMESPACE topogrid:: FILE ${PROJECT_BINARY_DIR}/topogridTargets.cmake)

# pkg-config: the prefix is found from the .pc file's own place (${pcfiledir}), so the file
# stays right after `cmake --install --prefix <elsewhere>`.
string(REGEX REPLACE "[^/]+" ".." topogrid_pc_up "${CMAKE_INSTALL_LIBDIR}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/topogrid.pc.in ${PROJECT_BINARY_DIR}/topogrid.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/topogrid.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
