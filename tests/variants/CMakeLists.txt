# The variant suites: every level of every step that this build and CPU run, held bit for bit to
# the step's plain specification, and the level asked for checked against the one that ran
# (docs/design.md, "How the core is organised"). The variant definitions of the core tell the
# tests which variants exist (cmake/topogrid_variants.cmake).
add_executable(variant_tests
  main.cpp
  test_vedm_variants.cpp
  test_edge_variants.cpp)
target_include_directories(variant_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_compile_definitions(variant_tests PRIVATE TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  ${topogrid_variant_definitions})
target_link_libraries(variant_tests PRIVATE topogrid_core topogrid_core_internal topogrid_host PkgConfig::CPPUTEST)
add_test(NAME variant_tests COMMAND variant_tests -v)
