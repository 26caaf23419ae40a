#ifndef TOPOGRID_PORT_STACK_PAINT_H
#define TOPOGRID_PORT_STACK_PAINT_H
// Stack painting shared by the boards: the reset code fills the stack region (from the linker
// script's __stack_start to just below the live frame) with a pattern; topogrid_port_stack_used() later
// finds the deepest word that no longer holds it.
#include <stdint.h>

extern "C" uint32_t __stack_start[];  // lowest address of the stack region (linker script)
extern "C" uint32_t __stack_end[];    // initial stack pointer

namespace topogrid_port {

constexpr uint32_t stack_paint = 0x5AC3A55Cu;

// Paints up to `margin_bytes` below `live_frame` (the caller's frame address), leaving room
// for the painting loop's own registers and frame.
inline void paint_stack(uintptr_t live_frame, uintptr_t margin_bytes) {
  const uintptr_t limit = live_frame - margin_bytes;
  for (volatile uint32_t* w = __stack_start; reinterpret_cast<uintptr_t>(w) < limit; ++w) *w = stack_paint;
}

inline uint32_t stack_used() {
  const volatile uint32_t* w = __stack_start;
  while (w < __stack_end && *w == stack_paint) ++w;
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(__stack_end) - reinterpret_cast<uintptr_t>(w));
}

}  // namespace topogrid_port

#endif
