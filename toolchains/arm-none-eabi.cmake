# Shared part of the arm-none-eabi toolchain files. The including file sets TOPOGRID_TARGET,
# TOPOGRID_CPU (the -mcpu flag) and, for a core with an FPU, TOPOGRID_FPU (the -mfpu flag).
# A core with an FPU has both float ABIs: TOPOGRID_FLOAT_ABI=hard (the default: float
# arguments in FPU registers) or soft (no FPU instruction, float arguments in core registers;
# link-compatible with softfp), e.g. `cmake -DTOPOGRID_FLOAT_ABI=soft`. topogrid's own build
# makes the libraries for both ABIs (docs/integration.md, "Float ABI").
set(TOPOGRID_TRIPLE arm-none-eabi)
set(TOPOGRID_PROCESSOR arm)
set(TOPOGRID_CPU_FLAGS_soft "${TOPOGRID_CPU} -mthumb -mfloat-abi=soft")
if(TOPOGRID_FPU)
  set(TOPOGRID_FLOAT_ABIS hard soft)
  set(TOPOGRID_CPU_FLAGS_hard "${TOPOGRID_CPU} -mthumb ${TOPOGRID_FPU} -mfloat-abi=hard")
else()
  set(TOPOGRID_FLOAT_ABIS soft)
endif()
if(NOT TOPOGRID_FLOAT_ABI)
  list(GET TOPOGRID_FLOAT_ABIS 0 TOPOGRID_FLOAT_ABI)
endif()
if(NOT TOPOGRID_FLOAT_ABI IN_LIST TOPOGRID_FLOAT_ABIS)
  message(FATAL_ERROR "TOPOGRID_FLOAT_ABI=${TOPOGRID_FLOAT_ABI}: ${TOPOGRID_TARGET} has ${TOPOGRID_FLOAT_ABIS}")
endif()
set(TOPOGRID_CPU_FLAGS "${TOPOGRID_CPU_FLAGS_${TOPOGRID_FLOAT_ABI}}")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES TOPOGRID_FLOAT_ABI)
include(${CMAKE_CURRENT_LIST_DIR}/bare-metal.cmake)
