/* Vector table and reset handler of the MPS2 target-in-the-loop programs (Armv7-M ARM, B1.5):
 * enables the FPU (CPACR CP10/CP11 full access) before any floating-point instruction, copies
 * .data from flash, clears .bss, runs the static constructors, then main; main's return value
 * becomes the semihosting exit status. */
#include <stdint.h>

#include "pil_runtime.h"

extern uint32_t __data_load__[], __data_start__[], __data_end__[], __bss_start__[], __bss_end__[];
extern uint32_t __stack_top__[];
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
int main(void);

/* No floating-point code may run before the FPU is on: this function uses none, and it must not
 * be inlined into a caller that does. */
__attribute__((noreturn, noinline)) void Reset_Handler(void) {
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start__; dst < __bss_end__;) *dst++ = 0;
  for (void (**ctor)(void) = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  pil_exit(main());
}

/* Any fault ends the run with status 3 ("internal error"), so a crash is never a pass. */
__attribute__((noreturn)) static void Fault_Handler(void) {
  pil_puts("\n# imsmc-pil fault: processor exception\n");
  pil_exit(3);
}

typedef void (*Vector)(void);
__attribute__((section(".vectors"), used)) const Vector vector_table[16] = {
    (Vector)(uintptr_t)__stack_top__, Reset_Handler, Fault_Handler, Fault_Handler,
    Fault_Handler, Fault_Handler, Fault_Handler, 0, 0, 0, 0, Fault_Handler, Fault_Handler, 0,
    Fault_Handler, Fault_Handler};
