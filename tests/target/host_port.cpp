// The port API on the host, so that firmware_main.cpp builds as a host program whose output
// is the reference the QEMU runs are compared with. Counters read 0 here.
#include <cstdio>
#include <cstdlib>

#include "topogrid/port.h"

extern "C" {
void port_init(void) {}
void port_write(const char* text) { std::fputs(text, stdout); }
void port_exit(int status) {
  std::fflush(stdout);
  std::exit(status);
}
uint32_t port_cycles(void) { return 0; }
uint32_t port_ticks(void) { return 0; }
uint32_t port_tick_hz(void) { return 0; }
uint32_t port_stack_used(void) { return 0; }
void bench_begin(void) {}
void bench_end(void) {}
}
