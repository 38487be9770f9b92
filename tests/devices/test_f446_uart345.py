"""USART3, UART4 and UART5 and GPIOD-H on the emulated F446: the NUCLEO-F446ZE's console
(USART3 on PD8/PD9, `f446.console_usart = "USART3"`) by blocking HAL_UART_Transmit, and UART5
(PC12/PD2) by interrupt (HAL_UART_Transmit_IT, its IRQ 53) from a USART run wholly in Python."""

from __future__ import annotations

from tests.support.f446_hal_programs import build_hal_elf, needs_arm_gcc, run_hal

pytestmark = needs_arm_gcc

MAIN = r"""
UART_HandleTypeDef h3, h4, h5;
volatile int sent5;
void HAL_UART_TxCpltCallback(UART_HandleTypeDef *h) { if (h == &h5) sent5 = 1; }
void UART5_IRQHandler(void) { HAL_UART_IRQHandler(&h5); }
static void init(UART_HandleTypeDef *h, USART_TypeDef *u) {
  h->Instance = u; h->Init.BaudRate = 115200; h->Init.WordLength = UART_WORDLENGTH_8B;
  h->Init.StopBits = UART_STOPBITS_1; h->Init.Parity = UART_PARITY_NONE; h->Init.Mode = UART_MODE_TX_RX;
  h->Init.HwFlowCtl = UART_HWCONTROL_NONE; h->Init.OverSampling = UART_OVERSAMPLING_16;
  if (HAL_UART_Init(h) != HAL_OK) report(2);
}
int main(void) {
  HAL_Init();
  __HAL_RCC_GPIOD_CLK_ENABLE(); __HAL_RCC_GPIOC_CLK_ENABLE(); __HAL_RCC_GPIOH_CLK_ENABLE();
  __HAL_RCC_USART3_CLK_ENABLE(); __HAL_RCC_UART5_CLK_ENABLE(); __HAL_RCC_UART4_CLK_ENABLE();
  GPIO_InitTypeDef g = {0};
  g.Pin = GPIO_PIN_8 | GPIO_PIN_9; g.Mode = GPIO_MODE_AF_PP; g.Pull = GPIO_PULLUP;
  g.Speed = GPIO_SPEED_FREQ_VERY_HIGH; g.Alternate = GPIO_AF7_USART3;
  HAL_GPIO_Init(GPIOD, &g);
  g.Pin = GPIO_PIN_1; g.Mode = GPIO_MODE_OUTPUT_PP; g.Pull = GPIO_NOPULL;
  HAL_GPIO_Init(GPIOH, &g);
  HAL_GPIO_WritePin(GPIOH, GPIO_PIN_1, GPIO_PIN_SET);
  init(&h3, USART3); init(&h5, UART5); init(&h4, UART4);
  HAL_NVIC_EnableIRQ(UART5_IRQn);
  static const char hello[] = "hello from USART3\r\n", five[] = "five";
  HAL_UART_Transmit(&h3, (uint8_t *)hello, sizeof hello - 1, 100);
  HAL_UART_Transmit_IT(&h5, (uint8_t *)five, 4);
  uint32_t t0 = HAL_GetTick();
  while (!sent5) { if (HAL_GetTick() - t0 > 100) report(3); }
  report(GPIOH->IDR & GPIO_PIN_1 ? 1 : 4);
}
"""


def test_usart3_console_and_uart5_by_interrupt(tmp_path):
    elf = build_hal_elf(tmp_path, MAIN, ("uart",))
    console: list[int] = []
    uart5: list[int] = []

    def listen(board):
        board.usarts["UART5"].on_tx = uart5.append
        board.on_console = console.append

    board, result = run_hal(elf, 0.5, prepare=listen, console_usart="USART3")
    assert result == 1, f"the firmware reported {result}"
    assert bytes(console) == b"hello from USART3\r\n"
    assert bytes(uart5) == b"five"
    assert board.usarts["USART3"].slot is not None and board.usarts["UART5"].slot is None
    assert board.rules.warnings == []
