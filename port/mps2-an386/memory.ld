/* mps2-an386 as QEMU 7.2 models it: ZBT SSRAM1 (4 MiB at 0, holds the image and plays the part
 * of flash) and ZBT SSRAM2&3 (4 MiB at 0x20000000). The PSRAM is left unused. */
MEMORY {
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
