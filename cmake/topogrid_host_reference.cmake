# The library's sources and flags for the host references that tests/target and examples/ build
# with the host compiler, outside the library's CMake targets: every step's plain specification
# and no variant file (as a build with TOPOGRID_SIMD and TOPOGRID_PORTABLE off), the core's
# private include paths (internal/, src/) and its variant definitions, all 0. So each board's
# run, whatever variants its build holds (the Cortex-M4's DSP ones, the portable ones), is
# compared with the specifications.
set(topogrid_variant_file_regex "_(portable|arm_dsp|sse2|avx2)\\.cpp$")
file(GLOB_RECURSE topogrid_reference_core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/skeleton/src/*.cpp)
list(FILTER topogrid_reference_core_sources EXCLUDE REGEX "${topogrid_variant_file_regex}")
file(GLOB_RECURSE topogrid_reference_graph_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/graph/src/*.cpp)
list(FILTER topogrid_reference_graph_sources EXCLUDE REGEX "${topogrid_variant_file_regex}")
set(topogrid_reference_core_flags
    -I${PROJECT_SOURCE_DIR}/core/skeleton/internal -I${PROJECT_SOURCE_DIR}/core/skeleton/src
    -DTOPOGRID_VARIANT_PORTABLE=0 -DTOPOGRID_VARIANT_ARM_DSP=0 -DTOPOGRID_VARIANT_SSE2=0 -DTOPOGRID_VARIANT_AVX2=0)
