/* STM32F446 port: the few registers this firmware touches (RM0390), without a vendor HAL. */
#ifndef STM32F446_H
#define STM32F446_H

#include <stdint.h>

#define REG32(addr) (*(volatile uint32_t *)(uintptr_t)(addr))

/* RCC */
#define RCC_BASE 0x40023800u
#define RCC_CR REG32(RCC_BASE + 0x00u)
#define RCC_PLLCFGR REG32(RCC_BASE + 0x04u)
#define RCC_CFGR REG32(RCC_BASE + 0x08u)
#define RCC_AHB1ENR REG32(RCC_BASE + 0x30u)
#define RCC_APB1ENR REG32(RCC_BASE + 0x40u)
#define RCC_APB2ENR REG32(RCC_BASE + 0x44u)
#define FLASH_ACR REG32(0x40023C00u)
#define PWR_CR REG32(0x40007000u)

/* GPIOA */
#define GPIOA_BASE 0x40020000u
#define GPIOA_MODER REG32(GPIOA_BASE + 0x00u)
#define GPIOA_OTYPER REG32(GPIOA_BASE + 0x04u)
#define GPIOA_OSPEEDR REG32(GPIOA_BASE + 0x08u)
#define GPIOA_PUPDR REG32(GPIOA_BASE + 0x0Cu)
#define GPIOA_IDR REG32(GPIOA_BASE + 0x10u)
#define GPIOA_BSRR REG32(GPIOA_BASE + 0x18u)
#define GPIOA_AFRL REG32(GPIOA_BASE + 0x20u)

/* TIM3: encoder mode on PA6/PA7 (AF2) */
#define TIM3_BASE 0x40000400u
#define TIM3_CR1 REG32(TIM3_BASE + 0x00u)
#define TIM3_SMCR REG32(TIM3_BASE + 0x08u)
#define TIM3_CCMR1 REG32(TIM3_BASE + 0x18u)
#define TIM3_CCER REG32(TIM3_BASE + 0x20u)
#define TIM3_CNT REG32(TIM3_BASE + 0x24u)
#define TIM3_ARR REG32(TIM3_BASE + 0x2Cu)

/* TIM6: the 100 Hz task tick */
#define TIM6_BASE 0x40001000u
#define TIM6_CR1 REG32(TIM6_BASE + 0x00u)
#define TIM6_DIER REG32(TIM6_BASE + 0x0Cu)
#define TIM6_SR REG32(TIM6_BASE + 0x10u)
#define TIM6_EGR REG32(TIM6_BASE + 0x14u)
#define TIM6_CNT REG32(TIM6_BASE + 0x24u)
#define TIM6_PSC REG32(TIM6_BASE + 0x28u)
#define TIM6_ARR REG32(TIM6_BASE + 0x2Cu)

/* ADC1 (potentiometer on PA0 = IN0) */
#define ADC1_BASE 0x40012000u
#define ADC1_SR REG32(ADC1_BASE + 0x00u)
#define ADC1_CR1 REG32(ADC1_BASE + 0x04u)
#define ADC1_CR2 REG32(ADC1_BASE + 0x08u)
#define ADC1_SMPR2 REG32(ADC1_BASE + 0x10u)
#define ADC1_SQR1 REG32(ADC1_BASE + 0x2Cu)
#define ADC1_SQR3 REG32(ADC1_BASE + 0x34u)
#define ADC1_DR REG32(ADC1_BASE + 0x4Cu)
#define ADC_CCR REG32(0x40012300u + 0x04u)

/* DAC1 (motor command on PA4) */
#define DAC_BASE 0x40007400u
#define DAC_CR REG32(DAC_BASE + 0x00u)
#define DAC_DHR12R1 REG32(DAC_BASE + 0x08u)

/* USART2 (PA2 TX, PA3 RX, AF7) */
#define USART2_BASE 0x40004400u
#define USART2_SR REG32(USART2_BASE + 0x00u)
#define USART2_DR REG32(USART2_BASE + 0x04u)
#define USART2_BRR REG32(USART2_BASE + 0x08u)
#define USART2_CR1 REG32(USART2_BASE + 0x0Cu)
#define USART_SR_ORE (1u << 3)
#define USART_SR_RXNE (1u << 5)
#define USART_SR_TXE (1u << 7)

/* Cortex-M4 core */
#define SCB_CPACR REG32(0xE000ED88u)
#define DEMCR REG32(0xE000EDFCu)
#define DWT_CTRL REG32(0xE0001000u)
#define DWT_CYCCNT REG32(0xE0001004u)
#define NVIC_ISER(n) REG32(0xE000E100u + 4u * (n))
#define NVIC_ICER(n) REG32(0xE000E180u + 4u * (n))
#define NVIC_IPR8(irq) (*(volatile uint8_t *)(uintptr_t)(0xE000E400u + (irq)))   /* 4 priority bits, high nibble */

#define IRQ_USART2 38u
#define IRQ_TIM6_DAC 54u
#define IRQ_COUNT 97u

#define SYSCLK_HZ 168000000u
#define APB1_HZ 42000000u     /* APB1 timers run at 2 x APB1 = 84 MHz */

#endif /* STM32F446_H */
