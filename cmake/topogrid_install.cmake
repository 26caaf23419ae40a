# Install and export rules (included after core/, port/ and cmake/topogrid_kit.cmake).
# `cmake --install` writes:
#   lib/        libtopogrid_core.a, _graph, _c, _port (and, in a host build, _host); in a cross
#               build for a core with two float ABIs, the other ABI's set in lib/<abi>/
#   include/    the headers of those libraries (topogrid/port.h, topogrid_host/ included)
#   bin/        the `topogrid` command (host builds)
#   share/topogrid/port/   a cross build's board files: reset code, port sources, linker
#               scripts (sections.ld and the memory.ld template)
#   lib/cmake/topogrid/    the CMake package: find_package(topogrid COMPONENTS core graph c
#               port host) -> topogrid::core, ::graph, ::c, ::port, ::host, ::topogrid
#   lib/pkgconfig/         one .pc per library (topogrid-core, -graph, -c, -port, -host) and
#               topogrid.pc (= topogrid-c: the three libraries of the core)
# The build tree exports the same targets, so find_package(topogrid) also works with
# topogrid_DIR=<build dir>.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(topogrid_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/topogrid)
set(topogrid_libraries ${TOPOGRID_LIBRARIES})
set(TOPOGRID_BUILT_COMPONENTS)
foreach(lib ${topogrid_libraries})
  string(REGEX REPLACE "^topogrid_" "" component ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${component})
  list(APPEND TOPOGRID_BUILT_COMPONENTS ${component})
endforeach()

install(TARGETS ${topogrid_libraries} EXPORT topogridTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir core/skeleton/include core/graph/include core/capi/include)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
install(EXPORT topogridTargets NAMESPACE topogrid:: DESTINATION ${topogrid_cmake_dir})
export(EXPORT topogridTargets NAMESPACE topogrid:: FILE ${PROJECT_BINARY_DIR}/topogridTargets.cmake)

foreach(abi ${TOPOGRID_OTHER_ABIS})
  list(TRANSFORM topogrid_libraries APPEND _${abi} OUTPUT_VARIABLE twins)
  install(TARGETS ${twins} EXPORT topogrid-${abi}-float-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/${abi})
  install(EXPORT topogrid-${abi}-float-targets NAMESPACE topogrid:: DESTINATION ${topogrid_cmake_dir})
  export(EXPORT topogrid-${abi}-float-targets NAMESPACE topogrid:: FILE ${PROJECT_BINARY_DIR}/topogrid-${abi}-float-targets.cmake)
endforeach()

# The host component: the map readers (topogrid::host, the headers of port/host/include that
# its sources use) and the command (topogrid::topogrid), in their own export file, loaded
# after the packages they link (libpng, yaml-cpp).
if(TARGET topogrid_host)
  list(APPEND TOPOGRID_BUILT_COMPONENTS host)
  set(host_include ${PROJECT_SOURCE_DIR}/port/host/include)
  get_target_property(dirs topogrid_host INTERFACE_INCLUDE_DIRECTORIES)
  set(exported_dirs $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(d ${dirs})
    if(d MATCHES "^${PROJECT_SOURCE_DIR}/" OR d MATCHES "^${PROJECT_BINARY_DIR}/")
      list(APPEND exported_dirs $<BUILD_INTERFACE:${d}>)
    else()
      list(APPEND exported_dirs ${d})
    endif()
  endforeach()
  set_property(TARGET topogrid_host PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${exported_dirs})
  set_target_properties(topogrid_host PROPERTIES EXPORT_NAME host)
  install(TARGETS topogrid_host topogrid EXPORT topogridHostTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  foreach(h atomic_file.h image.h map.h result.h)
    install(FILES ${host_include}/topogrid_host/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/topogrid_host)
  endforeach()
  install(EXPORT topogridHostTargets NAMESPACE topogrid:: DESTINATION ${topogrid_cmake_dir})
  export(EXPORT topogridHostTargets NAMESPACE topogrid:: FILE ${PROJECT_BINARY_DIR}/topogridHostTargets.cmake)
endif()

if(CMAKE_CROSSCOMPILING)
  set(TOPOGRID_PACKAGE_SYSTEM "${TOPOGRID_TARGET} (${CMAKE_SYSTEM_NAME} ${CMAKE_SYSTEM_PROCESSOR}), board ${TOPOGRID_BOARD}")
else()
  set(TOPOGRID_PACKAGE_SYSTEM "${CMAKE_SYSTEM_NAME} ${CMAKE_SYSTEM_PROCESSOR} (host)")
  set(TOPOGRID_FLOAT_ABIS "")
  set(TOPOGRID_FLOAT_ABI "")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/topogridConfig.cmake.in
  ${PROJECT_BINARY_DIR}/topogridConfig.cmake INSTALL_DESTINATION ${topogrid_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/topogridConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/topogridConfig.cmake ${PROJECT_BINARY_DIR}/topogridConfigVersion.cmake
  DESTINATION ${topogrid_cmake_dir})

# pkg-config, one file per library. The prefix is found from the file's own place
# (${pcfiledir}), so the files stay right after `cmake --install --prefix <elsewhere>` or a
# move of the tree. A cross build's files carry the CPU flags, libgcc and the port's link
# flags, the same as the CMake targets' usage requirements.
# topogrid_pc(<name> <libdir> <description> REQUIRES <...> CFLAGS <...> LIBS <...>)
function(topogrid_pc name libdir description)
  cmake_parse_arguments(pc "" "" "REQUIRES;CFLAGS;LIBS" ${ARGN})
  set(pc_name ${name})
  set(pc_libdir ${libdir})
  set(pc_description ${description})
  list(JOIN pc_REQUIRES ", " pc_requires)
  list(JOIN pc_CFLAGS " " pc_cflags)
  list(JOIN pc_LIBS " " pc_libs)
  string(REGEX REPLACE "[^/]+" ".." pc_up "${libdir}")
  set(out ${PROJECT_BINARY_DIR}/${libdir}/pkgconfig/${name}.pc)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/topogrid.pc.in ${out} @ONLY)
  install(FILES ${out} DESTINATION ${libdir}/pkgconfig)
endfunction()

set(port_libs)
if(CMAKE_CROSSCOMPILING)
  set(port_dir "\${datadir}/topogrid/port")
  set(port_libs -T${port_dir}/${TOPOGRID_PORT_SECTIONS} -L${port_dir}/${TOPOGRID_BOARD}
      -Wl,-u,${TOPOGRID_PORT_ENTRY},-u,memcpy -nostdlib -nostartfiles
      -Wl,--gc-sections -lgcc)
endif()
foreach(abi "" ${TOPOGRID_OTHER_ABIS})
  set(libdir ${CMAKE_INSTALL_LIBDIR})
  set(flags ${TOPOGRID_CPU_FLAGS})
  set(what "${TOPOGRID_PACKAGE_SYSTEM}")
  if(abi)
    set(libdir ${CMAKE_INSTALL_LIBDIR}/${abi})
    set(flags ${TOPOGRID_CPU_FLAGS_${abi}})
    string(APPEND what ", ${abi}-float ABI")
  elseif(TOPOGRID_FLOAT_ABI)
    string(APPEND what ", ${TOPOGRID_FLOAT_ABI}-float ABI")
  endif()
  set(core_libs -ltopogrid_core)
  if(CMAKE_CROSSCOMPILING)
    list(APPEND core_libs -lgcc)
  endif()
  set(cpu ${flags} ${TOPOGRID_EXTRA_LINK_FLAGS})
  set(inc "-I\${includedir}")
  topogrid_pc(topogrid-core ${libdir} "topogrid steps 1-5: grid to skeleton (no heap, no float) for ${what}"
    CFLAGS ${inc} ${flags} ${TOPOGRID_EXTRA_FLAGS} LIBS ${cpu} "-L\${libdir}" ${core_libs})
  topogrid_pc(topogrid-graph ${libdir} "topogrid steps 6-10: skeleton to graph (bounded pools) for ${what}"
    REQUIRES topogrid-core CFLAGS ${inc} LIBS "-L\${libdir}" -ltopogrid_graph)
  if(TARGET topogrid_c)
    topogrid_pc(topogrid-c ${libdir} "topogrid C API (topogrid.h, C99) for ${what}"
      REQUIRES topogrid-graph CFLAGS ${inc} LIBS "-L\${libdir}" -ltopogrid_c)
    topogrid_pc(topogrid ${libdir} "topogrid: the core, the graph module and the C API for ${what}"
      REQUIRES topogrid-c)
  endif()
  if(TARGET topogrid_port)
    topogrid_pc(topogrid-port ${libdir} "topogrid port API (topogrid/port.h) for ${what}"
      CFLAGS ${inc} ${flags} LIBS ${cpu} "-L\${libdir}" -ltopogrid_port ${port_libs})
  endif()
endforeach()
if(TARGET topogrid_host)
  topogrid_pc(topogrid-host ${CMAKE_INSTALL_LIBDIR} "topogrid map readers (ROS map_server YAML, PGM, PNG)"
    REQUIRES topogrid-core libpng yaml-cpp CFLAGS "-I\${includedir}" LIBS "-L\${libdir}" -ltopogrid_host)
endif()
