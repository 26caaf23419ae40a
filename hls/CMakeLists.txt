# topogrid::hls — step 4 as an HLS kernel (C++, compiled here for C simulation) and the same
# architecture as RTL (hls/rtl/, simulated by the Verilator testbench in tests/hls/).
add_library(topogrid_hls STATIC src/vedm_top.cpp src/vedm_edge_top.cpp)
add_library(topogrid::hls ALIAS topogrid_hls)
target_include_directories(topogrid_hls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(topogrid_hls PUBLIC topogrid_core topogrid_core_internal)
# HLS pragmas and loop labels are for the HLS tool; the host compiler would warn on each.
target_compile_options(topogrid_hls PUBLIC -Wno-unknown-pragmas -Wno-unused-label)
target_compile_options(topogrid_hls PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS>)
