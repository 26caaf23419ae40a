# Cortex-M4F (ARMv7E-M with DSP extension and single-precision FPU).
set(TOPOGRID_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(TOPOGRID_TARGET cortex-m4)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
