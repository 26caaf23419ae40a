# The firmware kit of a cross build (included after core/ and port/):
#  - the flags the libraries need of whoever links them, as usage requirements of
#    topogrid_core (so of every library): the CPU and float-ABI flags of the toolchain file,
#    its extra compile flags (rv32: -ffreestanding, for Debian's compiler has no C library
#    headers and the core's headers include <stdint.h>), and libgcc (ARMv6-M divides
#    through __aeabi_uidiv; the port links no C library);
#  - for a core with both float ABIs (cortex-m4, cortex-m7), the libraries and the port a
#    second time for the other ABI, in lib/<abi>/ of the build and of the prefix, exported
#    under the same names (topogrid-<abi>-float-targets.cmake; not topogridTargets-<abi>:
#    topogridTargets.cmake loads every topogridTargets-*.cmake as a configuration of its own).
#    The package config picks the set that matches the consumer's -mfloat-abi
#    (docs/integration.md, "Float ABI").
# Sets TOPOGRID_LIBRARIES (the library targets a prefix gets, host or cross),
# TOPOGRID_OTHER_ABIS (empty when the target has one ABI) and, per ABI, the targets
# topogrid_<lib>_<abi>.
set(TOPOGRID_LIBRARIES topogrid_core topogrid_graph)
if(TARGET topogrid_c)
  list(APPEND TOPOGRID_LIBRARIES topogrid_c)
endif()
if(TARGET topogrid_port)
  list(APPEND TOPOGRID_LIBRARIES topogrid_port)
endif()
set(TOPOGRID_OTHER_ABIS "")
if(NOT CMAKE_CROSSCOMPILING)
  return()
endif()

separate_arguments(topogrid_cpu_flags UNIX_COMMAND "${TOPOGRID_CPU_FLAGS}")
separate_arguments(topogrid_extra_flags UNIX_COMMAND "${TOPOGRID_EXTRA_FLAGS}")
separate_arguments(topogrid_extra_link_flags UNIX_COMMAND "${TOPOGRID_EXTRA_LINK_FLAGS}")
target_compile_options(topogrid_core INTERFACE ${topogrid_cpu_flags} ${topogrid_extra_flags})
target_link_options(topogrid_core INTERFACE ${topogrid_cpu_flags} ${topogrid_extra_link_flags})
target_link_libraries(topogrid_core INTERFACE gcc)

# topogrid_abi_variant(<target> <abi>): <target>_<abi> from the same sources, options and
# dependencies (each topogrid_* dependency replaced by its <abi> twin), built with the ABI's
# CPU flags after the toolchain's (the last -mfloat-abi wins).
function(topogrid_abi_variant target abi)
  get_target_property(dir ${target} SOURCE_DIR)
  get_target_property(sources ${target} SOURCES)
  set(absolute)
  foreach(s ${sources})
    get_filename_component(s ${s} ABSOLUTE BASE_DIR ${dir})
    list(APPEND absolute ${s})
  endforeach()
  set(twin ${target}_${abi})
  add_library(${twin} STATIC ${absolute})
  set(properties INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES COMPILE_OPTIONS COMPILE_DEFINITIONS)
  if(NOT target STREQUAL "topogrid_core")  # the core's are the other ABI's CPU flags
    list(APPEND properties INTERFACE_LINK_OPTIONS)
  endif()
  foreach(property ${properties})
    get_target_property(value ${target} ${property})
    if(value)
      set_property(TARGET ${twin} PROPERTY ${property} "${value}")
    endif()
  endforeach()
  separate_arguments(flags UNIX_COMMAND "${TOPOGRID_CPU_FLAGS_${abi}}")
  target_compile_options(${twin} PRIVATE ${flags})
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  if(NOT links)
    set(links "")
  endif()
  set(twin_links)
  foreach(l ${links})
    if(TARGET ${l}_${abi})
      list(APPEND twin_links ${l}_${abi})
    else()
      list(APPEND twin_links ${l})
    endif()
  endforeach()
  target_link_libraries(${twin} PUBLIC ${twin_links})
  if(target STREQUAL "topogrid_core")
    target_compile_options(${twin} INTERFACE ${flags} ${topogrid_extra_flags})
    target_link_options(${twin} INTERFACE ${flags} ${topogrid_extra_link_flags})
  endif()
  string(REGEX REPLACE "^topogrid_" "" export_name ${target})
  set_target_properties(${twin} PROPERTIES OUTPUT_NAME ${target} EXPORT_NAME ${export_name}
                                           ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/${abi})
endfunction()

foreach(abi ${TOPOGRID_FLOAT_ABIS})
  if(NOT abi STREQUAL TOPOGRID_FLOAT_ABI)
    list(APPEND TOPOGRID_OTHER_ABIS ${abi})
    foreach(lib ${TOPOGRID_LIBRARIES})
      topogrid_abi_variant(${lib} ${abi})
    endforeach()
  endif()
endforeach()
