# RV32IMAC through Debian's riscv64-unknown-elf toolchain, which ships no C++ standard headers:
# code built for it includes only the compiler's freestanding C headers.
set(TOPOGRID_TARGET rv32)
set(TOPOGRID_TRIPLE riscv64-unknown-elf)
set(TOPOGRID_PROCESSOR riscv32)
set(TOPOGRID_CPU_FLAGS "-march=rv32imac -mabi=ilp32 -mcmodel=medany")
set(TOPOGRID_EXTRA_FLAGS "-ffreestanding")
# binutils 2.40 warns about the single RWX RAM segment of the virt machine's linker script.
set(TOPOGRID_EXTRA_LINK_FLAGS "-Wl,--no-warn-rwx-segments")
include(${CMAKE_CURRENT_LIST_DIR}/bare-metal.cmake)
