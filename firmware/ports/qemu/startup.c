/* QEMU port: reset handler, vector table and the HardFault report.
 *
 * As on the board (ports/stm32f446/startup.c) the FPU is enabled in the reset handler's first
 * instructions, before any C runs. A HardFault sends one ERROR frame with code FAULT, the
 * stacked PC and the CFSR on USART2 (the bench reports it and stops QEMU), then halts.
 */
#include <stdint.h>

#include "qemu_port.h"
#include "qemu_regs.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern int main(void);

void Reset_Handler(void);
void Default_Handler(void);
void HardFault_Handler(void);
void startup_c(void);
void hardfault_report(const uint32_t *frame);

__attribute__((naked, noreturn)) void Reset_Handler(void)
{
    __asm volatile(
        "ldr r0, =0xE000ED88\n"      /* SCB->CPACR */
        "ldr r1, [r0]\n"
        "orr r1, r1, #0x00F00000\n"  /* CP10, CP11: full access */
        "str r1, [r0]\n"
        "dsb\n"
        "isb\n"
        "b startup_c\n");
}

__attribute__((noreturn, used)) void startup_c(void)
{
    uint32_t *src = &_sidata;
    for (uint32_t *dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (uint32_t *dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0u;
    }
    (void)main();
    for (;;) {
    }
}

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
