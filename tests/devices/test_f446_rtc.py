"""The RTC on the emulated F446 with ST's HAL: LSE on (its wait ends, no hang), RTC clocked by
LSE, calendar set, alarm A and the wakeup timer by interrupt (EXTI lines 17 and 22), the calendar
counting over midnight into a leap day, the backup registers; and the backup domain's write
protection (PWR_CR.DBP, RTC_WPR) said as a warning."""

from __future__ import annotations

from tests.support.f446_hal_programs import build_hal_elf, needs_arm_gcc, run_hal

pytestmark = needs_arm_gcc

MAIN = r"""
RTC_HandleTypeDef hrtc;
volatile int alarms, wakeups;
void HAL_RTC_AlarmAEventCallback(RTC_HandleTypeDef *h) { alarms++; }
void HAL_RTCEx_WakeUpTimerEventCallback(RTC_HandleTypeDef *h) { wakeups++; }
void RTC_Alarm_IRQHandler(void) { HAL_RTC_AlarmIRQHandler(&hrtc); }
void RTC_WKUP_IRQHandler(void) { HAL_RTCEx_WakeUpTimerIRQHandler(&hrtc); }
int main(void) {
  HAL_Init();
  RCC_OscInitTypeDef osc = {0};
  osc.OscillatorType = RCC_OSCILLATORTYPE_LSE;
  osc.LSEState = RCC_LSE_ON;
  osc.PLL.PLLState = RCC_PLL_NONE;
  if (HAL_RCC_OscConfig(&osc) != HAL_OK) report(2);
  RCC_PeriphCLKInitTypeDef pclk = {0};
  pclk.PeriphClockSelection = RCC_PERIPHCLK_RTC;
  pclk.RTCClockSelection = RCC_RTCCLKSOURCE_LSE;
  if (HAL_RCCEx_PeriphCLKConfig(&pclk) != HAL_OK) report(3);
  __HAL_RCC_RTC_ENABLE();
  hrtc.Instance = RTC;
  hrtc.Init.HourFormat = RTC_HOURFORMAT_24;
  hrtc.Init.AsynchPrediv = 127;
  hrtc.Init.SynchPrediv = 255;
  hrtc.Init.OutPut = RTC_OUTPUT_DISABLE;
  if (HAL_RTC_Init(&hrtc) != HAL_OK) report(4);
  RTC_TimeTypeDef t = {0}; RTC_DateTypeDef d = {0};
  t.Hours = 23; t.Minutes = 59; t.Seconds = 58;
  if (HAL_RTC_SetTime(&hrtc, &t, RTC_FORMAT_BIN) != HAL_OK) report(5);
  d.Year = 24; d.Month = 2; d.Date = 28; d.WeekDay = RTC_WEEKDAY_WEDNESDAY;
  if (HAL_RTC_SetDate(&hrtc, &d, RTC_FORMAT_BIN) != HAL_OK) report(6);
  RTC_AlarmTypeDef a = {0};
  a.AlarmTime.Hours = 0; a.AlarmTime.Minutes = 0; a.AlarmTime.Seconds = 3;
  a.AlarmMask = RTC_ALARMMASK_DATEWEEKDAY;
  a.AlarmSubSecondMask = RTC_ALARMSUBSECONDMASK_ALL;
  a.Alarm = RTC_ALARM_A;
  a.AlarmDateWeekDay = 1;
  a.AlarmDateWeekDaySel = RTC_ALARMDATEWEEKDAYSEL_DATE;
  if (HAL_RTC_SetAlarm_IT(&hrtc, &a, RTC_FORMAT_BIN) != HAL_OK) report(7);
  if (HAL_RTCEx_SetWakeUpTimer_IT(&hrtc, 0, RTC_WAKEUPCLOCK_CK_SPRE_16BITS) != HAL_OK) report(8);
  HAL_NVIC_SetPriority(RTC_Alarm_IRQn, 0, 0); HAL_NVIC_EnableIRQ(RTC_Alarm_IRQn);
  HAL_NVIC_SetPriority(RTC_WKUP_IRQn, 0, 0); HAL_NVIC_EnableIRQ(RTC_WKUP_IRQn);
  uint32_t start = HAL_GetTick();
  while (!alarms) { if (HAL_GetTick() - start > 10000) report(9); }
  HAL_RTC_GetTime(&hrtc, &t, RTC_FORMAT_BIN);
  HAL_RTC_GetDate(&hrtc, &d, RTC_FORMAT_BIN);
  if (t.Hours != 0 || t.Minutes != 0 || t.Seconds != 3) report(10);
  if (d.Year != 24 || d.Month != 2 || d.Date != 29 || d.WeekDay != RTC_WEEKDAY_THURSDAY) report(11);
  if (wakeups < 4 || wakeups > 6) report(12);
  HAL_PWR_EnableBkUpAccess();
  HAL_RTCEx_BKUPWrite(&hrtc, RTC_BKP_DR5, 0xC0FFEE);
  if (HAL_RTCEx_BKUPRead(&hrtc, RTC_BKP_DR5) != 0xC0FFEE) report(13);
  report(1);
}
"""


def test_hal_rtc_calendar_alarm_and_wakeup_timer(tmp_path):
    elf = build_hal_elf(tmp_path, MAIN, ("rtc",))
    board, result = run_hal(elf, 8)
    assert result == 1, f"the firmware reported {result} (see MAIN's report codes)"
    # 0.1 s of LSE start-up, then 5 s from 23:59:58 to the alarm at 00:00:03
    assert 5.0 < board.cycles / 16e6 < 5.3
    assert board.rules.warnings == []


PROTECT = r"""
int main(void) {
  __HAL_RCC_PWR_CLK_ENABLE();
  RTC->BKP0R = 0x1234;                    /* DBP = 0: ignored */
  uint32_t before = RTC->BKP0R;
  PWR->CR |= PWR_CR_DBP;
  RTC->BKP0R = 0x1234;
  RTC->PRER = 0x00010001;                 /* WPR locked: ignored */
  report(before == 0 && RTC->BKP0R == 0x1234 && RTC->PRER == 0x007F00FF ? 1 : 2);
}
"""


def test_backup_domain_writes_need_dbp_and_the_wpr_key(tmp_path):
    board, result = run_hal(build_hal_elf(tmp_path, PROTECT), 0.1)
    assert result == 1
    text = " ".join(board.rules.warnings)
    assert "RTC_BKP0R written with PWR_CR.DBP = 0" in text and "(main)" in text
    assert "RTC_PRER written while RTC_WPR is locked" in text


TAMPER = r"""
int main(void) {
  __HAL_RCC_PWR_CLK_ENABLE();
  PWR->CR |= PWR_CR_DBP;
  RTC->WPR = 0xCA; RTC->WPR = 0x53;
  RTC->CR |= RTC_CR_TSE;
  report(1);
}
"""


def test_an_unmodelled_rtc_feature_stops_the_run_naming_it(tmp_path):
    import pytest

    from hilbench.devices.f446.rules import UnmodelledAccess

    with pytest.raises(UnmodelledAccess, match=r"RTC_CR\.TSE \(time stamp\) at PC 0x[0-9a-f]+ \(main\)"):
        run_hal(build_hal_elf(tmp_path, TAMPER), 0.1)
