# The port API (include/topogrid/port.h) as the static library topogrid_port (topogrid::port
# once installed), for where the build runs:
#  - a host build: stdio/, the port over the C standard library (console = stdout);
#  - a cross build: the board of the toolchain's TOPOGRID_TARGET, one per QEMU machine model:
#    startup (vector table, reset code), console, exit, counters, and what the link needs as
#    usage requirements (linker script, memory regions, the entry symbol, no C library), so
#    that linking topogrid::port is all a firmware project does. Also the function
#    topogrid_add_firmware() that links an image for the board, and TOPOGRID_QEMU_COMMAND,
#    the command line that runs an image (append the ELF path).
# Installed (TOPOGRID_INSTALL): the archive, port.h, and for a board its sources and linker
# scripts under share/topogrid/port/, the files a vendor IDE project copies
# (docs/integration.md, "Your own board").
include(GNUInstallDirs)
set(port_include $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set(port_share share/topogrid/port)

if(NOT CMAKE_CROSSCOMPILING)
  add_library(topogrid_port STATIC stdio/port_stdio.cpp)
  add_library(topogrid::port ALIAS topogrid_port)
  target_include_directories(topogrid_port PUBLIC ${port_include})
  target_compile_options(topogrid_port PRIVATE -Wall -Wextra -Wconversion -Wshadow -Werror)
  if(TOPOGRID_INSTALL)
    install(FILES include/topogrid/port.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/topogrid)
  endif()
  return()
endif()

if(TOPOGRID_TARGET STREQUAL "cortex-m0plus")
  set(board mps2-an385)  # a Cortex-M3 model; it runs ARMv6-M code as it is
elseif(TOPOGRID_TARGET STREQUAL "cortex-m4")
  set(board mps2-an386)
elseif(TOPOGRID_TARGET STREQUAL "cortex-m7")
  set(board mps2-an500)
elseif(TOPOGRID_TARGET STREQUAL "rv32")
  set(board riscv-virt)
elseif(topogrid_is_top)
  message(FATAL_ERROR "port/: no board for TOPOGRID_TARGET='${TOPOGRID_TARGET}'")
else()
  # Built inside a firmware project with a toolchain file of its own: that project brings
  # its own startup and console (docs/integration.md, "Your own board").
  message(STATUS "topogrid: no board port for this toolchain (TOPOGRID_TARGET='${TOPOGRID_TARGET}')")
  return()
endif()

# -icount makes virtual time advance 2^7 ns per guest instruction: runs are repeatable and the
# tick counters count instructions (docs/design.md, "Measuring under QEMU").
set(icount -icount shift=7,align=off,sleep=off)
if(board STREQUAL "riscv-virt")
  set(sources riscv-virt/start.S riscv-virt/port_riscv_virt.cpp)
  set(sections riscv-virt/sections.ld)
  set(entry _start)
  set(qemu qemu-system-riscv32 -M virt -nographic -monitor none -serial stdio -bios none ${icount} -kernel)
  enable_language(ASM)
else()
  set(sources cortex-m/startup.cpp cortex-m/port_cortex_m.cpp)
  set(sections cortex-m/sections.ld)
  set(entry Reset_Handler)
  set(qemu qemu-system-arm -M ${board} -nographic -monitor none -serial none
      -semihosting-config enable=on,target=native ${icount} -kernel)
endif()
set(memory ${board}/memory.ld)
list(APPEND sources common/port_common.cpp common/mem.c)

add_library(topogrid_port STATIC ${sources})
add_library(topogrid::port ALIAS topogrid_port)
target_include_directories(topogrid_port PUBLIC ${port_include})
# -fno-tree-loop-distribute-patterns: the loops of mem.c (and of the reset code, which runs
# before .data and .bss are set up) must not become calls to memcpy/memset.
target_compile_options(topogrid_port PRIVATE
  $<$<COMPILE_LANGUAGE:C,CXX>:-ffreestanding -fno-tree-loop-distribute-patterns -Wall -Wextra -Wconversion -Wshadow -Werror>)
# What the link of an image needs, in the build tree and in an installed prefix alike:
#  - the linker script, and the folder of memory.ld it includes (a project's own -L, given
#    before these, wins: that is how a board of one's own replaces the regions);
#  - the entry symbol and memcpy as undefined symbols, so the archive's reset code, vector
#    table and mem.c are pulled in wherever the archive stands on the line (the core, linked
#    after it, calls the memory functions; those it does not call go with --gc-sections);
#  - no C library (malloc is then an undefined reference: the no-heap proof) and no crt0.
target_link_options(topogrid_port INTERFACE
  "$<BUILD_INTERFACE:-T${CMAKE_CURRENT_SOURCE_DIR}/${sections}>"
  "$<BUILD_INTERFACE:-L${CMAKE_CURRENT_SOURCE_DIR}/${board}>"
  "$<INSTALL_INTERFACE:-T$<INSTALL_PREFIX>/${port_share}/${sections}>"
  "$<INSTALL_INTERFACE:-L$<INSTALL_PREFIX>/${port_share}/${board}>"
  "LINKER:-u,${entry},-u,memcpy"
  -nostdlib -nostartfiles "LINKER:--gc-sections")
target_link_libraries(topogrid_port INTERFACE gcc)

set(TOPOGRID_BOARD ${board} CACHE INTERNAL "QEMU machine model the images are built for")
set(TOPOGRID_QEMU_COMMAND ${qemu} CACHE INTERNAL "runs a firmware image: append the ELF")
set(TOPOGRID_PORT_LINK_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/${sections} CACHE INTERNAL "")
set(TOPOGRID_PORT_ENTRY ${entry} CACHE INTERNAL "entry symbol of the board's reset code")
set(TOPOGRID_PORT_SHARE ${port_share} CACHE INTERNAL "")
set(TOPOGRID_PORT_SECTIONS ${sections} CACHE INTERNAL "")

if(TOPOGRID_INSTALL)
  install(FILES include/topogrid/port.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/topogrid)
  # The same folders as here, so that the sources' relative includes hold after a copy.
  foreach(file ${sources} ${sections} ${memory} common/stack_paint.h)
    get_filename_component(dir ${file} DIRECTORY)
    install(FILES ${file} DESTINATION ${port_share}/${dir})
  endforeach()
  # The toolchain file of this target, so that a consumer needs nothing from the source tree:
  #   cmake --toolchain <prefix>/share/topogrid/toolchains/${TOPOGRID_TARGET}.cmake
  set(toolchains ${PROJECT_SOURCE_DIR}/toolchains)
  set(toolchain_files ${toolchains}/${TOPOGRID_TARGET}.cmake ${toolchains}/bare-metal.cmake)
  if(TOPOGRID_TRIPLE STREQUAL "arm-none-eabi")
    list(APPEND toolchain_files ${toolchains}/arm-none-eabi.cmake)
  endif()
  install(FILES ${toolchain_files} DESTINATION share/topogrid/toolchains)
endif()

# topogrid_add_firmware(<name> SOURCES <files...> [LIBRARIES <targets...>]
#                       [RAM_BUDGET <bytes>] [STACK_SIZE <bytes>])
# Links <name>.elf for the board with its own map file, the way an installed prefix's
# consumer does: through topogrid_port's usage requirements. RAM_BUDGET makes the link fail
# when data + bss + stack exceed it.
function(topogrid_add_firmware name)
  cmake_parse_arguments(fw "" "RAM_BUDGET;STACK_SIZE" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${fw_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_link_libraries(${name} PRIVATE topogrid_port ${fw_LIBRARIES})
  target_link_options(${name} PRIVATE "LINKER:-Map=$<TARGET_FILE_DIR:${name}>/${name}.map")
  if(fw_RAM_BUDGET)
    target_link_options(${name} PRIVATE "LINKER:--defsym=__ram_budget=${fw_RAM_BUDGET}")
  endif()
  if(fw_STACK_SIZE)
    target_link_options(${name} PRIVATE "LINKER:--defsym=__stack_size=${fw_STACK_SIZE}")
  endif()
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${TOPOGRID_PORT_LINK_SCRIPT})
endfunction()
