# Every variant level a build holds against the plain specification of each step, bit for bit
# (topogrid/simd.h). One executable; each step's tests are their own file and TEST_GROUP.
add_executable(variant_tests
  main.cpp
  test_graph_variants.cpp)  # steps 6-10: the graph's scans
# ../graph: the graph tests' fixture (built_graph), shared rather than written again.
target_include_directories(variant_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support ${CMAKE_CURRENT_SOURCE_DIR}/../graph)
target_compile_definitions(variant_tests PRIVATE TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
target_link_libraries(variant_tests PRIVATE topogrid_graph topogrid_core topogrid_core_internal topogrid_host
                      PkgConfig::CPPUTEST)
add_test(NAME variant_tests COMMAND variant_tests -v)
