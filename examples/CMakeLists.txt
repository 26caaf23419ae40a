# The examples: C++ firmware, C firmware (C99, through topogrid.h) and a host program that
# reads a ROS map. Host builds make host programs of all three; cross builds make firmware
# images of the first two and run them in QEMU. With tests on, each run is a ctest test.
set(run_example sh ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh)
set(port_include ${PROJECT_SOURCE_DIR}/port/include)
# The port API on a host (console = stdout, counters read 0): topogrid_port in a host build,
# its source for the host reference of a cross build.
set(host_port ${PROJECT_SOURCE_DIR}/port/stdio/port_stdio.cpp)

# C with the flags the issue asks of C firmware: -std=c99 -Wall -Wextra -Werror (and -pedantic).
function(example_c_flags target)
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:C>:-std=c99 -Wall -Wextra -Werror -pedantic>)
endfunction()

if(NOT CMAKE_CROSSCOMPILING)
  add_executable(example_c c/main.c)
  target_link_libraries(example_c PRIVATE topogrid::c topogrid_port)
  example_c_flags(example_c)

  add_executable(example_firmware firmware/main.cpp)
  target_link_libraries(example_firmware PRIVATE topogrid::graph topogrid_port)
  target_compile_options(example_firmware PRIVATE -Wall -Wextra -Wconversion -Wshadow -Werror)

  if(TARGET topogrid_cli)
    add_executable(example_host host/main.cpp)
    target_link_libraries(example_host PRIVATE topogrid_cli)
    target_compile_options(example_host PRIVATE -Wall -Wextra -Wshadow -Werror)
  endif()

  if(TOPOGRID_BUILD_TESTS)
    add_test(NAME example.c.host COMMAND ${run_example} ${CMAKE_CURRENT_BINARY_DIR}/example_c.log - $<TARGET_FILE:example_c>)
    add_test(NAME example.firmware.host
             COMMAND ${run_example} ${CMAKE_CURRENT_BINARY_DIR}/example_firmware.log - $<TARGET_FILE:example_firmware>)
    if(TARGET example_host)
      add_test(NAME example.host.ros_map
               COMMAND $<TARGET_FILE:example_host> ${PROJECT_SOURCE_DIR}/tests/data/maps/aws_small_house.yaml 0.2)
      set_tests_properties(example.host.ros_map PROPERTIES
        PASS_REGULAR_EXPRESSION "graph: [1-9][0-9]* vertices, [1-9][0-9]* edges"
        FAIL_REGULAR_EXPRESSION "error|: bad_|usage")
    endif()
  endif()
elseif(COMMAND topogrid_add_firmware)
  topogrid_add_firmware(example_firmware SOURCES firmware/main.cpp LIBRARIES topogrid_graph)
  target_compile_options(example_firmware PRIVATE -Wall -Wextra -Wconversion -Wshadow -Werror -ffreestanding)

  topogrid_add_firmware(example_c SOURCES c/main.c LIBRARIES topogrid_c)
  example_c_flags(example_c)
  target_compile_options(example_c PRIVATE -ffreestanding)

  if(TOPOGRID_BUILD_TESTS)
    # The host builds of both examples, by the host compilers: their graphs are the references
    # the QEMU runs must print line for line.
    find_program(TOPOGRID_HOST_CC NAMES cc gcc REQUIRED)
    find_program(TOPOGRID_HOST_CXX NAMES g++ c++ REQUIRED)
    # The library's plain specification alone (no variant file), as the target tests' references.
    file(GLOB_RECURSE library_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/skeleton/src/*.cpp
         ${PROJECT_SOURCE_DIR}/core/graph/src/*.cpp ${PROJECT_SOURCE_DIR}/core/capi/src/*.cpp)
    list(FILTER library_sources EXCLUDE REGEX "_(portable|arm_dsp|sse2|avx2)\\.cpp$")
    set(includes -DTOPOGRID_VARIANT_PORTABLE=0 -DTOPOGRID_VARIANT_ARM_DSP=0 -DTOPOGRID_VARIANT_SSE2=0
                 -DTOPOGRID_VARIANT_AVX2=0 -I${PROJECT_SOURCE_DIR}/core/skeleton/internal
                 -I${PROJECT_SOURCE_DIR}/core/skeleton/src
                 -I${PROJECT_SOURCE_DIR}/core/skeleton/include -I${PROJECT_SOURCE_DIR}/core/graph/include
                 -I${PROJECT_SOURCE_DIR}/core/capi/include -I${port_include})
    set(host_c ${CMAKE_CURRENT_BINARY_DIR}/host_example_c)
    set(c_main ${CMAKE_CURRENT_SOURCE_DIR}/c/main.c)
    add_custom_command(OUTPUT ${host_c} ${host_c}.expected
      COMMAND ${TOPOGRID_HOST_CC} -std=c99 -Wall -Wextra -Werror -pedantic -O2 ${includes} -c ${c_main}
              -o host_example_c_main.o
      COMMAND ${TOPOGRID_HOST_CXX} -std=c++17 -O2 ${includes} host_example_c_main.o ${host_port}
              ${library_sources} -o ${host_c}
      COMMAND ${host_c} > ${host_c}.expected
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      DEPENDS ${c_main} ${host_port} ${library_sources}
      COMMENT "Building and running the host reference of the C example")
    add_custom_target(example_c_reference ALL DEPENDS ${host_c}.expected)
    set(host_fw ${CMAKE_CURRENT_BINARY_DIR}/host_example_firmware)
    set(fw_main ${CMAKE_CURRENT_SOURCE_DIR}/firmware/main.cpp)
    add_custom_command(OUTPUT ${host_fw} ${host_fw}.expected
      COMMAND ${TOPOGRID_HOST_CXX} -std=c++17 -O2 -Wall -Wextra -Wconversion -Werror ${includes} ${fw_main}
              ${host_port} ${library_sources} -o ${host_fw}
      COMMAND ${host_fw} > ${host_fw}.expected
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      DEPENDS ${fw_main} ${CMAKE_CURRENT_SOURCE_DIR}/common/print.h ${host_port} ${library_sources}
      COMMENT "Building and running the host reference of the C++ firmware example")
    add_custom_target(example_firmware_reference ALL DEPENDS ${host_fw}.expected)

    add_test(NAME example.c.qemu COMMAND ${run_example} ${CMAKE_CURRENT_BINARY_DIR}/example_c.qemu.log
             ${host_c}.expected ${TOPOGRID_QEMU_COMMAND} $<TARGET_FILE:example_c>)
    add_test(NAME example.firmware.qemu COMMAND ${run_example} ${CMAKE_CURRENT_BINARY_DIR}/example_firmware.qemu.log
             ${host_fw}.expected ${TOPOGRID_QEMU_COMMAND} $<TARGET_FILE:example_firmware>)
    set_tests_properties(example.c.qemu example.firmware.qemu PROPERTIES TIMEOUT 400 LABELS target)
  endif()
endif()
