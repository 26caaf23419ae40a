# Which variant levels of the hot loops this build holds (docs/design.md, "How the core is
# organised"). Each level is a set of source files, one per step, compiled with their own flags;
# the plain specification of every step is always built. Sets TOPOGRID_VARIANT_<LEVEL> (ON/OFF)
# and topogrid_variant_definitions, the compile definitions that tell the dispatch tables.
include(CheckCXXSourceCompiles)

option(TOPOGRID_SIMD "The SIMD variants the target has: SSE2 and AVX2 on x86-64, DSP on Cortex-M4/M7" ON)
option(TOPOGRID_PORTABLE "The portable fast variants (plain C++ that runs ahead of the serial chains): faster on large grids, more code (docs/footprint.md)" ON)

# A compile-only probe of the target's predefined macros (the cross compilers cannot link a
# program without a board).
function(topogrid_target_defines result condition)
  set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
  check_cxx_source_compiles("#if !(${condition})\n#error no\n#endif\nint topogrid_probe;" ${result})
endfunction()
topogrid_target_defines(TOPOGRID_TARGET_X86_64 "defined(__x86_64__) && defined(__SSE2__) && defined(__GNUC__)")
# SSE2 alone: also WebAssembly built with -msimd128 -msse2 (toolchains/wasm.cmake), whose
# compiler maps the SSE2 intrinsics onto WebAssembly's 128-bit SIMD.
topogrid_target_defines(TOPOGRID_TARGET_SSE2 "defined(__SSE2__) && defined(__GNUC__)")
topogrid_target_defines(TOPOGRID_TARGET_ARM_DSP
  "defined(__ARM_FEATURE_SIMD32) && defined(__ARM_FEATURE_UNALIGNED) && !defined(__ARM_BIG_ENDIAN)")

set(TOPOGRID_VARIANT_PORTABLE ${TOPOGRID_PORTABLE})
set(TOPOGRID_VARIANT_ARM_DSP OFF)
set(TOPOGRID_VARIANT_SSE2 OFF)
set(TOPOGRID_VARIANT_AVX2 OFF)
if(TOPOGRID_SIMD AND TOPOGRID_TARGET_ARM_DSP)
  set(TOPOGRID_VARIANT_ARM_DSP ON)
endif()
if(TOPOGRID_SIMD AND TOPOGRID_TARGET_SSE2)
  set(TOPOGRID_VARIANT_SSE2 ON)
endif()
if(TOPOGRID_SIMD AND TOPOGRID_TARGET_X86_64)
  set(TOPOGRID_VARIANT_AVX2 ON)
endif()
# The flags of the AVX2 files: exactly what simd_available(avx2) checks at run time.
set(TOPOGRID_AVX2_FLAGS -mavx2)

# <out> = <prefix><NAME>=1 or =0 for each NAME, as the variable <prefix><NAME> is on or off (the
# definitions of the variant levels here and of the graph's features, topogrid_graph_features.cmake).
function(topogrid_switch_definitions out prefix)
  set(definitions)
  foreach(name ${ARGN})
    if(${prefix}${name})
      list(APPEND definitions ${prefix}${name}=1)
    else()
      list(APPEND definitions ${prefix}${name}=0)
    endif()
  endforeach()
  set(${out} ${definitions} PARENT_SCOPE)
endfunction()
topogrid_switch_definitions(topogrid_variant_definitions TOPOGRID_VARIANT_ PORTABLE ARM_DSP SSE2 AVX2)
message(STATUS "topogrid variants: plain portable=${TOPOGRID_VARIANT_PORTABLE} arm_dsp=${TOPOGRID_VARIANT_ARM_DSP} sse2=${TOPOGRID_VARIANT_SSE2} avx2=${TOPOGRID_VARIANT_AVX2}")
