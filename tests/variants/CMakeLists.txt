# Every variant level of the hot loops this build holds, held to each step's plain
# specification bit for bit (topogrid/simd.h): one test file per step.
add_executable(variant_tests
  main.cpp
  test_wavefront_variants.cpp)
target_include_directories(variant_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_compile_definitions(variant_tests PRIVATE TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
target_link_libraries(variant_tests PRIVATE topogrid_core topogrid_core_internal topogrid_host PkgConfig::CPPUTEST)
add_test(NAME variant_tests COMMAND variant_tests -v)
