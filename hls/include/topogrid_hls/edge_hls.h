#ifndef TOPOGRID_HLS_EDGE_HLS_H
#define TOPOGRID_HLS_EDGE_HLS_H
// Step 5 (the edge test) as an HLS function after step 4's passes: the read-out of the frame
// store with the skeleton flag, the architecture of hls/rtl/edge_readout.sv. Per pixel, in
// raster order, its vector and the flag the core's topogrid::edge_test sets
// (hls/include/topogrid_hls/edge_rule.h states the rule).
//
// The frame store is read once per pixel in raster order, w + 1 pixels ahead of the pixel being
// tested: two row buffers hold the two rows above the incoming pixel and a 3 x 3 window of
// registers the tested pixel's neighbourhood. The midpoint of the two seeds can lie anywhere in
// the frame, so the test reads the frame store a second time: with a single-port frame store
// the loop reaches II=2 (the RTL's two clocks per pixel), with a dual-port one II=1.
#include <stdint.h>

#include "topogrid_hls/edge_rule.h"
#include "topogrid_hls/stream.h"
#include "topogrid_hls/vedm_hls.h"

namespace topogrid_hls {

struct edge_out {
  vec16 v;       // the vector, (none, none) where there is none
  uint8_t edge;  // 1: the core's flag::edge
};

template <int MAX_W, int MAX_H, typename OutStream>
void edge_readout(const vec16 (&frame)[MAX_W * MAX_H], OutStream& out, int w, int h, const edge_limits& lim) {
  vec16 rb1[MAX_W], rb2[MAX_W];  // the rows one and two above the incoming pixel
#pragma HLS BIND_STORAGE variable = rb1 type = RAM_S2P impl = BRAM
#pragma HLS BIND_STORAGE variable = rb2 type = RAM_S2P impl = BRAM
  vec16 win[3][3];
#pragma HLS ARRAY_PARTITION variable = win complete dim = 0
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) win[r][k] = no_vector();
  int rx = 0, ry = 0, cx = 0, cy = 0;
  const int positions = (h + 1) * w + 1;  // the last pixel's lower right neighbour, then one
EDGE_PIXELS:
  for (int t = 0; t < positions; ++t) {
#pragma HLS PIPELINE II = 2
#pragma HLS LOOP_TRIPCOUNT min = 3 max = (MAX_H + 1) * MAX_W + 1
#pragma HLS DEPENDENCE variable = rb1 inter false
#pragma HLS DEPENDENCE variable = rb2 inter false
    const vec16 in = ry < h ? frame[ry * MAX_W + rx] : no_vector();
    const vec16 up1 = rb1[rx], up2 = rb2[rx];
    rb2[rx] = up1;
    rb1[rx] = in;
    for (int r = 0; r < 3; ++r) {
#pragma HLS UNROLL
      win[r][0] = win[r][1];
      win[r][1] = win[r][2];
    }
    win[0][2] = up2;
    win[1][2] = up1;
    win[2][2] = in;
    if (++rx == w) {
      rx = 0;
      ++ry;
    }
    if (t < w + 1) continue;  // the window's centre is pixel t - w - 1 of the frame
    vec16 n[3][3];            // the window, no_vector() outside the box
#pragma HLS ARRAY_PARTITION variable = n complete dim = 0
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) {
#pragma HLS UNROLL
        const bool outside = (r == 0 && cy == 0) || (r == 2 && cy == h - 1) || (k == 0 && cx == 0) ||
                             (k == 2 && cx == w - 1);
        n[r][k] = outside ? no_vector() : win[r][k];
      }
    edge_out o;
    o.v = has_vector(n[1][1]) ? n[1][1] : no_vector();
    o.edge = edge_pixel(n, cx, cy, w, h, lim, [&frame](int32_t ax, int32_t ay) { return frame[ay * MAX_W + ax]; })
                 ? 1
                 : 0;
    out.write(o);
    if (++cx == w) {
      cx = 0;
      ++cy;
    }
  }
}

// Steps 4 and 5 on one w x h frame: the passes, then the read-out with the flag. d_half, l_half:
// D and L in half pixels (the core's robot_radius_half_px, egvg_distance_half_px).
template <int MAX_W, int MAX_H, typename InStream, typename OutStream>
void vedm_edge_frame(InStream& in, OutStream& out, vec16 (&frame)[MAX_W * MAX_H], int w, int h, uint32_t d_half,
                     uint32_t l_half) {
  vedm_passes<MAX_W, MAX_H>(in, frame, w, h);
  edge_readout<MAX_W, MAX_H>(frame, out, w, h, make_edge_limits(d_half, l_half));
}

// The top level with step 5 (hls/src/vedm_edge_top.cpp): as vedm_top, plus D and L over AXI-Lite.
typedef stream<edge_out, top_max_w * top_max_h> top_edge_out_stream;
void vedm_edge_top(top_in_stream& in, top_edge_out_stream& out, int w, int h, uint32_t d_half, uint32_t l_half);

}  // namespace topogrid_hls

#endif
