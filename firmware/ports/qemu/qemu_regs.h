/* QEMU port: the registers of qemu-system-arm's netduinoplus2 (STM32F405) this port touches.
 *
 * QEMU 7.2 models the USARTs, TIM2-5, SysTick and the NVIC; RCC, GPIO, DAC and the ADC data are
 * stubs, so nothing here brings up clocks or pins: sensors and actuator travel on USART2. */
#ifndef QEMU_REGS_H
#define QEMU_REGS_H

#include <stdint.h>

#define REG32(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

/* USART2: QEMU ignores the baud rate; TXE is set again as soon as DR is written. */
#define USART2_BASE 0x40004400u
#define USART2_SR REG32(USART2_BASE + 0x00u)
#define USART2_DR REG32(USART2_BASE + 0x04u)
#define USART2_CR1 REG32(USART2_BASE + 0x0Cu)
#define USART_SR_RXNE (1u << 5)
#define USART_SR_TXE (1u << 7)
#define USART_CR1_UE (1u << 13)
#define USART_CR1_RXNEIE (1u << 5)
#define USART_CR1_TE (1u << 3)
#define USART_CR1_RE (1u << 2)

/* TIM2: 32-bit; QEMU clocks it at 1 GHz of virtual time, i.e. one count per instruction
 * under -icount shift=0 with PSC = 0. */
#define TIM2_BASE 0x40000000u
#define TIM2_CR1 REG32(TIM2_BASE + 0x00u)
#define TIM2_EGR REG32(TIM2_BASE + 0x14u)
#define TIM2_CNT REG32(TIM2_BASE + 0x24u)
#define TIM2_PSC REG32(TIM2_BASE + 0x28u)
#define TIM2_ARR REG32(TIM2_BASE + 0x2Cu)

/* Cortex-M4 core */
#define SCB_CFSR REG32(0xE000ED28u)
#define NVIC_ISER(n) REG32(0xE000E100u + 4u * (n))

#define IRQ_USART2 38u
#define IRQ_COUNT 82u          /* STM32F405 */

#endif /* QEMU_REGS_H */
