/* QEMU port: vector table and the HardFault report.
 *
 * The reset handler is the board's (ports/cortex_m4f/reset.c): the FPU is enabled in its first
 * instructions, before any C runs. A HardFault sends one ERROR frame with code FAULT, the
 * stacked PC and the CFSR on USART2 (the bench reports it and stops QEMU), then halts.
 */
#include <stdint.h>

#include "qemu_port.h"
#include "qemu_regs.h"

extern uint32_t _estack;

void Reset_Handler(void);   /* ports/cortex_m4f/reset.c: FPU on, .data/.bss, main() */
void Default_Handler(void);
void HardFault_Handler(void);
void hardfault_report(const uint32_t *frame);

void Default_Handler(void)
{
    qemu_fault_report(0u, 0xFFFFFFFFu);   /* an unexpected interrupt or exception */
    for (;;) {
        __asm volatile("wfi");
    }
}

/* The exception frame is on whichever stack was active: pass it to C. */
__attribute__((naked)) void HardFault_Handler(void)
{
    __asm volatile(
        "tst lr, #4\n"
        "ite eq\n"
        "mrseq r0, msp\n"
        "mrsne r0, psp\n"
        "b hardfault_report\n");
}

__attribute__((used, noreturn)) void hardfault_report(const uint32_t *frame)
{
    qemu_fault_report(frame[6], SCB_CFSR);   /* stacked PC */
    for (;;) {
        __asm volatile("wfi");
    }
}

typedef void (*vector_t)(void);

#pragma GCC diagnostic ignored "-Woverride-init"

__attribute__((section(".isr_vector"), used)) const vector_t vector_table[16 + IRQ_COUNT] = {
    [0] = (vector_t)(uintptr_t)&_estack,
    [1] = Reset_Handler,
    [2 ... 15] = Default_Handler,
    [3] = HardFault_Handler,
    [16 ... 16 + IRQ_COUNT - 1] = Default_Handler,
    [16 + IRQ_USART2] = USART2_IRQHandler,
};
