/* The Cortex-M4's start: the vector table (initial stack pointer, reset handler) and a reset
 * handler that enables the FPU (the Rust library and carf.c use it) before newlib's _start
 * (rdimon's crt0: zeroes .bss, sets up semihosting, calls main, exits with its status). */
#include <stdint.h>

extern char _estack;
extern void _start(void);

void Reset_Handler(void) {
    /* CPACR: full access to coprocessors 10 and 11 (the FPU). */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm volatile("dsb\n\tisb");
    _start();
    for (;;) {
    }
}

static void Default_Handler(void) {
    for (;;) {
    }
}

typedef void (*handler)(void);

/* The stack's top, then the reset handler and the 14 exceptions after it (0: reserved). */
__attribute__((section(".vectors"), used)) static const struct {
    void *stack;
    handler handlers[15];
} vectors = {
    &_estack,
    {Reset_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
     Default_Handler, 0, 0, 0, 0, Default_Handler, Default_Handler, 0, Default_Handler,
     Default_Handler},
};
