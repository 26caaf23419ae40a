# Bare-metal ports, one per QEMU machine model, chosen by the toolchain's TOPOGRID_TARGET.
# Gives the OBJECT library topogrid_port (startup, console, exit, counters) and the function
# topogrid_add_firmware() that links an image for the board, plus TOPOGRID_QEMU_COMMAND,
# the command line that runs an image (append the ELF path).
if(TOPOGRID_TARGET STREQUAL "cortex-m0plus")
  set(board mps2-an385)  # a Cortex-M3 model; it runs ARMv6-M code as it is
elseif(TOPOGRID_TARGET STREQUAL "cortex-m4")
  set(board mps2-an386)
elseif(TOPOGRID_TARGET STREQUAL "cortex-m7")
  set(board mps2-an500)
elseif(TOPOGRID_TARGET STREQUAL "rv32")
  set(board riscv-virt)
else()
  message(FATAL_ERROR "port/: no board for TOPOGRID_TARGET='${TOPOGRID_TARGET}'")
endif()

# -icount makes virtual time advance 2^7 ns per guest instruction: runs are repeatable and the
# tick counters count instructions (docs/design.md, "Measuring under QEMU").
set(icount -icount shift=7,align=off,sleep=off)
if(board STREQUAL "riscv-virt")
  set(sources riscv-virt/start.S riscv-virt/port_riscv_virt.cpp)
  set(link_script ${CMAKE_CURRENT_SOURCE_DIR}/riscv-virt/link.ld)
  set(link_dirs)
  set(qemu qemu-system-riscv32 -M virt -nographic -monitor none -serial stdio -bios none ${icount} -kernel)
  enable_language(ASM)
else()
  set(sources cortex-m/startup.cpp cortex-m/port_cortex_m.cpp)
  set(link_script ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m/sections.ld)
  set(link_dirs ${CMAKE_CURRENT_SOURCE_DIR}/${board})
  set(qemu qemu-system-arm -M ${board} -nographic -monitor none -serial none
      -semihosting-config enable=on,target=native ${icount} -kernel)
endif()

add_library(topogrid_port OBJECT ${sources} common/port_common.cpp common/mem.c)
target_include_directories(topogrid_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(topogrid_port PRIVATE
  $<$<COMPILE_LANGUAGE:C,CXX>:-ffreestanding -Wall -Wextra -Wconversion -Wshadow -Werror>)
# mem.c must not have its loops turned into calls to memcpy/memset, i.e. to itself.
set_source_files_properties(common/mem.c PROPERTIES COMPILE_OPTIONS "-fno-tree-loop-distribute-patterns")

set(TOPOGRID_BOARD ${board} CACHE INTERNAL "QEMU machine model the images are built for")
set(TOPOGRID_QEMU_COMMAND ${qemu} CACHE INTERNAL "runs a firmware image: append the ELF")
set(TOPOGRID_PORT_LINK_SCRIPT ${link_script} CACHE INTERNAL "")
set(TOPOGRID_PORT_LINK_DIRS "${link_dirs}" CACHE INTERNAL "")

# topogrid_add_firmware(<name> SOURCES <files...> [LIBRARIES <targets...>]
#                       [RAM_BUDGET <bytes>] [STACK_SIZE <bytes>])
# Links <name>.elf for the board with its own map file. RAM_BUDGET makes the link fail when
# data + bss + stack exceed it. Linking no C library (only libgcc, for the division helpers
# of ARMv6-M) is what makes any heap use a link error.
function(topogrid_add_firmware name)
  cmake_parse_arguments(fw "" "RAM_BUDGET;STACK_SIZE" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${fw_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_link_libraries(${name} PRIVATE topogrid_port ${fw_LIBRARIES} gcc)
  foreach(dir ${TOPOGRID_PORT_LINK_DIRS})
    target_link_options(${name} PRIVATE -L${dir})
  endforeach()
  target_link_options(${name} PRIVATE -T${TOPOGRID_PORT_LINK_SCRIPT}
    -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  if(fw_RAM_BUDGET)
    target_link_options(${name} PRIVATE -Wl,--defsym=__ram_budget=${fw_RAM_BUDGET})
  endif()
  if(fw_STACK_SIZE)
    target_link_options(${name} PRIVATE -Wl,--defsym=__stack_size=${fw_STACK_SIZE})
  endif()
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${TOPOGRID_PORT_LINK_SCRIPT})
endfunction()
