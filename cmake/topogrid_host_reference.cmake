# The core's sources and flags for the host references that tests/target and examples/ build
# with the host compiler, outside the core's CMake target: every step's plain specification and
# no variant file (as a build with TOPOGRID_SIMD and TOPOGRID_PORTABLE off), the core's private
# include paths (internal/, src/) and its variant definitions, all 0.
file(GLOB_RECURSE topogrid_reference_core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/skeleton/src/*.cpp)
list(FILTER topogrid_reference_core_sources EXCLUDE REGEX "_(portable|arm_dsp|sse2|avx2)\\.cpp$")
set(topogrid_reference_core_flags
    -I${PROJECT_SOURCE_DIR}/core/skeleton/internal -I${PROJECT_SOURCE_DIR}/core/skeleton/src
    -DTOPOGRID_VARIANT_PORTABLE=0 -DTOPOGRID_VARIANT_ARM_DSP=0 -DTOPOGRID_VARIANT_SSE2=0 -DTOPOGRID_VARIANT_AVX2=0)
