/* mps2-an500 as QEMU 7.2 models it: ZBT SSRAM1 (4 MiB at 0, holds the image and plays the part
 * of flash) and ZBT SSRAM2&3 (4 MiB at 0x20000000). The PSRAM is left unused.
 * Your own board: copy this file into your project, set ORIGIN and LENGTH to your chip's flash
 * and RAM and put its folder first on the link line (-L): sections.ld includes the first
 * memory.ld the linker finds (docs/integration.md, "Your own board"). */
MEMORY {
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
