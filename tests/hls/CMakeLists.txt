# Checks of hls/ against the core, bit for bit: the C simulation of the HLS kernel, and (when
# verilator is installed) the RTL streamed through a Verilator testbench.
add_library(hls_frame_cases STATIC frame_cases.cpp)
target_link_libraries(hls_frame_cases PUBLIC topogrid_core topogrid_core_internal topogrid_host)
target_include_directories(hls_frame_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

add_executable(test_vedm_hls test_vedm_hls.cpp)
target_link_libraries(test_vedm_hls PRIVATE topogrid_hls hls_frame_cases PkgConfig::CPPUTEST)
target_compile_definitions(test_vedm_hls PRIVATE TOPOGRID_MAPS_DIR="${PROJECT_SOURCE_DIR}/tests/data/maps")
add_test(NAME hls.vedm_csim COMMAND test_vedm_hls)

# The RTL under Verilator, one model per parameter set (W, H, CW, BANKS, EDGE): 128 x 128 with
# 8-bit vectors and two frame stores (the int8 mode's largest zone box, the UP5K SPRAM build),
# with step 5 and without; 64 x 64 with one frame store, with 16-bit vectors and step 5, and
# with 8-bit vectors without (the BRAM builds). hls/synth/synth.sh reads their cycle counts.
find_program(VERILATOR_BIN verilator)
if(VERILATOR_BIN)
  find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
endif()
if(VERILATOR_BIN AND verilator_FOUND)
  foreach(config "128;128;8;2;1" "128;128;8;2;0" "64;64;16;1;1" "64;64;8;1;0")
    list(GET config 0 w)
    list(GET config 1 h)
    list(GET config 2 cw)
    list(GET config 3 banks)
    list(GET config 4 edge)
    set(suffix _b${banks}_e${edge})
    set(model Vvedm_${w}x${h}_cw${cw}${suffix})
    set(tb tb_vedm_rtl_${w}x${h}_cw${cw}${suffix})
    add_executable(${tb} tb_vedm_rtl.cpp)
    target_link_libraries(${tb} PRIVATE hls_frame_cases)
    target_compile_definitions(${tb} PRIVATE VEDM_MODEL=${model} VEDM_MODEL_HEADER="${model}.h"
                                             VEDM_W=${w} VEDM_H=${h} VEDM_CW=${cw}
                                             VEDM_BANKS=${banks} VEDM_EDGE=${edge})
    verilate(${tb} SOURCES ${PROJECT_SOURCE_DIR}/hls/rtl/vedm_stream.sv ${PROJECT_SOURCE_DIR}/hls/rtl/edge_readout.sv
             TOP_MODULE vedm_stream
             PREFIX ${model} VERILATOR_ARGS -Wall -GW=${w} -GH=${h} -GCW=${cw} -GBANKS=${banks} -GEDGE=${edge}
                            ${VEDM_VERILATOR_EXTRA})
    add_test(NAME hls.vedm_rtl_${w}x${h}_cw${cw}${suffix} COMMAND ${tb} ${PROJECT_SOURCE_DIR}/tests/data/maps)
  endforeach()
else()
  message(STATUS "verilator not found: the RTL testbench of hls/rtl is not built (tests/hls)")
endif()
