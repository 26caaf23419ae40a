add_executable(graph_tests
  main.cpp
  test_graph_synthetic.cpp
  test_graph_pools.cpp
  test_graph_maps.cpp
  test_graph_leaves.cpp
  test_graph_passages.cpp
  test_graph_drawn.cpp)
target_include_directories(graph_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_compile_definitions(graph_tests PRIVATE TOPOGRID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
target_link_libraries(graph_tests PRIVATE topogrid_graph topogrid_core topogrid_core_internal topogrid_host PkgConfig::CPPUTEST)
add_test(NAME graph_tests COMMAND graph_tests -v)

# The module as a build without its optional features compiles it (core/graph/src/features.h,
# cmake/topogrid_graph_features.cmake): its sources built here with every TOPOGRID_GRAPH_* at 0,
# beside the full library the other tests link.
include(${PROJECT_SOURCE_DIR}/cmake/topogrid_host_reference.cmake)
add_executable(graph_feature_tests main.cpp test_graph_features.cpp ${topogrid_reference_graph_sources})
target_include_directories(graph_feature_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support
                           ${PROJECT_SOURCE_DIR}/core/graph/include ${PROJECT_SOURCE_DIR}/core/skeleton/internal)
set(no_features)
foreach(feature ${topogrid_graph_features})
  list(APPEND no_features TOPOGRID_GRAPH_${feature}=0)
endforeach()
target_compile_definitions(graph_feature_tests PRIVATE ${no_features} TOPOGRID_VARIANT_PORTABLE=0
                           TOPOGRID_VARIANT_ARM_DSP=0 TOPOGRID_VARIANT_SSE2=0 TOPOGRID_VARIANT_AVX2=0)
target_compile_options(graph_feature_tests PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS>)
target_link_libraries(graph_feature_tests PRIVATE topogrid_core topogrid_core_internal PkgConfig::CPPUTEST)
add_test(NAME graph_feature_tests COMMAND graph_feature_tests -v)

# The rotation tests' building as a PGM, for docs/pictures.md (not a test).
add_executable(drawn_building_pgm drawn_building_pgm.cpp)
target_include_directories(drawn_building_pgm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(drawn_building_pgm PRIVATE topogrid_core topogrid_core_internal)
