/* STM32F446 port: reset handler and vector table.
 *
 * The FPU is enabled (CPACR CP10/CP11 full access) in the first instructions of the reset
 * handler, in assembly, before any C runs: with -mfloat-abi=hard the compiler may use the FPU
 * in any function, and an FPU instruction with the coprocessor off is a NOCP UsageFault.
 */
#include <stdint.h>

#include "stm32f446.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern int main(void);

void Reset_Handler(void);
void Default_Handler(void);
void startup_c(void);
void TIM6_DAC_IRQHandler(void);
void USART2_IRQHandler(void);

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
    for (;;) {
    }
}

typedef void (*vector_t)(void);

/* Ranges first, then the handlers we implement override their slots. */
#pragma GCC diagnostic ignored "-Woverride-init"

__attribute__((section(".isr_vector"), used)) const vector_t vector_table[16 + IRQ_COUNT] = {
    [0] = (vector_t)(uintptr_t)&_estack,
    [1] = Reset_Handler,
    [2 ... 15] = Default_Handler,              /* NMI, faults, SVC, PendSV, SysTick */
    [16 ... 16 + IRQ_COUNT - 1] = Default_Handler,
    [16 + IRQ_USART2] = USART2_IRQHandler,
    [16 + IRQ_TIM6_DAC] = TIM6_DAC_IRQHandler,
};
