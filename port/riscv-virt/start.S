/* Reset code for the QEMU RISC-V virt machine, run with -bios none: the ELF entry is jumped
 * to directly, in machine mode, with a0 = hart id. Sets the stack and the global pointer,
 * copies .data (a no-op here: it is loaded in place), zeroes .bss, then runs C++. */
  .section .text.start, "ax"
  .globl _start
_start:
  .option push
  .option norelax
  la gp, __global_pointer$
  .option pop
  la sp, __stack_end
  la t0, __bss_start
  la t1, __bss_end
1:
  bgeu t0, t1, 2f
  sw zero, 0(t0)
  addi t0, t0, 4
  j 1b
2:
  call riscv_virt_start
3:
  j 3b
