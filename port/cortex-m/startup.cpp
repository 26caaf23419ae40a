// Reset code and vector table shared by the Cortex-M boards (mps2-an385/an386/an500).
// 16 system vectors are enough for these images: they use no peripheral interrupt.
#include <stdint.h>

#include "../common/stack_paint.h"
#include "topogrid/port.h"

extern "C" {
extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void Reset_Handler();
void SysTick_Handler();  // port_cortex_m.cpp: extends SysTick to 32 bits
}

namespace {

// A fault or an unexpected interrupt ends the run with a status no test accepts.
extern "C" void Default_Handler() {
  topogrid_port_exit(0xDE);
}

using vector = void (*)();

}  // namespace

__attribute__((section(".isr_vector"), used)) const vector g_vectors[16] = {
    reinterpret_cast<vector>(__stack_end),  // initial SP
    Reset_Handler,
    Default_Handler,  // NMI
    Default_Handler,  // HardFault
    Default_Handler,  // MemManage
    Default_Handler,  // BusFault
    Default_Handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    Default_Handler,  // SVCall
    Default_Handler,  // DebugMon
    nullptr,
    Default_Handler,  // PendSV
    SysTick_Handler,
};

extern "C" __attribute__((noreturn, used)) void Reset_Handler() {
  for (uint32_t *s = __data_load, *d = __data_start; d < __data_end;) *d++ = *s++;
  for (uint32_t* d = __bss_start; d < __bss_end;) *d++ = 0;
#if defined(__ARM_FP)
  // Hard-float code may use FP registers even in integer code: CP10/CP11 full access first.
  *reinterpret_cast<volatile uint32_t*>(0xE000ED88) |= (0xFu << 20);
  __asm volatile("dsb\n isb" ::: "memory");
#endif
  topogrid_port::paint_stack(reinterpret_cast<uintptr_t>(__builtin_frame_address(0)), 64);
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  topogrid_port_exit(main());
}
