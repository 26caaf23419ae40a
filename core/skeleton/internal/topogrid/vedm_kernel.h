#ifndef TOPOGRID_VEDM_KERNEL_H
#define TOPOGRID_VEDM_KERNEL_H
// The per-pixel update of Danielsson's vector distance map, shared by the core's raster loops
// and by the HLS kernel in hls/, so that both give the same vectors bit for bit.
//
// A candidate from a neighbour n at offset o from the pixel is V(n) + o (the vector from the
// pixel to n's seed). It replaces the current vector only when its squared norm is strictly
// smaller: ties keep the earlier candidate, which fixes the result by the scan order alone.
#include <stdint.h>

// The update is a handful of instructions called for every candidate of every pixel; -Os on the
// Cortex-M keeps it out of line otherwise, and the call and spills then cost more than it.
// Its opposite keeps a rarely taken path out of a hot loop, so the loop keeps its registers.
#if defined(__GNUC__)
#define TOPOGRID_ALWAYS_INLINE inline __attribute__((always_inline))
#define TOPOGRID_NOINLINE __attribute__((noinline))
#else
#define TOPOGRID_ALWAYS_INLINE inline
#define TOPOGRID_NOINLINE
#endif

namespace topogrid {

// Squared norm. |x|, |y| <= 32768 in every use, so the sum fits in uint32.
TOPOGRID_ALWAYS_INLINE uint32_t norm2(int32_t x, int32_t y) {
  return static_cast<uint32_t>(x * x) + static_cast<uint32_t>(y * y);
}

// The best vector found so far for one pixel, in int32 (the storage type is narrower).
struct best_vector {
  int32_t x;
  int32_t y;
  uint32_t n2;  // its squared norm; UINT32_MAX while there is none
};

TOPOGRID_ALWAYS_INLINE void relax(best_vector& best, int32_t nx, int32_t ny, int32_t ox, int32_t oy) {
  const int32_t cx = nx + ox;
  const int32_t cy = ny + oy;
  const uint32_t cn = norm2(cx, cy);
  // Selects rather than a branch: the outcome is data dependent and mispredicts often.
  const bool better = cn < best.n2;
  best.x = better ? cx : best.x;
  best.y = better ? cy : best.y;
  best.n2 = better ? cn : best.n2;
}

// The same update for the neighbour along the row being swept (offset (ox, 0), ox = +-1),
// whose vector and squared norm are at hand: |(x + ox, y)|^2 = |(x, y)|^2 + 2 ox x + 1.
// Equal to relax(best, prev.x, prev.y, ox, 0), with no multiplication on the serial chain.
TOPOGRID_ALWAYS_INLINE void relax_along_row(best_vector& best, const best_vector& prev, int32_t ox) {
  const uint32_t cn = prev.n2 + 1u + static_cast<uint32_t>(2 * ox * prev.x);  // exact modulo 2^32
  const bool better = cn < best.n2;
  best.x = better ? prev.x + ox : best.x;
  best.y = better ? prev.y : best.y;
  best.n2 = better ? cn : best.n2;
}

}  // namespace topogrid

#endif
