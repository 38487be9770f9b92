/* A firmware that faults after its LED comes on: a store through a null function pointer's call
   (an instruction fetch from an address where nothing is, a BusFault escalated to HardFault). */
#include "common.h"

typedef void (*handler_t)(void);
volatile handler_t nowhere = (handler_t)0x60000001u;

int main(void)
{
  GPIO_InitTypeDef gpio = {0};

  HAL_Init();
  SystemClock_Config();
  __HAL_RCC_GPIOA_CLK_ENABLE();
  gpio.Pin = GPIO_PIN_5;
  gpio.Mode = GPIO_MODE_OUTPUT_PP;
  HAL_GPIO_Init(GPIOA, &gpio);
  HAL_GPIO_WritePin(GPIOA, GPIO_PIN_5, GPIO_PIN_SET);
  HAL_Delay(50);
  nowhere();
  while (1) {
  }
}
