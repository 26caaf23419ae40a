# For a user with Vitis HLS (not available where this project is built and tested, so never run
# here): C synthesis of the two top levels, from the repository's root:
#
#   vitis_hls -f hls/synth/vitis_hls.tcl
#
# then read vedm_hls_prj/*/syn/report/*_csynth.rpt for the II of each labelled loop (FWD_LTR,
# FWD_RTL, BWD_RTL, BWD_LTR, READ_OUT: 1; EDGE_PIXELS: 2 on the single-port frame store), the
# latency and the resources. The C simulation is ctest's hls.vedm_csim (tests/hls/test_vedm_hls.cpp,
# which needs the core library); C/RTL co-simulation would take that test with a small frame.
# part: any device with URAM for the 128 x 128 frame store (or change BIND_STORAGE to BRAM).
foreach top {vedm_top vedm_edge_top} {
  open_project -reset vedm_hls_prj
  set_top $top
  add_files hls/src/vedm_top.cpp -cflags "-Ihls/include -Icore/skeleton/include"
  add_files hls/src/vedm_edge_top.cpp -cflags "-Ihls/include -Icore/skeleton/include"
  open_solution -reset $top
  set_part xczu7ev-ffvc1156-2-e
  create_clock -period 4
  csynth_design
}
exit
