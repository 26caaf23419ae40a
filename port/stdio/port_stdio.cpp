// The port API on a hosted system, over the C standard library: console = stdout, exit =
// exit(), the counters read 0. Firmware sources (the examples, the target tests'
// firmware_main.cpp) build with it as host programs, whose output is the reference the QEMU
// runs are compared with; installed as topogrid::port (topogrid-port.pc) by host builds.
#include <cstdio>
#include <cstdlib>

#include "topogrid/port.h"

extern "C" {
void topogrid_port_init(void) {}
void topogrid_port_write(const char* text) {
  std::fputs(text, stdout);
}
void topogrid_port_exit(int status) {
  std::fflush(stdout);
  std::exit(status);
}
uint32_t topogrid_port_cycles(void) {
  return 0;
}
uint32_t topogrid_port_ticks(void) {
  return 0;
}
uint32_t topogrid_port_tick_hz(void) {
  return 0;
}
uint32_t topogrid_port_stack_used(void) {
  return 0;
}
void topogrid_port_bench_begin(void) {}
void topogrid_port_bench_end(void) {}
}
