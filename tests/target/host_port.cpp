// The port API on the host, so that firmware_main.cpp builds as a host program whose output
// is the reference the QEMU runs are compared with. Counters read 0 here.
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
