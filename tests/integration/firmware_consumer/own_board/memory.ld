/* "Your own board" (docs/integration.md): a memory.ld of the firmware project's own, here the
 * mps2 boards' SSRAM again with RAM moved up by 1 MiB, so that a test can tell it was used. */
MEMORY {
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20100000, LENGTH = 3M
}
