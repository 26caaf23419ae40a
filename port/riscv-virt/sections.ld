/* Sections of the RISC-V images: everything in the one RAM region that memory.ld (found
 * through -L) names, loaded in place by QEMU's -kernel. The same guarantees as the Cortex-M
 * script:
 *  - no heap: no heap section, no `end` symbol, no C library linked, so malloc, free, _sbrk
 *    or operator new are undefined references and the link fails;
 *  - a RAM budget: --defsym=__ram_budget=N fails the link when data + bss + stack exceed N. */
INCLUDE memory.ld
ENTRY(_start)

__stack_size = DEFINED(__stack_size) ? __stack_size : 0x2000;

SECTIONS {
  .text : { KEEP(*(.text.start)) *(.text*) . = ALIGN(4); } > RAM
  .rodata : { *(.rodata*) *(.srodata*) . = ALIGN(4); } > RAM
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    __init_array_end = .;
  } > RAM
  .data : {
    __data_start = .;
    *(.data*)
    __global_pointer$ = . + 0x800;
    *(.sdata*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM
  .bss (NOLOAD) : { __bss_start = .; *(.sbss*) *(.bss*) *(COMMON) . = ALIGN(4); __bss_end = .; } > RAM
  .stack (NOLOAD) : { . = ALIGN(16); __stack_start = .; . += __stack_size; __stack_end = .; } > RAM
  __ram_used = (__stack_end - __data_start);
}

ASSERT(DEFINED(__ram_budget) ? (__ram_used <= __ram_budget) : 1,
       "RAM budget exceeded: data + bss + stack is larger than __ram_budget")
