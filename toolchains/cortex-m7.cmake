# Cortex-M7 with double-precision FPU; hard-float ABI unless TOPOGRID_FLOAT_ABI=soft (see
# arm-none-eabi.cmake).
set(TOPOGRID_TARGET cortex-m7)
set(TOPOGRID_CPU -mcpu=cortex-m7)
set(TOPOGRID_FPU -mfpu=fpv5-d16)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
