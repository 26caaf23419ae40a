#ifndef TOPOGRID_HLS_VEDM_HLS_H
#define TOPOGRID_HLS_VEDM_HLS_H
// Step 4 (Danielsson's vector distance map) as an HLS kernel: the same raster passes as
// core/skeleton/src/vedm.cpp, in the same candidate order, with the same per-pixel update
// (topogrid::relax), repeated under the same rule, so the vectors are equal bit for bit.
// hls/rtl/vedm_stream.sv is the same architecture written by hand.
//
// Interface (one frame = the zone box, w x h pixels, w <= MAX_W, h <= MAX_H):
//   in   w*h pixel classes, rows top to bottom, each left to right. A class is the core's
//        flags & 3: bit 0 flag::reached (the pixel gets a vector), bit 1 flag::seed (0, 0).
//   out  w*h vectors (dx, dy), in the same order, read out of the frame store once the last
//        pair of passes is done. A pixel without a vector gives (none, none).
//
// Architecture, per row, each sub-pass one pixel per clock (II=1):
//   forward  A: left to right, candidates W (carried in a register), NW, N, NE (line buffer);
//               the current word from the input stream (first pair) or the frame store
//            B: right to left, candidate E (carried); the row is read back from the line
//               buffer, which is what makes the reversal explicit: A writes it, B reads it;
//               B's results go to the frame store
//   backward C: right to left, current value from the frame store, candidates E, SW, S, SE
//            D: left to right, candidate W; D's results go back to the frame store, and D
//               counts the reached pixels still without a vector
// The pair of passes is repeated while it leaves a reached pixel without a vector and gave at
// least one pixel its first vector (the core's rule: with a seed in the zone, every reached
// pixel ends with a vector). Then one read-out pass streams the frame store out.
// One line buffer of MAX_W words serves all four sub-passes in place: at column x a sub-pass
// has already moved the previous row's words x-1 .. x+1 into a three-register window, so it
// overwrites word x with its own result. The frame store (MAX_W * MAX_H words, caller-owned,
// an m_axi buffer or on-chip RAM) holds each pass's result for the next one.
//
// Stored word: a vector, or dx == none. For a pixel without a vector, dy tells whether it may
// still get one: dy == open (reached, no candidate yet) or dy == none (not reached: never
// updated). Seeds hold (0, 0), which no candidate can replace, so they need no flag.
#include <stdint.h>

#include "topogrid/vedm_kernel.h"
#include "topogrid_hls/stream.h"

#ifndef __SYNTHESIS__
#include <assert.h>
#endif

namespace topogrid_hls {

typedef uint8_t pixel_class;  // bit 0 reached, bit 1 seed (topogrid::flag values)
constexpr pixel_class class_reached = 1u << 0;
constexpr pixel_class class_seed = 1u << 1;

struct vec16 {
  int16_t dx;
  int16_t dy;
};

constexpr int16_t none = -32768;  // coord_traits<int16_t>::none
constexpr int16_t open = 0;       // dy of a reached pixel that has no vector yet

inline bool has_vector(vec16 v) {
#pragma HLS INLINE
  return v.dx != none;
}
inline bool updatable(vec16 v) {
#pragma HLS INLINE
  return v.dx != none || v.dy != none;
}
inline vec16 make_vec(int16_t dx, int16_t dy) {
#pragma HLS INLINE
  vec16 v;
  v.dx = dx;
  v.dy = dy;
  return v;
}
inline vec16 no_vector() {
#pragma HLS INLINE
  return make_vec(none, none);
}

// The initial word of a pixel (the core's init()).
inline vec16 initial(pixel_class c) {
#pragma HLS INLINE
  if (c & class_seed) return make_vec(0, 0);
  return make_vec(none, (c & class_reached) ? open : none);
}

// The per-pixel update: the current word relaxed by up to four neighbours, in order, each at
// its offset (ox, oy). Neighbours without a vector give no candidate (the core's take()).
struct neighbour {
  vec16 v;
  int8_t ox;
  int8_t oy;
};

template <int N>
inline vec16 update(vec16 cur, const neighbour (&n)[N]) {
#pragma HLS INLINE
  if (!updatable(cur)) return cur;
  topogrid::best_vector b;
  b.x = has_vector(cur) ? cur.dx : 0;
  b.y = has_vector(cur) ? cur.dy : 0;
  b.n2 = has_vector(cur) ? topogrid::norm2(cur.dx, cur.dy) : UINT32_MAX;
CANDIDATES:
  for (int i = 0; i < N; ++i) {
#pragma HLS UNROLL
    if (has_vector(n[i].v)) topogrid::relax(b, n[i].v.dx, n[i].v.dy, n[i].ox, n[i].oy);
  }
  if (b.n2 == UINT32_MAX) return cur;                                     // keeps the open tag
  return make_vec(static_cast<int16_t>(b.x), static_cast<int16_t>(b.y));  // |b| < box side
}

// Whether the word is a reached pixel that has no vector (yet).
inline bool missing(vec16 v) {
#pragma HLS INLINE
  return !has_vector(v) && updatable(v);
}

// Sub-passes A + B of one row. `line` holds the forward result of row y-1 (ignored for the
// first row) and leaves with that of row y, which also goes to `frame_row`. In the first pair
// the current words come from the input stream (and `open_words` counts the reached ones),
// afterwards from `frame_row`.
template <int MAX_W, typename InStream>
void forward_row(InStream& in, vec16 (&line)[MAX_W], vec16* frame_row, int w, bool first_row, bool first_pair,
                 uint32_t& open_words) {
#pragma HLS INLINE off
  vec16 west = no_vector();
  vec16 nw = no_vector();
  vec16 n = first_row ? no_vector() : line[0];
FWD_LTR:
  for (int x = 0; x < w; ++x) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_W
#pragma HLS DEPENDENCE variable = line inter false
    const vec16 ne = (first_row || x + 1 >= w) ? no_vector() : line[x + 1];
    const vec16 cur = first_pair ? initial(in.read()) : frame_row[x];
    open_words += first_pair && missing(cur);
    const neighbour cand[4] = {{west, -1, 0}, {nw, -1, -1}, {n, 0, -1}, {ne, 1, -1}};
    const vec16 r = update(cur, cand);
    line[x] = r;  // row y-1's word x already sits in the window (n)
    west = r;
    nw = n;
    n = ne;
  }
  vec16 east = no_vector();
FWD_RTL:
  for (int x = w - 1; x >= 0; --x) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_W
#pragma HLS DEPENDENCE variable = line inter false
    const neighbour cand[1] = {{east, 1, 0}};
    const vec16 r = update(line[x], cand);
    line[x] = r;
    frame_row[x] = r;
    east = r;
  }
}

// Sub-passes C + D of one row. `line` holds the final result of row y+1 (ignored for the
// last row) and leaves with that of row y, which also goes back to `frame_row`. Adds the
// reached pixels it leaves without a vector to `missing_words`.
template <int MAX_W>
void backward_row(vec16 (&line)[MAX_W], vec16* frame_row, int w, bool last_row, uint32_t& missing_words) {
#pragma HLS INLINE off
  vec16 east = no_vector();
  vec16 se = no_vector();
  vec16 s = last_row ? no_vector() : line[w - 1];
BWD_RTL:
  for (int x = w - 1; x >= 0; --x) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_W
#pragma HLS DEPENDENCE variable = line inter false
    const vec16 sw = (last_row || x == 0) ? no_vector() : line[x - 1];
    const neighbour cand[4] = {{east, 1, 0}, {sw, -1, 1}, {s, 0, 1}, {se, 1, 1}};
    const vec16 r = update(frame_row[x], cand);
    line[x] = r;
    east = r;
    se = s;
    s = sw;
  }
  vec16 west = no_vector();
BWD_LTR:
  for (int x = 0; x < w; ++x) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_W
#pragma HLS DEPENDENCE variable = line inter false
    const neighbour cand[1] = {{west, -1, 0}};
    const vec16 r = update(line[x], cand);
    line[x] = r;
    frame_row[x] = r;
    west = r;
    missing_words += missing(r);
  }
}

// The passes of step 4 on one w x h frame, until the rule stops repeating them: `frame`, the
// caller's frame store (MAX_W * MAX_H words, row y at frame + y * MAX_W), then holds the vectors.
template <int MAX_W, int MAX_H, typename InStream>
void vedm_passes(InStream& in, vec16 (&frame)[MAX_W * MAX_H], int w, int h) {
#ifndef __SYNTHESIS__
  assert(w >= 1 && w <= MAX_W && h >= 1 && h <= MAX_H);
#endif
  vec16 line[MAX_W];
#pragma HLS BIND_STORAGE variable = line type = RAM_S2P impl = BRAM
  uint32_t missing_before = 0;  // the reached pixels, counted by the first forward pass
PAIRS:
  for (bool first_pair = true;; first_pair = false) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2
  FORWARD_ROWS:
    for (int y = 0; y < h; ++y) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_H
      forward_row<MAX_W>(in, line, &frame[y * MAX_W], w, y == 0, first_pair, missing_before);
    }
    uint32_t missing_words = 0;
  BACKWARD_ROWS:
    for (int y = h - 1; y >= 0; --y) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_H
      backward_row<MAX_W>(line, &frame[y * MAX_W], w, y == h - 1, missing_words);
    }
    if (missing_words == 0 || missing_words == missing_before) break;
    missing_before = missing_words;
  }
}

// The whole step 4 on one w x h frame: the passes, then the frame store read out.
template <int MAX_W, int MAX_H, typename InStream, typename OutStream>
void vedm_frame(InStream& in, OutStream& out, vec16 (&frame)[MAX_W * MAX_H], int w, int h) {
  vedm_passes<MAX_W, MAX_H>(in, frame, w, h);
READ_OUT_ROWS:
  for (int y = 0; y < h; ++y) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_H
  READ_OUT:
    for (int x = 0; x < w; ++x) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = MAX_W
      const vec16 v = frame[y * MAX_W + x];
      out.write(has_vector(v) ? v : no_vector());
    }
  }
}

// The top level an HLS tool takes as it is (hls/src/vedm_top.cpp): a 128 x 128 frame (the
// int8 mode's largest zone box), AXI-Stream in and out, w and h over AXI-Lite.
constexpr int top_max_w = 128;
constexpr int top_max_h = 128;
// Without an HLS tool the streams must hold a whole frame (see stream.h).
typedef stream<pixel_class, top_max_w * top_max_h> top_in_stream;
typedef stream<vec16, top_max_w * top_max_h> top_out_stream;
void vedm_top(top_in_stream& in, top_out_stream& out, int w, int h);

}  // namespace topogrid_hls

#endif
