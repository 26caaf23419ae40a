# topogrid::core — steps 1-5. Freestanding: only <stdint.h> and <stddef.h>, no heap, no float.
add_library(topogrid_core STATIC
  src/status.cpp
  src/dispatch/simd_level.cpp
  src/workspace.cpp
  src/filter.cpp
  src/wavefront/wavefront.cpp
  src/wavefront/wavefront_plain.cpp
  src/vedm/vedm.cpp
  src/vedm/vedm_plain.cpp
  src/edge/edge.cpp
  src/edge/edge_plain.cpp
  src/skeleton.cpp)
add_library(topogrid::core ALIAS topogrid_core)
target_include_directories(topogrid_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# Headers shared inside this tree but not installed (internal/topogrid): the stages' write access
# to a workspace and the vEDM's per-pixel update, which the C API, the HLS kernel and the tests
# use too. Linking topogrid::core_internal gives their include path.
add_library(topogrid_core_internal INTERFACE)
add_library(topogrid::core_internal ALIAS topogrid_core_internal)
target_include_directories(topogrid_core_internal INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)
# src/ too: the variant files in src/<step>/ include the lane helpers as "simd/..."
target_include_directories(topogrid_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(topogrid_core PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS>)
if(CMAKE_CROSSCOMPILING)
  target_compile_options(topogrid_core PRIVATE -ffreestanding)
endif()
target_compile_definitions(topogrid_core PRIVATE ${topogrid_variant_definitions})
# The variant files of each level this build holds (cmake/topogrid_variants.cmake), one per step.
if(TOPOGRID_VARIANT_PORTABLE)
  target_sources(topogrid_core PRIVATE src/vedm/vedm_portable.cpp)
endif()
if(TOPOGRID_VARIANT_PORTABLE AND NOT TOPOGRID_VARIANT_ARM_DSP)  # the DSP one serves both modes
  target_sources(topogrid_core PRIVATE src/edge/edge_portable.cpp)
endif()
if(TOPOGRID_VARIANT_ARM_DSP)
  target_sources(topogrid_core PRIVATE src/vedm/vedm_arm_dsp.cpp src/edge/edge_arm_dsp.cpp)
endif()
if(TOPOGRID_VARIANT_SSE2)
  target_sources(topogrid_core PRIVATE src/wavefront/wavefront_sse2.cpp src/vedm/vedm_sse2.cpp src/edge/edge_sse2.cpp)
endif()
if(TOPOGRID_VARIANT_AVX2)
  set(topogrid_avx2_sources src/vedm/vedm_avx2.cpp src/edge/edge_avx2.cpp)
  target_sources(topogrid_core PRIVATE ${topogrid_avx2_sources})
  set_source_files_properties(${topogrid_avx2_sources} PROPERTIES COMPILE_OPTIONS "${TOPOGRID_AVX2_FLAGS}")
endif()
set_target_properties(topogrid_core PROPERTIES OUTPUT_NAME topogrid_core)
