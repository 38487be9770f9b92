/* HAL + FreeRTOS port: the peripheral handles and what the files of this port share. */
#ifndef HAL_APP_H
#define HAL_APP_H

#include "stm32f4xx_hal.h"

#define HAL_APP_LINE_BYTES 64u

extern TIM_HandleTypeDef htim3;     /* encoder, PA6/PA7 */
extern ADC_HandleTypeDef hadc1;     /* potentiometer, IN0 on PA0 */
extern DAC_HandleTypeDef hdac;      /* motor command, channel 1 on PA4 */
extern UART_HandleTypeDef huart2;   /* console, PA2/PA3 */

/* The MPC task timer, the app's power-on state, the banner and console reception (port_hal.c);
 * called before vTaskStartScheduler. */
void hal_app_start(void);

void Error_Handler(void);

#endif /* HAL_APP_H */
