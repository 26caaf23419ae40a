# Cross builds: firmware projects outside the tree, built from scratch against the prefix
# that integration.install writes (only the prefix and the programs' own sources: the
# toolchain file is the installed one), run in QEMU and compared with the host build of the
# same program (examples/CMakeLists.txt writes the references). An image that links without
# its reset code (text = 0, "cannot find entry symbol") fails them.
# The consumers are the examples, so a build without them (the preset cortex-m0plus-small: its
# library refuses the examples' default graph parameters) has none.
if(NOT TOPOGRID_BUILD_EXAMPLES)
  return()
endif()
set(examples ${PROJECT_SOURCE_DIR}/examples)
set(expected_fw ${PROJECT_BINARY_DIR}/examples/host_example_firmware.expected)
set(expected_c ${PROJECT_BINARY_DIR}/examples/host_example_c.expected)
set(toolchain ${prefix}/share/topogrid/toolchains/${TOPOGRID_TARGET}.cmake)
set(consumer_args -DCMAKE_TOOLCHAIN_FILE=${toolchain} -DCMAKE_PREFIX_PATH=${prefix} -DEXAMPLES_DIR=${examples}
                  -DCMAKE_BUILD_TYPE=MinSizeRel)
set(firmware_consumer sh ${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumer.sh ${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumer)
set(triple ${TOPOGRID_TRIPLE})
set(qemu ${TOPOGRID_QEMU_COMMAND})

add_test(NAME integration.firmware_consumer
  COMMAND ${firmware_consumer} ${work}/firmware_consumer ${expected_fw} ${triple} ${TOPOGRID_PORT_ENTRY}
          ${consumer_args} -- ${qemu})
set(tests integration.firmware_consumer)

# The other float ABI's libraries, picked by the consumer's -mfloat-abi (its toolchain file's
# TOPOGRID_FLOAT_ABI), in the same prefix.
foreach(abi ${TOPOGRID_OTHER_ABIS})
  add_test(NAME integration.firmware_consumer_${abi}_float
    COMMAND ${CMAKE_COMMAND} -E env FLOAT_ABI=${abi}
            ${firmware_consumer} ${work}/firmware_consumer_${abi} ${expected_fw} ${triple} ${TOPOGRID_PORT_ENTRY}
            ${consumer_args} -DTOPOGRID_FLOAT_ABI=${abi} -- ${qemu})
  list(APPEND tests integration.firmware_consumer_${abi}_float)
endforeach()

# "Your own board": the project's memory.ld wins over the prefix's.
if(TOPOGRID_TRIPLE STREQUAL "arm-none-eabi")
  add_test(NAME integration.firmware_consumer_own_board
    COMMAND ${CMAKE_COMMAND} -E env RAM_ORIGIN=20100000
            ${firmware_consumer} ${work}/firmware_consumer_own_board ${expected_fw} ${triple} ${TOPOGRID_PORT_ENTRY}
            ${consumer_args} -DBOARD_DIR=${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumer/own_board -- ${qemu})
  list(APPEND tests integration.firmware_consumer_own_board)
endif()

# The pkg-config route of a Makefile firmware: the C example, linked by the cross compilers.
find_program(TOPOGRID_MAKE NAMES make gmake)
find_program(TOPOGRID_PKG_CONFIG NAMES pkg-config pkgconf)
if(TOPOGRID_MAKE AND TOPOGRID_PKG_CONFIG)
  set(out ${work}/firmware_makefile)
  add_test(NAME integration.firmware_pkg_config_makefile
    COMMAND sh -c "rm -rf \"$2\" && mkdir -p \"$2\" && PKG_CONFIG_PATH=\"$1/lib/pkgconfig\" \"$0\" -C \"$3\" OUT=\"$2\" CC=$4-gcc CXX=$4-g++ PROGRAMS=example_c && shift 4 && sh \"$@\""
            ${TOPOGRID_MAKE} ${prefix} ${out} ${CMAKE_CURRENT_SOURCE_DIR}/makefile_consumer ${triple}
            ${examples}/run_example.sh ${out}/example_c.qemu.log ${expected_c} ${qemu} ${out}/example_c)
  list(APPEND tests integration.firmware_pkg_config_makefile)
endif()

# A component the prefix lacks: NOT FOUND, with a reason that names it.
add_test(NAME integration.find_package_missing_host
  COMMAND sh -c "cmake -S \"$0\" -B \"$1\" \"$@\" 2>&1; rm -rf \"$1\""
          ${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumer ${work}/firmware_consumer_host ${consumer_args}
          -DEXTRA_COMPONENTS=host)
set_tests_properties(integration.find_package_missing_host PROPERTIES
  PASS_REGULAR_EXPRESSION "component[ \n]+host[ \n]+\\(map[ \n]+readers")
list(APPEND tests integration.find_package_missing_host)
set_tests_properties(${tests} PROPERTIES FIXTURES_REQUIRED topogrid_prefix TIMEOUT 600 LABELS target)
