#ifndef TOPOGRID_ARM_SIMD_H
#define TOPOGRID_ARM_SIMD_H
// The Cortex-M4/M7 DSP instructions (SADD16, SSUB16, SMUAD on a cell's (dx, dy) read as one
// 32-bit word, dx in the low half), for the DSP variant files. They need the SIMD32 extension,
// unaligned word loads (cells are 6 bytes) and little-endian order: cmake/topogrid_variants.cmake
// builds those files only for a target that has all three (TOPOGRID_VARIANT_ARM_DSP).
#include <arm_acle.h>

#endif
