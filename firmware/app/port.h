/* Application layer: what the application needs from a port (stm32f446, host, later qemu).
 *
 * This is the seam between the portable application (mpc_app.c) and a target: a port
 * implements these few functions on its registers (STM32F446), on a register struct the bench
 * writes (host), or on a USART protocol (QEMU, whose ADC/DAC/timers are stubs). `ctx` is the
 * port's instance pointer as passed to mpc_app_init (NULL on a single-instance target).
 */
#ifndef PORT_H
#define PORT_H

#include <stdint.h>

uint32_t port_encoder_count(void *ctx);            /* raw encoder-mode counter register */
uint32_t port_adc_code(void *ctx);                 /* latest potentiometer conversion */
void port_dac_write(void *ctx, uint32_t code);     /* DAC1 data holding register, 0..full scale */
void port_trigger_drive_low(void *ctx, int low);   /* PA12: 1 pull low (running), 0 release */
void port_task_timer_enable(void *ctx, int on);    /* the 100 Hz task timer */
uint32_t port_cycles(void *ctx);                   /* free-running cycle counter (wraps) */
uint32_t port_cycles_per_second(void *ctx);
void port_serial_write(void *ctx, const char *text, uint32_t length);   /* non-blocking, may drop */

#endif /* PORT_H */
