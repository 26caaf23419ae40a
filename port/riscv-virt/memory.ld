/* The QEMU RISC-V virt machine: one RAM region at 0x80000000 (128 MiB by default) that holds
 * the image as loaded by -kernel.
 * Your own board: copy this file into your project, set ORIGIN and LENGTH to your chip's RAM
 * and put its folder first on the link line (-L): sections.ld includes the first memory.ld
 * the linker finds (docs/integration.md, "Your own board"). */
MEMORY {
  RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 128M
}
