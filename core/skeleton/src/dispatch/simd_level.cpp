// The one place that asks the CPU what it runs (docs/design.md, "How the core is organised").
#include "topogrid/simd.h"

namespace topogrid {

bool simd_available(simd_level level) {
  switch (level) {
    case simd_level::automatic:
    case simd_level::plain:
      return true;
    case simd_level::portable:
      return TOPOGRID_VARIANT_PORTABLE != 0;
    case simd_level::arm_dsp:
      return TOPOGRID_VARIANT_ARM_DSP != 0;  // a property of the core the build is for
    case simd_level::sse2:
      return TOPOGRID_VARIANT_SSE2 != 0;  // the x86-64 baseline
    case simd_level::avx2:
#if TOPOGRID_VARIANT_AVX2
      // The AVX2 files are compiled with -mavx2 and nothing more (cmake/topogrid_variants.cmake).
      // libgcc's check includes the OS saving the YMM registers. __builtin_cpu_init first: a
      // caller's static constructor may run before libgcc's own.
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2");
#else
      return false;
#endif
  }
  return false;
}

simd_level simd_resolve(simd_level requested) {
  if (requested != simd_level::automatic) {
    return simd_available(requested) ? requested : simd_level::automatic;
  }
  for (uint8_t level = simd_level_count - 1; level > static_cast<uint8_t>(simd_level::plain); --level) {
    if (simd_available(static_cast<simd_level>(level))) return static_cast<simd_level>(level);
  }
  return simd_level::plain;
}

const char* simd_level_name(simd_level level) {
  switch (level) {
    case simd_level::automatic:
      return "auto";
    case simd_level::plain:
      return "plain";
    case simd_level::portable:
      return "portable";
    case simd_level::arm_dsp:
      return "arm_dsp";
    case simd_level::sse2:
      return "sse2";
    case simd_level::avx2:
      return "avx2";
  }
  return "unknown";
}

}  // namespace topogrid
