# Integration tests: the C API against the C++ API, and consumer projects that pull topogrid
# in the ways users do (add_subdirectory, find_package on an install prefix and on the build
# tree, pkg-config from a Makefile). A cross build installs its prefix and builds firmware
# consumers against it, run in QEMU (firmware_consumers.cmake).
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(prefix ${work}/prefix)
# The install prefix the other tests use, written by `cmake --install` of this build.
add_test(NAME integration.install
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" --install \"$2\" --prefix \"$1\" && test -f \"$1\"/include/topogrid.h"
          ${CMAKE_COMMAND} ${prefix} ${PROJECT_BINARY_DIR})
set_tests_properties(integration.install PROPERTIES FIXTURES_SETUP topogrid_prefix)
if(CMAKE_CROSSCOMPILING)
  include(${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumers.cmake)
  return()
endif()

add_executable(capi_tests ../graph/main.cpp test_capi.cpp layout_c.c)
target_include_directories(capi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support ${CMAKE_CURRENT_SOURCE_DIR}/../graph)
target_link_libraries(capi_tests PRIVATE topogrid::c topogrid_core_internal PkgConfig::CPPUTEST)
add_test(NAME integration.capi COMMAND capi_tests -v)

set(consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
# A sanitized build installs sanitized archives: their consumers must link the runtimes too.
set(consumer_flags "")
set(consumer_ldflags "")
if(TOPOGRID_SANITIZE)
  set(consumer_ldflags "-fsanitize=address,undefined")
  set(consumer_flags "-DCMAKE_EXE_LINKER_FLAGS=${consumer_ldflags}")
endif()
set(build_consumer sh ${CMAKE_CURRENT_SOURCE_DIR}/consumer_build.sh ${consumer})
set(map ${PROJECT_SOURCE_DIR}/tests/data/maps/tb3_world.yaml)

# Every component of the installed prefix (the host map reader included) and its command.
add_test(NAME integration.find_package_install
  COMMAND ${build_consumer} ${work}/consumer_installed -DCMAKE_PREFIX_PATH=${prefix} -DCONSUMER_MAP=${map}
          ${consumer_flags})
add_test(NAME integration.installed_command
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed_command.sh ${prefix} ${map} ${work}/installed_command)
set_tests_properties(integration.find_package_install integration.installed_command PROPERTIES
  FIXTURES_REQUIRED topogrid_prefix)
# An unknown component makes the package NOT FOUND with a reason that names it.
add_test(NAME integration.find_package_unknown_component
  COMMAND ${build_consumer} ${work}/consumer_unknown -DCMAKE_PREFIX_PATH=${prefix} -DCONSUMER_EXTRA_COMPONENT=kernel)
set_tests_properties(integration.find_package_unknown_component PROPERTIES FIXTURES_REQUIRED topogrid_prefix
  PASS_REGULAR_EXPRESSION "'kernel' is not a component of topogrid")

add_test(NAME integration.find_package_build_tree
  COMMAND ${build_consumer} ${work}/consumer_build_tree -Dtopogrid_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_MAP=${map}
          ${consumer_flags})

add_test(NAME integration.add_subdirectory
  COMMAND ${build_consumer} ${work}/consumer_subdirectory -DTOPOGRID_SOURCE_DIR=${PROJECT_SOURCE_DIR} ${consumer_flags})

find_program(TOPOGRID_MAKE NAMES make gmake)
find_program(TOPOGRID_PKG_CONFIG NAMES pkg-config pkgconf)
if(TOPOGRID_MAKE AND TOPOGRID_PKG_CONFIG)
  add_test(NAME integration.pkg_config_makefile
    COMMAND sh -c "rm -rf \"$2\" && mkdir -p \"$2\" && PKG_CONFIG_PATH=\"$1/lib/pkgconfig\" \"$0\" -C \"$3\" OUT=\"$2\" LDFLAGS=\"$4\" && \"$2/consumer_c\" && \"$2/example_c\" | tail -n 1 | grep -x 'example ok'"
            ${TOPOGRID_MAKE} ${prefix} ${work}/consumer_makefile ${CMAKE_CURRENT_SOURCE_DIR}/makefile_consumer "${consumer_ldflags}")
  set_tests_properties(integration.pkg_config_makefile PROPERTIES FIXTURES_REQUIRED topogrid_prefix)
endif()
set_tests_properties(integration.find_package_install integration.find_package_build_tree
  integration.add_subdirectory PROPERTIES TIMEOUT 600)

# The graph formats for networkx: node-link JSON and GraphML loaded by networkx and compared
# with the graph JSON of the same run (a YAML map with world coordinates, and a plain image
# keeping every component). Skipped (exit 77) when python3-networkx is missing.
if(TARGET topogrid)
  # Debian's interpreter sees Debian's python3-networkx; a pyenv or venv python first on PATH
  # would not, and the tests would be skipped.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    set(check_formats ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_graph_formats.py $<TARGET_FILE:topogrid>)
    set(maps ${PROJECT_SOURCE_DIR}/tests/data/maps)
    add_test(NAME integration.networkx_yaml_map
      COMMAND ${check_formats} ${maps}/tb3_world.yaml ${work}/formats_tb3 --robot-radius 0.1)
    add_test(NAME integration.networkx_all_components
      COMMAND ${check_formats} ${maps}/intel_lab.pgm ${work}/formats_intel --robot-radius 4 --keep all)
    set_tests_properties(integration.networkx_yaml_map integration.networkx_all_components
      PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()
