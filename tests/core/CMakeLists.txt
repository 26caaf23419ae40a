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
