# Target tests (cross presets only): firmware images run under QEMU, compared with the same
# firmware source built for the host; the no-heap link check; the symbol rules check.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(TOPOGRID_HOST_CXX NAMES g++ c++ REQUIRED)

include(${PROJECT_SOURCE_DIR}/cmake/topogrid_host_reference.cmake)
set(core_sources ${topogrid_reference_core_sources})
include(${CMAKE_CURRENT_SOURCE_DIR}/firmware_images.cmake)  # the images and their maps, D = 5 px

set(firmware_libraries topogrid_core)
set(graph_sources)
set(graph_include)
if(TARGET topogrid_graph)
  list(APPEND firmware_libraries topogrid_graph)
  set(graph_sources ${topogrid_reference_graph_sources})
  set(graph_include -I${PROJECT_SOURCE_DIR}/core/graph/include)
endif()

# topogrid_target_image(<name> MODE int16|int8 MAX_W <w> MAX_H <h> POOLS <v,e,px,vpx,queue>
#                       [RAM_BUDGET <bytes>] [STACK_SIZE <bytes>] CASES <name:pgm:x0:y0:w:h:range>...)
# Builds fw_<name>.elf for the board and host_<name> for the host from the same sources, runs
# the host one at build time into <name>.expected, and adds the ctest target.<name>.
function(topogrid_target_image name)
  cmake_parse_arguments(img "" "MODE;MAX_W;MAX_H;POOLS;RAM_BUDGET;STACK_SIZE" "CASES" ${ARGN})
  topogrid_firmware_maps(${name} gen ${img_CASES})

  set(defs TOPOGRID_FW_MAX_W=${img_MAX_W} TOPOGRID_FW_MAX_H=${img_MAX_H})
  if(img_MODE STREQUAL "int8")
    list(APPEND defs TOPOGRID_FW_INT8=1)
  endif()
  if(TARGET topogrid_graph)
    list(APPEND defs TOPOGRID_FW_GRAPH=1 "TOPOGRID_FW_POOLS=${img_POOLS}")
    # A build without the robot leaf rule or the loops (cmake/topogrid_graph_features.cmake) runs
    # the paper's dead ends or prunes every loop; the host reference, which holds every feature,
    # then runs the same parameters.
    if(NOT TOPOGRID_GRAPH_ROBOT_LEAVES)
      list(APPEND defs TOPOGRID_FW_PAPER_LEAVES=1)
    endif()
    if(NOT TOPOGRID_GRAPH_LOOPS)
      list(APPEND defs TOPOGRID_FW_NO_LOOPS=1)
    endif()
  endif()

  set(fw fw_${name})
  set(budget)
  if(img_RAM_BUDGET)
    list(APPEND budget RAM_BUDGET ${img_RAM_BUDGET})
  endif()
  if(img_STACK_SIZE)
    list(APPEND budget STACK_SIZE ${img_STACK_SIZE})
  endif()
  topogrid_add_firmware(${fw} SOURCES firmware_main.cpp ${gen} LIBRARIES ${firmware_libraries} ${budget})
  target_include_directories(${fw} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${fw} PRIVATE ${defs})
  target_compile_options(${fw} PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS> -ffreestanding)

  # The host build of the same firmware: the reference output.
  set(host ${CMAKE_CURRENT_BINARY_DIR}/host_${name})
  set(expected ${CMAKE_CURRENT_BINARY_DIR}/${name}.expected)
  set(host_defs)
  foreach(d ${defs})
    list(APPEND host_defs -D${d})
  endforeach()
  add_custom_command(OUTPUT ${host}
    COMMAND ${TOPOGRID_HOST_CXX} -std=c++17 -O2 -Wall -Wextra -Werror ${host_defs}
            -I${CMAKE_CURRENT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/core/skeleton/include ${topogrid_reference_core_flags}
            -I${PROJECT_SOURCE_DIR}/port/include ${graph_include}
            ${CMAKE_CURRENT_SOURCE_DIR}/firmware_main.cpp ${PROJECT_SOURCE_DIR}/port/stdio/port_stdio.cpp
            ${gen} ${core_sources} ${graph_sources} -o ${host}
    DEPENDS firmware_main.cpp ${PROJECT_SOURCE_DIR}/port/stdio/port_stdio.cpp firmware_case.h ${gen} ${core_sources} ${graph_sources}
    COMMENT "Building the host reference of ${name}")
  add_custom_command(OUTPUT ${expected}
    COMMAND ${host} > ${expected}
    DEPENDS ${host}
    COMMENT "Running the host reference of ${name}")
  add_custom_target(${name}_reference ALL DEPENDS ${expected})

  add_test(NAME target.${name}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_and_compare.sh ${expected} 600
            ${CMAKE_CURRENT_BINARY_DIR}/${name}.qemu.log ${TOPOGRID_QEMU_COMMAND} $<TARGET_FILE:${fw}>)
  set_tests_properties(target.${name} PROPERTIES TIMEOUT 900 LABELS target)
endfunction()

# The images (firmware_images.cmake): int16 crops near 300 x 300, int8 crops of 128 x 128
# linked with a 64 KiB RAM budget.
topogrid_firmware_images(topogrid_target_image)

# The library's own code in fw_int8_128 (docs/footprint.md): a build that sets a limit
# (TOPOGRID_LIBRARY_LIMIT_BYTES: the preset cortex-m0plus-small, 16 KiB) checks its image against
# it; a cortex-m0plus build builds that preset beside it (tests/target/check-smallest.sh), runs
# its int8 image under QEMU against the host reference and that check.
set(TOPOGRID_LIBRARY_LIMIT_BYTES "" CACHE STRING "Largest library code in fw_int8_128, in bytes (empty: no check)")
if(TOPOGRID_LIBRARY_LIMIT_BYTES AND TARGET fw_int8_128)
  string(REGEX REPLACE "nm$" "" nm_prefix "${CMAKE_NM}")
  add_test(NAME target.library_footprint
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/footprint.py --check-library
            ${TOPOGRID_LIBRARY_LIMIT_BYTES} $<TARGET_FILE:fw_int8_128> ${nm_prefix})
  # The negative control: the same image against a limit of 1 KiB must be refused.
  add_test(NAME target.library_footprint_negative
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/footprint.py --check-library
            1024 $<TARGET_FILE:fw_int8_128> ${nm_prefix})
  set_tests_properties(target.library_footprint_negative PROPERTIES PASS_REGULAR_EXPRESSION "limit 1024: FAILED")
elseif(TOPOGRID_TARGET STREQUAL "cortex-m0plus")
  add_test(NAME target.smallest_footprint
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check-smallest.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/smallest)
  set_tests_properties(target.smallest_footprint PROPERTIES TIMEOUT 900 LABELS target)
endif()

# The rules of issue 2 on the built archives: no soft-float helpers, heap or exception
# machinery. The negative control runs the same script on an object that uses float and
# malloc, and requires it to fail naming malloc (and, without an FPU, a soft-float helper).
set(check_symbols ${CMAKE_CURRENT_SOURCE_DIR}/check-symbols.sh)
set(rule_archives $<TARGET_FILE:topogrid_core>)
if(TARGET topogrid_graph)
  list(APPEND rule_archives $<TARGET_FILE:topogrid_graph>)
endif()
add_test(NAME target.rules_symbols COMMAND sh ${check_symbols} ${CMAKE_NM} ${rule_archives})

# The negative control is an object file, not an archive: nothing scanning the build tree's
# archives for forbidden symbols should mistake it for part of the library.
add_library(topogrid_rules_probe OBJECT rules_probe.cpp)
set(expect_flagged "malloc")
if(TOPOGRID_TARGET STREQUAL "cortex-m0plus")
  set(expect_flagged "__aeabi_fmul")
endif()
add_test(NAME target.rules_symbols_negative
  COMMAND sh -c "sh \"$0\" \"$1\" \"$2\" >\"$3\"; rc=$?; cat \"$3\"; [ $rc -eq 1 ] && grep -q '^  malloc$' \"$3\" && grep -q \"^  $4\$\" \"$3\""
          ${check_symbols} ${CMAKE_NM} $<TARGET_OBJECTS:topogrid_rules_probe>
          ${CMAKE_CURRENT_BINARY_DIR}/rules_probe.out ${expect_flagged})

# No heap: linking an image that calls malloc must fail on an undefined reference.
topogrid_add_firmware(fw_heap_probe SOURCES heap_probe.cpp)
set_target_properties(fw_heap_probe PROPERTIES EXCLUDE_FROM_ALL TRUE)
add_test(NAME target.no_heap_link
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target fw_heap_probe)
set_tests_properties(target.no_heap_link PROPERTIES
  PASS_REGULAR_EXPRESSION "undefined reference to .malloc.")

# Size arithmetic at the 32-bit wrap points, run on the board (sizes_probe.cpp): saturating
# sizes, and the stages refusing buffers that a wrapped size would have accepted.
if(TARGET topogrid_c)
  topogrid_add_firmware(fw_sizes_probe SOURCES sizes_probe.cpp LIBRARIES topogrid_c topogrid_graph topogrid_core)
  target_compile_options(fw_sizes_probe PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS> -ffreestanding)
  add_test(NAME target.sizes_wrap
    COMMAND sh -c "timeout 120 \"$@\" >\"$0\" 2>&1; rc=$?; cat \"$0\"; [ $rc -eq 0 ] && grep -q '^sizes ok$' \"$0\""
            ${CMAKE_CURRENT_BINARY_DIR}/sizes_probe.log ${TOPOGRID_QEMU_COMMAND} $<TARGET_FILE:fw_sizes_probe>)
  set_tests_properties(target.sizes_wrap PROPERTIES TIMEOUT 180 LABELS target)
endif()
