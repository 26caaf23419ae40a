/* Sections of the Cortex-M images. The board's memory.ld (found through -L) names the
 * FLASH and RAM regions. Two link-time guarantees live here:
 *  - no heap: no heap section and no `end` symbol, and no C library is linked, so malloc,
 *    free, _sbrk or operator new are undefined references and the link fails;
 *  - a RAM budget: linking with --defsym=__ram_budget=N fails when data + bss + stack
 *    exceed N bytes (the int8 128x128 image is linked with 64 KiB). */
INCLUDE memory.ld
ENTRY(Reset_Handler)

__stack_size = DEFINED(__stack_size) ? __stack_size : 0x2000;

SECTIONS {
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : { *(.text*) . = ALIGN(4); } > FLASH
  .rodata : { *(.rodata*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  .data : { __data_start = .; *(.data*) . = ALIGN(4); __data_end = .; } > RAM AT > FLASH
  __data_load = LOADADDR(.data);
  .bss (NOLOAD) : { __bss_start = .; *(.bss*) *(COMMON) . = ALIGN(4); __bss_end = .; } > RAM
  .stack (NOLOAD) : { . = ALIGN(8); __stack_start = .; . += __stack_size; __stack_end = .; } > RAM
  __ram_used = __stack_end - ORIGIN(RAM);
}

ASSERT(DEFINED(__ram_budget) ? (__ram_used <= __ram_budget) : 1,
       "RAM budget exceeded: data + bss + stack is larger than __ram_budget")
