# Cortex-M0+ (ARMv6-M): no FPU, no divide instruction.
set(TOPOGRID_TARGET cortex-m0plus)
set(TOPOGRID_CPU -mcpu=cortex-m0plus)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
