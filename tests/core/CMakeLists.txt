add_executable(core_tests
  main.cpp
  test_binarize.cpp
  test_wavefront.cpp
  test_vedm.cpp
  test_edge.cpp
  test_modes.cpp
  test_filter.cpp)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_compile_definitions(core_tests PRIVATE TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
target_link_libraries(core_tests PRIVATE topogrid_core topogrid_core_internal topogrid_host PkgConfig::CPPUTEST)
add_test(NAME core_tests COMMAND core_tests -v)
# Step 4 has an AVX2 path chosen at run time on x86-64 hosts; the environment variable keeps it
# to the SSE2 baseline, so a machine with AVX2 checks both (core/skeleton/src/vedm.cpp).
add_test(NAME core_tests.vedm_baseline COMMAND core_tests -v -g Vedm -g Modes)
set_tests_properties(core_tests.vedm_baseline PROPERTIES ENVIRONMENT TOPOGRID_VEDM_BASELINE=1)
