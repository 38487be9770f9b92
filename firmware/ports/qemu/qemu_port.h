/* QEMU port: what startup.c needs from the port besides app/port.h. */
#ifndef QEMU_PORT_H
#define QEMU_PORT_H

#include <stdint.h>

void USART2_IRQHandler(void);
/* Send the FAULT error frame (PC, CFSR) on USART2 by polling: interrupts may be dead. */
void qemu_fault_report(uint32_t pc, uint32_t cfsr);

#endif /* QEMU_PORT_H */
