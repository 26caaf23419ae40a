// The port API on Cortex-M: semihosting console and exit, DWT/SysTick counters.
#include <stdint.h>

#include "topogrid/port.h"

namespace {

inline volatile uint32_t& reg(uintptr_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}

// SysTick (ARMv6-M and v7-M alike), clocked by the processor clock.
constexpr uintptr_t syst_csr = 0xE000E010, syst_rvr = 0xE000E014, syst_cvr = 0xE000E018;
constexpr uint32_t systick_reload = 0x00FFFFFFu;  // 24-bit down-counter, full period

// DWT cycle counter (v7-M only). QEMU 7.2 models neither register: both read as zero.
constexpr uintptr_t demcr = 0xE000EDFC, dwt_ctrl = 0xE0001000, dwt_cyccnt = 0xE0001004;

// The mps2 FPGA images clock the core (and so SysTick) at 25 MHz.
constexpr uint32_t core_hz = 25000000u;

volatile uint32_t g_systick_wraps = 0;

// Semihosting call: `bkpt 0xAB` with the operation in r0 and its argument in r1.
int semihost(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

constexpr int sys_write0 = 0x04, sys_exit = 0x18, sys_exit_extended = 0x20;
constexpr uint32_t adp_stopped_application_exit = 0x20026u, adp_stopped_run_time_error = 0x20023u;

}  // namespace

extern "C" void SysTick_Handler() {
  g_systick_wraps = g_systick_wraps + 1;
}

extern "C" void topogrid_port_init(void) {
  reg(syst_rvr) = systick_reload;
  reg(syst_cvr) = 0;
  reg(syst_csr) = 0x7u;  // processor clock, interrupt on wrap, enabled
#if !defined(__ARM_ARCH_6M__)
  reg(demcr) |= 1u << 24;  // TRCENA
  reg(dwt_cyccnt) = 0;
  reg(dwt_ctrl) |= 1u;  // CYCCNTENA
#endif
}

extern "C" void topogrid_port_write(const char* text) {
  semihost(sys_write0, text);
}

extern "C" void topogrid_port_exit(int status) {
  // SYS_EXIT_EXTENDED carries the status; plain SYS_EXIT (the fallback) only says 0 or not.
  const uint32_t block[2] = {adp_stopped_application_exit, static_cast<uint32_t>(status)};
  semihost(sys_exit_extended, block);
  semihost(sys_exit, reinterpret_cast<const void*>(static_cast<uintptr_t>(
                         status ? adp_stopped_run_time_error : adp_stopped_application_exit)));
  for (;;) {
  }
}

extern "C" uint32_t topogrid_port_ticks(void) {
  // Read the wrap count on both sides of the counter so that a wrap in between is seen.
  for (;;) {
    const uint32_t wraps = g_systick_wraps;
    const uint32_t down = reg(syst_cvr) & systick_reload;
    if (wraps == g_systick_wraps) return (wraps << 24) | (systick_reload - down);
  }
}

extern "C" uint32_t topogrid_port_tick_hz(void) {
  return core_hz;
}

extern "C" uint32_t topogrid_port_cycles(void) {
#if defined(__ARM_ARCH_6M__)
  return topogrid_port_ticks();  // v6-M has no DWT cycle counter: SysTick counts processor cycles
#else
  return reg(dwt_cyccnt);
#endif
}
