# Shared part of the arm-none-eabi toolchain files. The including file sets TOPOGRID_CPU_FLAGS.
set(TOPOGRID_TRIPLE arm-none-eabi)
set(TOPOGRID_PROCESSOR arm)
include(${CMAKE_CURRENT_LIST_DIR}/bare-metal.cmake)
