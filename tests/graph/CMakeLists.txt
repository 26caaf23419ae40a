add_executable(graph_tests
  main.cpp
  test_graph_synthetic.cpp
  test_graph_pools.cpp
  test_graph_maps.cpp
  test_graph_leaves.cpp
  test_graph_drawn.cpp)
target_include_directories(graph_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_compile_definitions(graph_tests PRIVATE TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
target_link_libraries(graph_tests PRIVATE topogrid_graph topogrid_core topogrid_core_internal topogrid_host PkgConfig::CPPUTEST)
add_test(NAME graph_tests COMMAND graph_tests -v)

# The rotation tests' building as a PGM, for docs/pictures.md (not a test).
add_executable(drawn_building_pgm drawn_building_pgm.cpp)
target_include_directories(drawn_building_pgm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(drawn_building_pgm PRIVATE topogrid_core topogrid_core_internal)
