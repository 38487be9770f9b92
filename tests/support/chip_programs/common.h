/* The shape of ST's STM32CubeF4 examples for the NUCLEO-F446RE: HAL_Init, a 168 MHz clock from
   the HSI through the PLL (their SystemClock_Config, without the over-drive step: the repo
   vendors no stm32f4xx_hal_pwr_ex.c), SysTick for HAL_Delay,
   Error_Handler spinning. */
#ifndef CHIP_PROGRAMS_COMMON_H
#define CHIP_PROGRAMS_COMMON_H
#include "stm32f4xx_hal.h"

void SystemClock_Config(void);
void Error_Handler(void);
#endif
