# The variant suites: every level of every step that this build and CPU run, held bit for bit to
# the step's plain specification, and the level asked for checked against the one that ran
# (docs/design.md, "How the core is organised"). The core's own dispatch tables tell the tests
# which variants exist (topogrid/detail/variant_levels.h).
set(variant_test_sources
  test_wavefront_variants.cpp
  test_vedm_variants.cpp
  test_edge_variants.cpp
  test_graph_variants.cpp)
# ../graph: the graph tests' fixture (built_graph), shared rather than written again.
set(variant_test_includes ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../support
    ${CMAKE_CURRENT_SOURCE_DIR}/../graph)

if(NOT CMAKE_CROSSCOMPILING)
  add_executable(variant_tests main.cpp ${variant_test_sources})
  target_include_directories(variant_tests PRIVATE ${variant_test_includes})
  target_compile_definitions(variant_tests PRIVATE TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
    ${topogrid_variant_definitions} ${topogrid_graph_feature_definitions})
  target_link_libraries(variant_tests PRIVATE topogrid_graph topogrid_core topogrid_core_internal topogrid_host
                        PkgConfig::CPPUTEST)
  add_test(NAME variant_tests COMMAND variant_tests -v)
  return()
endif()

# On a board (cross presets): the same sources in one image run under QEMU, where the DSP
# variants meet the specification. CppUTest is built for the host only, so the image takes the
# runner of tests/target/harness (the suite's macros over the port's console), and the C and
# C++ libraries with a heap that only this image has. The bundled maps stay on the host. Arm
# boards only (the RISC-V toolchain has no C++ library), and those whose run was checked (cortex-m0plus, cortex-m4, cortex-m7).
if(NOT TOPOGRID_TARGET MATCHES "^cortex-m(0plus|4|7)$" OR NOT TARGET topogrid_graph)
  return()
endif()
# The random grids' largest side: the host's, whose cases peak at 1.7 MB of heap, which the
# 4 MiB of RAM of QEMU's mps2 boards hold. A smaller side makes a smaller suite for a board with
# less RAM; the heap is sized from it (about 19 bytes per pixel of the largest grid at 300 px).
set(TOPOGRID_VARIANT_TESTS_MAX_SIDE 300 CACHE STRING "Largest side (px) of the variant suite's random grids on a board")
math(EXPR variant_tests_heap "${TOPOGRID_VARIANT_TESTS_MAX_SIDE} * ${TOPOGRID_VARIANT_TESTS_MAX_SIDE} * 32 + 262144")
set(harness ${PROJECT_SOURCE_DIR}/tests/target/harness)
topogrid_add_firmware(fw_variant_tests
  SOURCES ${variant_test_sources} ${harness}/runner.cpp ${harness}/hosted.cpp
  LIBRARIES topogrid_graph topogrid_core topogrid_core_internal)
# The harness's CppUTest/TestHarness.h first, in place of CppUTest's.
target_include_directories(fw_variant_tests PRIVATE ${harness} ${variant_test_includes})
target_compile_definitions(fw_variant_tests PRIVATE ${topogrid_variant_definitions} ${topogrid_graph_feature_definitions}
  TOPOGRID_VARIANT_TESTS_MAX_SIDE=${TOPOGRID_VARIANT_TESTS_MAX_SIDE} TOPOGRID_VARIANT_TESTS_BUNDLED_MAPS=0
  TOPOGRID_HARNESS_HEAP_BYTES=${variant_tests_heap})
target_link_libraries(fw_variant_tests PRIVATE -Wl,--start-group stdc++_nano supc++_nano c_nano gcc
                      -Wl,--end-group)
# Passes only when the image exits 0 (no test failed) and says so.
add_test(NAME target.variant_tests
  COMMAND sh -c "timeout 1200 \"$@\" >\"$0\" 2>&1; rc=$?; cat \"$0\"; [ $rc -eq 0 ] && grep -q '^OK (' \"$0\""
          ${CMAKE_CURRENT_BINARY_DIR}/variant_tests.qemu.log ${TOPOGRID_QEMU_COMMAND} $<TARGET_FILE:fw_variant_tests>)
set_tests_properties(target.variant_tests PROPERTIES TIMEOUT 1500 LABELS target)
