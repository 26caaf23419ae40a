# Checks of hls/ against the core, bit for bit: the C simulation of the HLS kernel, and (when
# verilator is installed) the RTL streamed through a Verilator testbench.
add_library(hls_frame_cases STATIC frame_cases.cpp)
target_link_libraries(hls_frame_cases PUBLIC topogrid_core)
target_include_directories(hls_frame_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(test_vedm_hls test_vedm_hls.cpp)
target_link_libraries(test_vedm_hls PRIVATE topogrid_hls hls_frame_cases PkgConfig::CPPUTEST)
target_compile_definitions(test_vedm_hls PRIVATE TOPOGRID_MAPS_DIR="${PROJECT_SOURCE_DIR}/tests/data/maps")
add_test(NAME hls.vedm_csim COMMAND test_vedm_hls)
