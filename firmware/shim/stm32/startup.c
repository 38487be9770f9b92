/* Reset handler and vector table of the shim firmware (STM32F446: 16 core + 97 device vectors). */
#include <stdint.h>

#include "regs.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);

void Reset_Handler(void) {
    SCB_CPACR |= 0xFu << 20;   /* FPU on before any code that might use it */
    __asm__ volatile("dsb\n isb");
    uint32_t *src = &_sidata;
    for (uint32_t *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (uint32_t *dst = &_sbss; dst < &_ebss;) *dst++ = 0;
    main();
    for (;;) {
    }
}

void Default_Handler(void) {
    for (;;) {
    }
}

void NMI_Handler(void) __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void TIM2_IRQHandler(void) __attribute__((weak, alias("Default_Handler")));
void USART1_IRQHandler(void) __attribute__((weak, alias("Default_Handler")));
void USART2_IRQHandler(void) __attribute__((weak, alias("Default_Handler")));

/* Designated initialisers fill every slot with Default_Handler first, then override the three
 * the shim uses: that override is the point, so the warning about it is off here. */
#pragma GCC diagnostic ignored "-Woverride-init"
#define N_VECTORS (16 + 97)
typedef void (*vector)(void);

__attribute__((section(".isr_vector"), used)) const vector vectors[N_VECTORS] = {
    [0] = (vector)(uintptr_t)&_estack,
    [1] = Reset_Handler,
    [2] = NMI_Handler,
    [3] = HardFault_Handler,
    [4 ... 15] = Default_Handler,
    [16 ... N_VECTORS - 1] = Default_Handler,
    [16 + IRQ_TIM2] = TIM2_IRQHandler,
    [16 + IRQ_USART1] = USART1_IRQHandler,
    [16 + IRQ_USART2] = USART2_IRQHandler,
};
