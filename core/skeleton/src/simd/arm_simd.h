#ifndef TOPOGRID_ARM_SIMD_H
#define TOPOGRID_ARM_SIMD_H
// Whether the Cortex-M4/M7 DSP instructions (SADD16, SSUB16, SMUAD on a cell's (dx, dy) read as
// one 32-bit word, dx in the low half) serve the int16 loops: they need the SIMD32 extension,
// unaligned word loads (cells are 6 bytes) and little-endian order. -DTOPOGRID_USE_ARM_SIMD32=0
// selects the plain path everywhere; both give the same results.
#if !defined(TOPOGRID_USE_ARM_SIMD32)
#if defined(__ARM_FEATURE_SIMD32) && defined(__ARM_FEATURE_UNALIGNED) && !defined(__ARM_BIG_ENDIAN)
#define TOPOGRID_USE_ARM_SIMD32 1
#else
#define TOPOGRID_USE_ARM_SIMD32 0
#endif
#endif
#if TOPOGRID_USE_ARM_SIMD32
#include <arm_acle.h>
#endif

#endif
