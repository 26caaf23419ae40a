// The parts of the port API that are the same on every board.
#include "stack_paint.h"
#include "topogrid/port.h"

extern "C" uint32_t topogrid_port_stack_used(void) {
  return topogrid_port::stack_used();
}

// The empty asm keeps the calls from being merged or dropped.
extern "C" __attribute__((noinline, used)) void topogrid_port_bench_begin(void) {
  __asm volatile("" ::: "memory");
}
extern "C" __attribute__((noinline, used)) void topogrid_port_bench_end(void) {
  __asm volatile("" ::: "memory");
}
