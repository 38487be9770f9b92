/* HAL + FreeRTOS port: the HAL's MSP callbacks (clocks, pins, interrupts of each peripheral),
 * the lab's wiring. */
#include "hal_app.h"

void HAL_MspInit(void)
{
    __HAL_RCC_SYSCFG_CLK_ENABLE();
    __HAL_RCC_PWR_CLK_ENABLE();
    HAL_NVIC_SetPriority(PendSV_IRQn, 15, 0);
}

void HAL_TIM_Encoder_MspInit(TIM_HandleTypeDef *htim)
{
    GPIO_InitTypeDef pin = {0};
    if (htim->Instance == TIM3) {
        __HAL_RCC_TIM3_CLK_ENABLE();
        __HAL_RCC_GPIOA_CLK_ENABLE();
        pin.Pin = GPIO_PIN_6 | GPIO_PIN_7;   /* TIM3_CH1, TIM3_CH2 */
        pin.Mode = GPIO_MODE_AF_PP;
        pin.Pull = GPIO_NOPULL;
        pin.Speed = GPIO_SPEED_FREQ_LOW;
        pin.Alternate = GPIO_AF2_TIM3;
        HAL_GPIO_Init(GPIOA, &pin);
    }
}

void HAL_ADC_MspInit(ADC_HandleTypeDef *hadc)
{
    GPIO_InitTypeDef pin = {0};
    if (hadc->Instance == ADC1) {
        __HAL_RCC_ADC1_CLK_ENABLE();
        __HAL_RCC_GPIOA_CLK_ENABLE();
        pin.Pin = GPIO_PIN_0;                /* ADC1_IN0 */
        pin.Mode = GPIO_MODE_ANALOG;
        pin.Pull = GPIO_NOPULL;
        HAL_GPIO_Init(GPIOA, &pin);
    }
}

void HAL_DAC_MspInit(DAC_HandleTypeDef *hdac_)
{
    GPIO_InitTypeDef pin = {0};
    if (hdac_->Instance == DAC) {
        __HAL_RCC_DAC_CLK_ENABLE();
        __HAL_RCC_GPIOA_CLK_ENABLE();
        pin.Pin = GPIO_PIN_4;                /* DAC_OUT1 */
        pin.Mode = GPIO_MODE_ANALOG;
        pin.Pull = GPIO_NOPULL;
        HAL_GPIO_Init(GPIOA, &pin);
    }
}

void HAL_UART_MspInit(UART_HandleTypeDef *huart)
{
    GPIO_InitTypeDef pin = {0};
    if (huart->Instance == USART2) {
        __HAL_RCC_USART2_CLK_ENABLE();
        __HAL_RCC_GPIOA_CLK_ENABLE();
        pin.Pin = GPIO_PIN_2 | GPIO_PIN_3;   /* USART2_TX, USART2_RX */
        pin.Mode = GPIO_MODE_AF_PP;
        pin.Pull = GPIO_PULLUP;
        pin.Speed = GPIO_SPEED_FREQ_VERY_HIGH;
        pin.Alternate = GPIO_AF7_USART2;
        HAL_GPIO_Init(GPIOA, &pin);
        /* Priority 5: the highest that may call the kernel's FromISR API (FreeRTOSConfig.h). */
        HAL_NVIC_SetPriority(USART2_IRQn, 5, 0);
        HAL_NVIC_EnableIRQ(USART2_IRQn);
    }
}
