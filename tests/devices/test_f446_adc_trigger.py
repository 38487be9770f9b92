"""ADC1's regular group started by a timer's TRGO (CR2.EXTEN/EXTSEL) on the emulated STM32F446: a
HAL program with TIM3's update as TRGO at 1 kHz and the EOC interrupt converts once per period, at
the period; an external trigger the model does not have stops the run naming it."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

pytest.importorskip("unicorn")

from tests.support.f446_programs import needs_arm_gcc   # noqa: E402

# The HAL programs' builder is the periphery benchmark's too (tools/bench_f446_periph.py).
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from f446_hal import HalRun, hal_elf   # noqa: E402

pytestmark = needs_arm_gcc

HSI_HZ = 16_000_000

ADC_ON_TRGO = r"""
ADC_HandleTypeDef hadc; TIM_HandleTypeDef htim3;
volatile uint32_t conversions, at[8], cnt_at[8], value;
void ADC_IRQHandler(void) { HAL_ADC_IRQHandler(&hadc); }
void HAL_ADC_ConvCpltCallback(ADC_HandleTypeDef *h)
{
    if (conversions < 8) { at[conversions] = DWT->CYCCNT; cnt_at[conversions] = TIM3->CNT; }
    value = HAL_ADC_GetValue(h);
    conversions++;
}
int main(void)
{
    GPIO_InitTypeDef g = {0};
    ADC_ChannelConfTypeDef ch = {0};
    TIM_MasterConfigTypeDef master = {0};
    HAL_Init();
    CoreDebug->DEMCR |= CoreDebug_DEMCR_TRCENA_Msk; DWT->CYCCNT = 0; DWT->CTRL |= DWT_CTRL_CYCCNTENA_Msk;
    __HAL_RCC_GPIOA_CLK_ENABLE(); __HAL_RCC_ADC1_CLK_ENABLE(); __HAL_RCC_TIM3_CLK_ENABLE();
    g.Pin = GPIO_PIN_0; g.Mode = GPIO_MODE_ANALOG; HAL_GPIO_Init(GPIOA, &g);
    htim3.Instance = TIM3; htim3.Init.Prescaler = 15; htim3.Init.Period = PERIOD;   /* 1 MHz counter */
    htim3.Init.CounterMode = TIM_COUNTERMODE_UP;
    if (HAL_TIM_Base_Init(&htim3) != HAL_OK) Error_Handler();
    master.MasterOutputTrigger = TIM_TRGO_UPDATE; master.MasterSlaveMode = TIM_MASTERSLAVEMODE_DISABLE;
    if (HAL_TIMEx_MasterConfigSynchronization(&htim3, &master) != HAL_OK) Error_Handler();
    hadc.Instance = ADC1; hadc.Init.ClockPrescaler = ADC_CLOCK_SYNC_PCLK_DIV2;
    hadc.Init.Resolution = ADC_RESOLUTION_12B; hadc.Init.ScanConvMode = DISABLE;
    hadc.Init.ContinuousConvMode = DISABLE; hadc.Init.DiscontinuousConvMode = DISABLE;
    hadc.Init.ExternalTrigConvEdge = ADC_EXTERNALTRIGCONVEDGE_RISING; hadc.Init.ExternalTrigConv = TRIGGER;
    hadc.Init.DataAlign = ADC_DATAALIGN_RIGHT; hadc.Init.NbrOfConversion = 1;
    hadc.Init.DMAContinuousRequests = DISABLE; hadc.Init.EOCSelection = ADC_EOC_SINGLE_CONV;
    if (HAL_ADC_Init(&hadc) != HAL_OK) Error_Handler();
    ch.Channel = ADC_CHANNEL_0; ch.Rank = 1; ch.SamplingTime = ADC_SAMPLETIME_56CYCLES;
    if (HAL_ADC_ConfigChannel(&hadc, &ch) != HAL_OK) Error_Handler();
    HAL_NVIC_SetPriority(ADC_IRQn, 0, 0); HAL_NVIC_EnableIRQ(ADC_IRQn);
    if (HAL_ADC_Start_IT(&hadc) != HAL_OK) Error_Handler();
#ifdef USE_CC1
    {
        TIM_OC_InitTypeDef oc = {0};
        oc.OCMode = TIM_OCMODE_PWM1; oc.Pulse = 500; oc.OCPolarity = TIM_OCPOLARITY_HIGH;
        if (HAL_TIM_PWM_ConfigChannel(&htim3, &oc, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
        if (HAL_TIM_PWM_Start(&htim3, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    }
#endif
    if (HAL_TIM_Base_Start(&htim3) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def program(period: int = 999, trigger: str = "ADC_EXTERNALTRIGCONV_T3_TRGO") -> str:
    return f"#define PERIOD {period}\n#define TRIGGER {trigger}\n" + ADC_ON_TRGO


def test_adc_converts_once_per_tim3_trgo_at_the_timer_period(tmp_path):
    run = HalRun(hal_elf(tmp_path, program()))
    run.board.set_inputs(0, 2.0, False)
    run.run(0.05)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    # 50 ms at a 1 kHz TRGO (less the start-up before the timer runs)
    assert 47 <= run.word("conversions") <= 50
    at = run.words("at", 8)
    assert {b - a for a, b in zip(at, at[1:])} == {HSI_HZ // 1000}   # one per period, on the period
    assert all(8 <= cnt <= 20 for cnt in run.words("cnt_at", 8))      # 8.5 us after the update
    assert run.word("value") == round(2.0 / 3.3 * 4095)


def test_a_faster_trgo_gives_proportionally_more_conversions(tmp_path):
    run = HalRun(hal_elf(tmp_path, program(period=99))).run(0.02)   # 10 kHz
    at = run.words("at", 8)
    assert {b - a for a, b in zip(at, at[1:])} == {HSI_HZ // 10_000}
    assert 195 <= run.word("conversions") <= 200


def test_adc_on_a_compare_event_converts_at_cnt_equal_ccr1(tmp_path):
    run = HalRun(hal_elf(tmp_path, "#define USE_CC1 1\n" + program(trigger="ADC_EXTERNALTRIGCONV_T3_CC1")))
    run.run(0.02)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    at = run.words("at", 8)
    assert {b - a for a, b in zip(at, at[1:])} == {HSI_HZ // 1000}
    # the conversion ends (56 + 12) ADC clocks at 8 MHz = 8.5 us after CNT reached CCR1 = 500 (1 us a count)
    assert all(508 <= cnt <= 520 for cnt in run.words("cnt_at", 8)), run.words("cnt_at", 8)
    assert 18 <= run.word("conversions") <= 20


def test_an_external_trigger_the_model_does_not_have_stops_the_run_naming_it(tmp_path):
    from hilbench.devices.f446.rules import UnmodelledAccess
    run = HalRun(hal_elf(tmp_path, program(trigger="ADC_EXTERNALTRIGCONV_Ext_IT11")))
    with pytest.raises(UnmodelledAccess, match=r"ADC1_CR2.EXTSEL = 15 \(EXTI11\) at PC 0x0800[0-9a-f]+ \(HAL_ADC_Start_IT\)"):
        run.run(0.01)


def test_injected_channels_convert_on_jswstart_into_jdr_less_their_offsets(tmp_path):
    from tests.support.f446_programs import build_elf

    from hilbench.devices.f446.board import Board
    from hilbench.devices.f446.elf import load_elf
    from hilbench.devices.f446.rules import RuleChecker
    board = Board(load_elf(build_elf(tmp_path, "reset:\n  b reset\n")), rules=RuleChecker())

    def w(addr: int, value: int) -> None:
        board.bus.write(addr - 0x4000_0000, 4, value)

    def r(addr: int) -> int:
        return board.bus.read(addr - 0x4000_0000, 4)

    adc = 0x4001_2000
    w(0x4002_3844, 1 << 8)                    # RCC_APB2ENR.ADC1EN
    w(0x4001_2304, 1 << 16)                   # ADCCLK = 16 MHz / 4
    w(adc + 0x04, 1 << 7)                     # CR1.JEOCIE
    w(adc + 0x38, 1 << 20 | 0 << 10 | 4 << 15)   # JL = 1: JSQ3 = IN0, JSQ4 = IN4
    w(adc + 0x18, 100)                        # JOFR2 (rank 2)
    w(adc + 0x08, 1)                          # ADON
    board.cycles += 1000
    board.set_inputs(0, 1.65, False)
    w(adc + 0x08, 1 | 1 << 22)                # JSWSTART
    board.cycles += 2 * (3 + 12) * 4 - 1
    board.events.fire_due(board.cycles)
    assert not r(adc) & 1 << 2                # JEOC not yet: two conversions of 15 ADC clocks
    board.cycles += 1
    board.events.fire_due(board.cycles)
    assert r(adc) & 1 << 2 and board.nvic.st.levels[0] >> 18 & 1   # JEOC and the ADC line
    assert r(adc + 0x3C) == round(1.65 / 3.3 * 4095)              # JDR1: IN0
    assert r(adc + 0x40) == (0 - 100) & 0xFFFF                    # JDR2: IN4 (0 V) less 100, sign-extended
    assert board.rules.warnings == []
