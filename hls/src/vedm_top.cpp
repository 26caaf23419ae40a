// The synthesis top level of the vEDM kernel. The frame store is a static on-chip array
// (128 x 128 x 32 bits = 512 Kbit: URAM on UltraScale+, or BRAM); for larger frames it would
// become an m_axi port with depth = MAX_W * MAX_H, as in the Vitis distance transform.
#include "topogrid_hls/vedm_hls.h"

namespace topogrid_hls {

void vedm_top(top_in_stream& in, top_out_stream& out, int w, int h) {
#pragma HLS INTERFACE axis port = in
#pragma HLS INTERFACE axis port = out
#pragma HLS INTERFACE s_axilite port = w
#pragma HLS INTERFACE s_axilite port = h
#pragma HLS INTERFACE s_axilite port = return
  static vec16 frame[top_max_w * top_max_h];
#pragma HLS BIND_STORAGE variable = frame type = RAM_1P impl = URAM
  vedm_frame<top_max_w, top_max_h>(in, out, frame, w, h);
}

}  // namespace topogrid_hls
