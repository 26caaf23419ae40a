#ifndef TOPOGRID_EDGE_VARIANTS_H
#define TOPOGRID_EDGE_VARIANTS_H
// The variants of step 5, one file each, all with one signature: test every pixel of the zone
// box, set or clear its flag::edge, and return the edges found. edge.cpp checks the arguments
// and picks one from its table (topogrid/detail/variants.h); each variant gives the edges of
// the specification (edge_plain.cpp) bit for bit (tests/variants).
#include "topogrid/edge_rule.h"
#include "topogrid/workspace.h"

namespace topogrid {
namespace edge {

template <typename T>
using rows_fn = uint32_t (*)(workspace<T>& ws, const edge_limits& lim);

// The specification: each pixel by the rule, its neighbours looked up with the box checked.
template <typename T>
uint32_t rows_plain(workspace<T>& ws, const edge_limits& lim);
// The pixels of `part`, a rectangle inside the zone box, by the specification: what the other
// variants leave (the box's last column and last row; the whole box with the Extended GVG).
// A pixel's result depends on vectors only, never on another pixel's flags, so the order does
// not matter.
template <typename T>
uint32_t part_plain(workspace<T>& ws, const zone_box& part, const edge_limits& lim);

// Plain C++ arranged for speed: the interior of a row without bounds checks, with the jumps of
// most pixels ruled out in registers.
template <typename T>
uint32_t rows_portable(workspace<T>& ws, const edge_limits& lim);
// The portable loop on Cortex-M4/M7 DSP instructions (int16 and int8).
template <typename T>
uint32_t rows_arm_dsp(workspace<T>& ws, const edge_limits& lim);
// x86-64, int16 mode only: four pixels at a time (SSE2), eight (AVX2).
uint32_t rows_sse2(workspace<int16_t>& ws, const edge_limits& lim);
uint32_t rows_avx2(workspace<int16_t>& ws, const edge_limits& lim);

}  // namespace edge
}  // namespace topogrid

#endif
