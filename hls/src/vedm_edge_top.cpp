// The synthesis top level of steps 4 and 5: vedm_top's frame store and streams, the edge test
// as the read-out (hls/include/topogrid_hls/edge_hls.h); D and L over AXI-Lite.
#include "topogrid_hls/edge_hls.h"

namespace topogrid_hls {

void vedm_edge_top(top_in_stream& in, top_edge_out_stream& out, int w, int h, uint32_t d_half, uint32_t l_half) {
#pragma HLS INTERFACE axis port = in
#pragma HLS INTERFACE axis port = out
#pragma HLS INTERFACE s_axilite port = w
#pragma HLS INTERFACE s_axilite port = h
#pragma HLS INTERFACE s_axilite port = d_half
#pragma HLS INTERFACE s_axilite port = l_half
#pragma HLS INTERFACE s_axilite port = return
  static vec16 frame[top_max_w * top_max_h];
#pragma HLS BIND_STORAGE variable = frame type = RAM_1P impl = URAM
  vedm_edge_frame<top_max_w, top_max_h>(in, out, frame, w, h, d_half, l_half);
}

}  // namespace topogrid_hls
