#ifndef TOPOGRID_VEDM_KERNEL_H
#define TOPOGRID_VEDM_KERNEL_H
// The per-pixel update of Danielsson's vector distance map, shared by the core's raster loops
// and by the HLS kernel in hls/, so that both give the same vectors bit for bit.
//
// A candidate from a neighbour n at offset o from the pixel is V(n) + o (the vector from the
// pixel to n's seed). It replaces the current vector only when its squared norm is strictly
// smaller: ties keep the earlier candidate, which fixes the result by the scan order alone.
#include <stdint.h>

namespace topogrid {

// Squared norm. |x|, |y| <= 32768 in every use, so the sum fits in uint32.
inline uint32_t norm2(int32_t x, int32_t y) {
  return static_cast<uint32_t>(x * x) + static_cast<uint32_t>(y * y);
}

// The best vector found so far for one pixel, in int32 (the storage type is narrower).
struct best_vector {
  int32_t x;
  int32_t y;
  uint32_t n2;  // its squared norm; UINT32_MAX while there is none
};

inline void relax(best_vector& best, int32_t nx, int32_t ny, int32_t ox, int32_t oy) {
  const int32_t cx = nx + ox;
  const int32_t cy = ny + oy;
  const uint32_t cn = norm2(cx, cy);
  if (cn < best.n2) {
    best.x = cx;
    best.y = cy;
    best.n2 = cn;
  }
}

}  // namespace topogrid

#endif
