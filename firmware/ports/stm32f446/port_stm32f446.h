/* STM32F446 port: what main.c needs from the drivers besides app/port.h. */
#ifndef PORT_STM32F446_H
#define PORT_STM32F446_H

#define STM32_LINE_BYTES 64u

void stm32_port_init(void);
void stm32_task_irq_mask(int masked);
int stm32_task_tick_pending(void);
const char *stm32_take_line(void);   /* a complete line typed on USART2, or NULL */
void stm32_line_done(void);

/* Interrupt handlers (the vector table in startup.c names them). */
void USART2_IRQHandler(void);
void TIM6_DAC_IRQHandler(void);

#endif /* PORT_STM32F446_H */
