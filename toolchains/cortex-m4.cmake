# Cortex-M4F (ARMv7E-M with DSP extension and single-precision FPU); hard-float ABI unless
# TOPOGRID_FLOAT_ABI=soft (see arm-none-eabi.cmake).
set(TOPOGRID_TARGET cortex-m4)
set(TOPOGRID_CPU -mcpu=cortex-m4)
set(TOPOGRID_FPU -mfpu=fpv4-sp-d16)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
