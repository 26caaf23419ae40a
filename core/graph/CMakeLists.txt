# topogrid::graph — steps 6-10, the bounded-pool module. Same rules as the core: freestanding,
# no heap, no float; all storage comes from the caller (graph_pools).
add_library(topogrid_graph STATIC
  src/components.cpp  # step 6: which skeleton components are kept
  src/vertices.cpp    # step 7: vertex pixels
  src/clusters.cpp    # step 8: clusters, centres, zones
  src/segments.cpp    # step 9: edges between clusters
  src/graph.cpp       # step 10 and build_graph
  src/passages.cpp    # robot mode, before step 6: passages step 5's M' test cut
  src/pools.cpp)      # the pools carved from one buffer
# The scans' variants (src/scans/variants.h): the plain specification is a header of the steps;
# the SSE2 variant is its own file, in the builds that hold that level.
if(TOPOGRID_VARIANT_SSE2)
  target_sources(topogrid_graph PRIVATE src/scans/scans_sse2.cpp)
endif()
add_library(topogrid::graph ALIAS topogrid_graph)
target_include_directories(topogrid_graph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(topogrid_graph PUBLIC topogrid_core)
target_compile_options(topogrid_graph PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS>)
if(CMAKE_CROSSCOMPILING)
  target_compile_options(topogrid_graph PRIVATE -ffreestanding)
endif()
target_compile_definitions(topogrid_graph PRIVATE ${topogrid_variant_definitions} ${topogrid_graph_feature_definitions})
# core/skeleton/internal: the dispatch's variant tables (topogrid/detail/variants.h).
target_include_directories(topogrid_graph PRIVATE ${PROJECT_SOURCE_DIR}/core/skeleton/internal)
set_target_properties(topogrid_graph PROPERTIES OUTPUT_NAME topogrid_graph)
