# Cortex-M0+ (ARMv6-M): no FPU, no divide instruction.
set(TOPOGRID_CPU_FLAGS "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
set(TOPOGRID_TARGET cortex-m0plus)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
