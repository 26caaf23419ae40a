#ifndef TOPOGRID_PORT_H
#define TOPOGRID_PORT_H
// The bare-metal port API: what firmware needs from a board, and nothing more.
// One implementation per board under port/<board>/; a host implementation of the same
// functions lets a test build the firmware's main() for the host and compare outputs.
// C-compatible, so C firmware can use it too.
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// Brings up what the API needs (console, counters). Call once, first.
void topogrid_port_init(void);

// Writes a NUL-terminated string to the console (semihosting on ARM, UART on RISC-V).
void topogrid_port_write(const char* text);

// Ends the program with `status` as the exit status a test harness can read
// (semihosting SYS_EXIT_EXTENDED on ARM, the SiFive test finisher on RISC-V).
__attribute__((noreturn)) void topogrid_port_exit(int status);

// The core's cycle counter, free-running, wrapping at 2^32: DWT CYCCNT on Cortex-M3/M4/M7,
// SysTick (extended to 32 bits by its interrupt) on Cortex-M0+, mcycle on RISC-V.
// 0 means "not available": QEMU does not model DWT CYCCNT, it always reads 0 there.
uint32_t topogrid_port_cycles(void);

// A timer with a known rate: SysTick (extended to 32 bits) on Cortex-M, mtime on RISC-V.
// Under QEMU with -icount shift=N each guest instruction advances virtual time by 2^N ns,
// so ticks * (1e9 / topogrid_port_tick_hz()) / 2^N is an instruction count, not a cycle count.
uint32_t topogrid_port_ticks(void);
uint32_t topogrid_port_tick_hz(void);

// Bytes of stack used since reset, found by painting the stack at reset and looking for the
// deepest overwritten word; 0 when the port cannot tell.
uint32_t topogrid_port_stack_used(void);

// Empty markers around a measured window, kept out of line so that an instruction-counting
// emulator plugin can break on their addresses.
void topogrid_port_bench_begin(void);
void topogrid_port_bench_end(void);

#ifdef __cplusplus
}
#endif

#endif
