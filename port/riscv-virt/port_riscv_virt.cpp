// The port API on the QEMU RISC-V virt machine: ns16550 UART console, SiFive test finisher
// for the exit status, mcycle and the CLINT's mtime as counters.
#include <stdint.h>

#include "../common/stack_paint.h"
#include "topogrid/port.h"

extern "C" {
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
}

namespace {

inline volatile uint8_t& reg8(uintptr_t address) {
  return *reinterpret_cast<volatile uint8_t*>(address);
}
inline volatile uint32_t& reg32(uintptr_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}

constexpr uintptr_t uart_base = 0x10000000;  // ns16550: THR at +0, LSR at +5
constexpr uint8_t lsr_thr_empty = 0x20;
constexpr uintptr_t test_finisher = 0x100000;  // 0x5555: pass; (code << 16) | 0x3333: fail
constexpr uintptr_t clint_mtime = 0x0200BFF8;  // 64-bit, low word read here
constexpr uint32_t mtime_hz = 10000000u;       // the virt machine's timebase

}  // namespace

extern "C" __attribute__((noreturn, used)) void riscv_virt_start() {
  topogrid_port::paint_stack(reinterpret_cast<uintptr_t>(__builtin_frame_address(0)), 64);
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  topogrid_port_exit(main());
}

extern "C" void topogrid_port_init(void) {}

extern "C" void topogrid_port_write(const char* text) {
  for (; *text; ++text) {
    while ((reg8(uart_base + 5) & lsr_thr_empty) == 0) {
    }
    reg8(uart_base) = static_cast<uint8_t>(*text);
  }
}

extern "C" void topogrid_port_exit(int status) {
  const uint32_t code = static_cast<uint32_t>(status) & 0xFFFFu;
  reg32(test_finisher) = code == 0 ? 0x5555u : ((code << 16) | 0x3333u);
  for (;;) {
  }
}

extern "C" uint32_t topogrid_port_cycles(void) {
  uint32_t value;
  // The CSR instructions are the Zicsr extension, which binutils 2.40 no longer implies; it is
  // enabled here only, because -march=rv32imac_zicsr would miss GCC 12's rv32imac multilib.
  __asm volatile(".option push\n.option arch, +zicsr\ncsrr %0, mcycle\n.option pop" : "=r"(value));
  return value;
}

extern "C" uint32_t topogrid_port_ticks(void) {
  return reg32(clint_mtime);
}

extern "C" uint32_t topogrid_port_tick_hz(void) {
  return mtime_hz;
}
