"""Watchdog and software resets on the emulated F446: the firmware restarts from its vector
table with SRAM kept and the peripherals at their reset values, and RCC_CSR's reset flags say
why (IWDGRSTF, WWDGRSTF, SFTRSTF with PINRSTF; RMVF clears them), as ST's IWDG and WWDG
examples check after the reset."""

from __future__ import annotations

from tests.support.f446_hal_programs import build_hal_elf, needs_arm_gcc, run_hal

pytestmark = needs_arm_gcc

KEPT = "(*(volatile uint32_t *)0x2001F000)"   # an SRAM word the startup code does not clear

IWDG_MAIN = r"""
IWDG_HandleTypeDef hiwdg;
int main(void) {
  HAL_Init();
  if (__HAL_RCC_GET_FLAG(RCC_FLAG_IWDGRST)) {
    int ok = KEPT == 0xA5A5A5A5 && __HAL_RCC_GET_FLAG(RCC_FLAG_PINRST) && !__HAL_RCC_GET_FLAG(RCC_FLAG_SFTRST)
             && RCC->APB1ENR == 0 && RCC->AHB1ENR == 0x00100000;   /* clocks back to reset */
    __HAL_RCC_CLEAR_RESET_FLAGS();
    report(ok && !__HAL_RCC_GET_FLAG(RCC_FLAG_IWDGRST) ? 1 : 3);
  }
  KEPT = 0xA5A5A5A5;
  __HAL_RCC_GPIOA_CLK_ENABLE(); __HAL_RCC_TIM2_CLK_ENABLE();
  GPIOA->MODER |= 1 << 10;
  hiwdg.Instance = IWDG;
  hiwdg.Init.Prescaler = IWDG_PRESCALER_32;   /* 1 ms a count at 32 kHz */
  hiwdg.Init.Reload = 250;
  if (HAL_IWDG_Init(&hiwdg) != HAL_OK) report(2);
  for (int i = 0; i < 5; ++i) { HAL_Delay(100); HAL_IWDG_Refresh(&hiwdg); }
  for (;;) { }   /* no more refreshes: reset 251 ms later */
}
""".replace("KEPT", KEPT)


def test_iwdg_resets_the_chip_and_the_firmware_sees_iwdgrstf(tmp_path):
    board, result = run_hal(build_hal_elf(tmp_path, IWDG_MAIN, ("iwdg",)), 2)
    assert result == 1, f"the firmware reported {result}"
    assert board.resets == 1
    assert 0.74 < board.cycles / 16e6 < 0.80   # 5 refreshes 100 ms apart, then 251 ms


WWDG_MAIN = r"""
WWDG_HandleTypeDef hwwdg;
volatile int early;
void HAL_WWDG_EarlyWakeupCallback(WWDG_HandleTypeDef *h) { early++; }
void WWDG_IRQHandler(void) { HAL_WWDG_IRQHandler(&hwwdg); }
int main(void) {
  HAL_Init();
  if (__HAL_RCC_GET_FLAG(RCC_FLAG_WWDGRST)) report(KEPT == 1 ? 1 : 3);
  __HAL_RCC_WWDG_CLK_ENABLE();
  HAL_NVIC_EnableIRQ(WWDG_IRQn);
  hwwdg.Instance = WWDG;
  hwwdg.Init.Prescaler = WWDG_PRESCALER_8;   /* 16 MHz / 4096 / 8: 2.048 ms a count */
  hwwdg.Init.Window = 0x50;
  hwwdg.Init.Counter = 0x7F;
  hwwdg.Init.EWIMode = WWDG_EWI_ENABLE;
  if (HAL_WWDG_Init(&hwwdg) != HAL_OK) report(2);
  KEPT = 0;
  for (;;) { if (early) KEPT = 1; }   /* never refreshed: EWI at 0x40, the reset at 0x3F */
}
""".replace("KEPT", KEPT)


def test_wwdg_early_wakeup_then_reset_with_wwdgrstf(tmp_path):
    board, result = run_hal(build_hal_elf(tmp_path, WWDG_MAIN, ("wwdg",)), 1)
    assert result == 1, f"the firmware reported {result}"
    assert board.resets == 1


SOFT_MAIN = r"""
volatile uint32_t updates;
void TIM6_DAC_IRQHandler(void) { TIM6->SR = 0; updates++; }
int main(void) {
  HAL_Init();
  if (__HAL_RCC_GET_FLAG(RCC_FLAG_SFTRST)) {
    __HAL_RCC_TIM6_CLK_ENABLE();
    int timer_reset = TIM6->CR1 == 0 && TIM6->CNT == 0 && TIM6->ARR == 0xFFFF && TIM6->DIER == 0;
    report(KEPT == 7 && SysTick->CTRL == 7 && SCB->VTOR == 0 && NVIC->ISER[1] == 0 && timer_reset ? 1 : 3);
  }
  KEPT = 7;
  __HAL_RCC_TIM6_CLK_ENABLE();            /* a timer interrupting at 16 kHz when the reset comes */
  TIM6->ARR = 999; TIM6->DIER = TIM_DIER_UIE; TIM6->CR1 = TIM_CR1_CEN;
  HAL_NVIC_EnableIRQ(TIM6_DAC_IRQn);
  HAL_Delay(10);
  if (updates < 100) report(4);
  NVIC_SystemReset();
}
""".replace("KEPT", KEPT)


def test_nvic_system_reset_restarts_the_firmware_with_sftrstf(tmp_path):
    board, result = run_hal(build_hal_elf(tmp_path, SOFT_MAIN), 0.5)
    assert result == 1, f"the firmware reported {result}"
    assert board.resets == 1


FAULT_UNDER_IWDG_MAIN = r"""
IWDG_HandleTypeDef hiwdg;
#define IN_HANDLER (*(volatile uint32_t *)0x2001F004)   /* kept over the reset, as KEPT is */
void HardFault_Handler(void) { IN_HANDLER = 1; for (;;) { } }   /* as CubeMX writes it: no refresh */
int main(void) {
  HAL_Init();
  if (__HAL_RCC_GET_FLAG(RCC_FLAG_IWDGRST)) report(KEPT == 0x5A && IN_HANDLER == 1 ? 1 : 3);
  hiwdg.Instance = IWDG;
  hiwdg.Init.Prescaler = IWDG_PRESCALER_32;
  hiwdg.Init.Reload = 100;
  if (HAL_IWDG_Init(&hiwdg) != HAL_OK) report(2);
  KEPT = 0x5A; IN_HANDLER = 0;
  *(volatile uint32_t *)0xA0001000 = 1;   /* ST's IWDG example: a write where nothing is, on purpose */
  report(4);
}
""".replace("KEPT", KEPT)


def test_a_fault_with_the_iwdg_running_enters_the_firmwares_handler_and_the_watchdog_resets(tmp_path):
    """As the chip does: the fault is the firmware's handler's, and the watchdog's reset its
    recovery (ST's IWDG_Example); the fault is a warning naming it, not the end of the run."""
    from hilbench.devices.f446.rules import RuleChecker

    rules = RuleChecker()
    board, result = run_hal(build_hal_elf(tmp_path, FAULT_UNDER_IWDG_MAIN, ("iwdg",)), 1, rules=rules)
    assert result == 1, f"the firmware reported {result}"
    assert board.resets == 1
    assert any("BusFault" in w and "taken by the firmware's" in w and "main" in w for w in rules.warnings), rules.warnings


def test_a_fault_with_no_watchdog_still_ends_the_run(tmp_path):
    import pytest

    from hilbench.devices.f446.system import FirmwareFault

    main = FAULT_UNDER_IWDG_MAIN.replace("if (HAL_IWDG_Init(&hiwdg) != HAL_OK) report(2);", "")
    with pytest.raises(FirmwareFault, match=r"0xa0001000"):
        run_hal(build_hal_elf(tmp_path, main, ("iwdg",)), 1)
