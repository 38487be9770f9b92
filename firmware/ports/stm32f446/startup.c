/* STM32F446 port: vector table. The reset handler (FPU enabled in its first instructions,
 * before any C runs) is ports/cortex_m4f/reset.c, shared with the QEMU port.
 */
#include <stdint.h>

#include "stm32f446.h"

extern uint32_t _estack;

void Reset_Handler(void);   /* ports/cortex_m4f/reset.c: FPU on, .data/.bss, main() */
void Default_Handler(void);
void TIM6_DAC_IRQHandler(void);
void USART2_IRQHandler(void);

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
