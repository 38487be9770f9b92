"""Timer capture/compare on the emulated STM32F446, by small programs on ST's HAL (built in the
test): a PWM on TIM3 CH3 (PB0) with its duty on the pin, an output-compare toggle on TIM2 CH1
(PA5, the NUCLEO's LED2) with its CC1 interrupt, and input capture of a known edge on TIM4 CH1
(PB6). The pins are driven through their alternate functions (GPIO MODER/AFR)."""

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
US = HSI_HZ // 1_000_000

PWM = r"""
TIM_HandleTypeDef htim3;
int main(void)
{
    GPIO_InitTypeDef g = {0};
    TIM_OC_InitTypeDef oc = {0};
    HAL_Init();
    __HAL_RCC_GPIOB_CLK_ENABLE(); __HAL_RCC_TIM3_CLK_ENABLE();
    g.Pin = GPIO_PIN_0; g.Mode = GPIO_MODE_AF_PP; g.Alternate = GPIO_AF2_TIM3; HAL_GPIO_Init(GPIOB, &g);
    htim3.Instance = TIM3; htim3.Init.Prescaler = 15; htim3.Init.Period = 999;   /* 1 MHz counter, 1 kHz PWM */
    htim3.Init.CounterMode = TIM_COUNTERMODE_UP; htim3.Init.AutoReloadPreload = TIM_AUTORELOAD_PRELOAD_ENABLE;
    if (HAL_TIM_PWM_Init(&htim3) != HAL_OK) Error_Handler();
    oc.OCMode = MODE; oc.Pulse = PULSE; oc.OCPolarity = POLARITY;
    if (HAL_TIM_PWM_ConfigChannel(&htim3, &oc, TIM_CHANNEL_3) != HAL_OK) Error_Handler();
    if (HAL_TIM_PWM_Start(&htim3, TIM_CHANNEL_3) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def pwm(mode: str = "TIM_OCMODE_PWM1", pulse: int = 250, polarity: str = "TIM_OCPOLARITY_HIGH") -> str:
    return f"#define MODE {mode}\n#define PULSE {pulse}\n#define POLARITY {polarity}\n" + PWM


def pin_high_fraction(run: HalRun, port: int, pin: int, periods: int, samples_per_period: int = 40) -> float:
    board = run.board
    step = 1000 * US // samples_per_period
    high = 0
    for _ in range(periods * samples_per_period):
        board.run_until(board.cycles + step)
        high += board.gpio[port].levels() >> pin & 1
    return high / (periods * samples_per_period)


@pytest.mark.parametrize(("mode", "polarity", "duty"), [("TIM_OCMODE_PWM1", "TIM_OCPOLARITY_HIGH", 0.25),
                                                        ("TIM_OCMODE_PWM2", "TIM_OCPOLARITY_HIGH", 0.75),
                                                        ("TIM_OCMODE_PWM1", "TIM_OCPOLARITY_LOW", 0.75)])
def test_a_pwm_channel_drives_its_pin_at_its_duty_and_frequency(tmp_path, mode, polarity, duty):
    run = HalRun(hal_elf(tmp_path, pwm(mode, 250, polarity))).run(0.002)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    gpiob = run.board.gpio[1]
    edges_before = gpiob.edges[0]
    assert pin_high_fraction(run, 1, 0, periods=10) == pytest.approx(duty, abs=0.03)
    assert gpiob.edges[0] - edges_before == 20                # two edges a period, 10 periods
    assert run.board.timers["TIM3"].toggles[2] > 20


def test_a_duty_of_zero_keeps_the_pin_low(tmp_path):
    run = HalRun(hal_elf(tmp_path, pwm(pulse=0))).run(0.002)
    edges = run.board.gpio[1].edges[0]
    assert pin_high_fraction(run, 1, 0, periods=3) == 0.0
    assert run.board.gpio[1].edges[0] == edges


OC_TOGGLE = r"""
TIM_HandleTypeDef htim2;
volatile uint32_t matches, at[6];
void TIM2_IRQHandler(void) { HAL_TIM_IRQHandler(&htim2); }
void HAL_TIM_OC_DelayElapsedCallback(TIM_HandleTypeDef *h)
{
    (void)h;
    if (matches < 6) at[matches] = DWT->CYCCNT;
    matches++;
}
int main(void)
{
    GPIO_InitTypeDef g = {0};
    TIM_OC_InitTypeDef oc = {0};
    HAL_Init();
    CoreDebug->DEMCR |= CoreDebug_DEMCR_TRCENA_Msk; DWT->CYCCNT = 0; DWT->CTRL |= DWT_CTRL_CYCCNTENA_Msk;
    __HAL_RCC_GPIOA_CLK_ENABLE(); __HAL_RCC_TIM2_CLK_ENABLE();
    g.Pin = GPIO_PIN_5; g.Mode = GPIO_MODE_AF_PP; g.Alternate = GPIO_AF1_TIM2; HAL_GPIO_Init(GPIOA, &g);
    htim2.Instance = TIM2; htim2.Init.Prescaler = 15; htim2.Init.Period = 999;
    htim2.Init.CounterMode = TIM_COUNTERMODE_UP;
    if (HAL_TIM_OC_Init(&htim2) != HAL_OK) Error_Handler();
    oc.OCMode = TIM_OCMODE_TOGGLE; oc.Pulse = 400; oc.OCPolarity = TIM_OCPOLARITY_HIGH;
    if (HAL_TIM_OC_ConfigChannel(&htim2, &oc, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    HAL_NVIC_SetPriority(TIM2_IRQn, 0, 0); HAL_NVIC_EnableIRQ(TIM2_IRQn);
    if (HAL_TIM_OC_Start_IT(&htim2, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def test_output_compare_toggle_flips_the_led_pin_each_match_with_its_interrupt(tmp_path):
    run = HalRun(hal_elf(tmp_path, OC_TOGGLE)).run(0.0205)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    at = run.words("at", 6)
    assert {b - a for a, b in zip(at, at[1:])} == {1000 * US}     # CNT = CCR1 once per 1 ms period
    matches = run.word("matches")
    assert matches in (20, 21)
    assert run.board.gpio[0].edges[5] == matches                   # each match toggles PA5
    assert bool(run.board.gpio[0].levels() >> 5 & 1) == bool(matches % 2)


INPUT_CAPTURE = r"""
TIM_HandleTypeDef htim4;
volatile uint32_t captures, captured;
void TIM4_IRQHandler(void) { HAL_TIM_IRQHandler(&htim4); }
void HAL_TIM_IC_CaptureCallback(TIM_HandleTypeDef *h)
{
    captured = HAL_TIM_ReadCapturedValue(h, TIM_CHANNEL_1);
    captures++;
}
int main(void)
{
    GPIO_InitTypeDef g = {0};
    TIM_IC_InitTypeDef ic = {0};
    HAL_Init();
    __HAL_RCC_GPIOB_CLK_ENABLE(); __HAL_RCC_TIM4_CLK_ENABLE();
    g.Pin = GPIO_PIN_6; g.Mode = GPIO_MODE_AF_PP; g.Pull = GPIO_NOPULL; g.Alternate = GPIO_AF2_TIM4;
    HAL_GPIO_Init(GPIOB, &g);
    htim4.Instance = TIM4; htim4.Init.Prescaler = 15; htim4.Init.Period = 0xFFFF;   /* 1 us a count */
    htim4.Init.CounterMode = TIM_COUNTERMODE_UP;
    if (HAL_TIM_IC_Init(&htim4) != HAL_OK) Error_Handler();
    ic.ICPolarity = TIM_ICPOLARITY_RISING; ic.ICSelection = TIM_ICSELECTION_DIRECTTI;
    ic.ICPrescaler = TIM_ICPSC_DIV1; ic.ICFilter = 0;
    if (HAL_TIM_IC_ConfigChannel(&htim4, &ic, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    HAL_NVIC_SetPriority(TIM4_IRQn, 0, 0); HAL_NVIC_EnableIRQ(TIM4_IRQn);
    if (HAL_TIM_IC_Start_IT(&htim4, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def test_input_capture_latches_the_counter_at_a_rising_edge_of_its_pin(tmp_path):
    run = HalRun(hal_elf(tmp_path, INPUT_CAPTURE)).run(0.003)
    board = run.board
    tim4, gpiob = board.timers["TIM4"], board.gpio[1]
    gpiob.set_bench(low=1 << 6)                 # the bench holds PB6 low, then lets it rise
    board.run_until(board.cycles + 1234)
    assert run.word("captures") == 0            # a falling edge is not captured
    expected = tim4.cnt_now()
    gpiob.set_bench(pull_up=1 << 6, low=0)
    board.run_until(board.cycles + 500)
    assert run.word("error_seen") == 0 and board.rules.warnings == []
    assert run.word("captures") == 1 and run.word("captured") == expected
    gpiob.set_bench(low=1 << 6)
    board.run_until(board.cycles + 2000 * US)
    gpiob.set_bench(low=0)
    board.run_until(board.cycles + 500)
    assert run.word("captures") == 2
    assert run.word("captured") - expected == pytest.approx(2000 + 31, abs=2)   # 2 ms and the 500 cycles on


CHAIN = r"""
TIM_HandleTypeDef htim3, htim4;
int main(void)
{
    TIM_MasterConfigTypeDef master = {0};
    TIM_SlaveConfigTypeDef slave = {0};
    HAL_Init();
    __HAL_RCC_TIM3_CLK_ENABLE(); __HAL_RCC_TIM4_CLK_ENABLE();
    htim3.Instance = TIM3; htim3.Init.Prescaler = 15; htim3.Init.Period = 99;   /* TRGO every 100 us */
    if (HAL_TIM_Base_Init(&htim3) != HAL_OK) Error_Handler();
    master.MasterOutputTrigger = TIM_TRGO_UPDATE; master.MasterSlaveMode = TIM_MASTERSLAVEMODE_ENABLE;
    if (HAL_TIMEx_MasterConfigSynchronization(&htim3, &master) != HAL_OK) Error_Handler();
    htim4.Instance = TIM4; htim4.Init.Prescaler = 0; htim4.Init.Period = 9;       /* counts TIM3's updates */
    if (HAL_TIM_Base_Init(&htim4) != HAL_OK) Error_Handler();
    slave.SlaveMode = SLAVE_MODE; slave.InputTrigger = TIM_TS_ITR2;                /* TIM4 ITR2 = TIM3 */
    if (HAL_TIM_SlaveConfigSynchro(&htim4, &slave) != HAL_OK) Error_Handler();
    if (START_SLAVE) HAL_TIM_Base_Start(&htim4);
    HAL_TIM_Base_Start(&htim3);
    for (;;) __WFI();
}
"""


def test_a_slave_in_external_clock_mode_counts_its_masters_trgo(tmp_path):
    run = HalRun(hal_elf(tmp_path, "#define SLAVE_MODE TIM_SLAVEMODE_EXTERNAL1\n#define START_SLAVE 1\n" + CHAIN))
    run.run(0.001)
    tim3, tim4 = run.board.timers["TIM3"], run.board.timers["TIM4"]
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    before = tim4.cnt_now()
    run.board.run_until(run.board.cycles + 7 * 100 * US)
    assert (tim4.cnt_now() - before) % 10 == 7            # one count per TIM3 update, wrapping at ARR 9
    assert tim4.value[0x10] & 1 and tim3.value[0x10] & 1   # the slave's own update (UIF) came


def test_a_slave_in_trigger_mode_starts_at_its_masters_first_trgo(tmp_path):
    run = HalRun(hal_elf(tmp_path, "#define SLAVE_MODE TIM_SLAVEMODE_TRIGGER\n#define START_SLAVE 0\n" + CHAIN))
    run.run(0.0005)
    tim4 = run.board.timers["TIM4"]
    assert tim4.enabled() and tim4.value[0x10] >> 6 & 1    # CEN set by the trigger, TIF
    assert run.board.rules.warnings == []


TIM1_PWM = r"""
TIM_HandleTypeDef htim1;
volatile uint32_t updates;
void TIM1_UP_TIM10_IRQHandler(void) { HAL_TIM_IRQHandler(&htim1); }
void HAL_TIM_PeriodElapsedCallback(TIM_HandleTypeDef *h) { (void)h; updates++; }
int main(void)
{
    GPIO_InitTypeDef g = {0};
    TIM_OC_InitTypeDef oc = {0};
    HAL_Init();
    __HAL_RCC_GPIOA_CLK_ENABLE(); __HAL_RCC_GPIOB_CLK_ENABLE(); __HAL_RCC_TIM1_CLK_ENABLE();
    g.Pin = GPIO_PIN_8; g.Mode = GPIO_MODE_AF_PP; g.Alternate = GPIO_AF1_TIM1; HAL_GPIO_Init(GPIOA, &g);   /* CH1 */
    g.Pin = GPIO_PIN_13; HAL_GPIO_Init(GPIOB, &g);                                                          /* CH1N */
    htim1.Instance = TIM1; htim1.Init.Prescaler = 15; htim1.Init.Period = 999;   /* 1 kHz PWM */
    htim1.Init.RepetitionCounter = 4;                                           /* an update every 5 periods */
    if (HAL_TIM_PWM_Init(&htim1) != HAL_OK) Error_Handler();
    oc.OCMode = TIM_OCMODE_PWM1; oc.Pulse = 300; oc.OCPolarity = TIM_OCPOLARITY_HIGH;
    oc.OCNPolarity = TIM_OCNPOLARITY_HIGH;
    if (HAL_TIM_PWM_ConfigChannel(&htim1, &oc, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    HAL_NVIC_SetPriority(TIM1_UP_TIM10_IRQn, 0, 0); HAL_NVIC_EnableIRQ(TIM1_UP_TIM10_IRQn);
    if (HAL_TIM_PWM_Start(&htim1, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    if (HAL_TIMEx_PWMN_Start(&htim1, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    if (HAL_TIM_Base_Start_IT(&htim1) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def test_tim1_pwm_drives_ch1_and_its_complement_with_moe_and_updates_every_rcr_plus_one(tmp_path):
    run = HalRun(hal_elf(tmp_path, TIM1_PWM)).run(0.002)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    board = run.board
    assert pin_high_fraction(run, 0, 8, periods=10) == pytest.approx(0.3, abs=0.03)   # CH1 on PA8
    assert pin_high_fraction(run, 1, 13, periods=10) == pytest.approx(0.7, abs=0.03)  # CH1N on PB13
    updates = run.word("updates")
    board.run_until(board.cycles + 50 * 1000 * US)
    assert run.word("updates") - updates == 10                 # 50 periods, RCR = 4: one update in 5
    board.timers["TIM1"].value[0x44] &= ~(1 << 15)             # MOE off (as a break would): no output
    assert board.timers["TIM1"].af_level("PA8", 1) is None


ONE_PULSE = r"""
TIM_HandleTypeDef htim3;
int main(void)
{
    GPIO_InitTypeDef g = {0};
    TIM_OnePulse_InitTypeDef op = {0};
    HAL_Init();
    __HAL_RCC_GPIOB_CLK_ENABLE(); __HAL_RCC_TIM3_CLK_ENABLE();
    g.Pin = GPIO_PIN_4 | GPIO_PIN_5; g.Mode = GPIO_MODE_AF_PP; g.Alternate = GPIO_AF2_TIM3;
    HAL_GPIO_Init(GPIOB, &g);                                                    /* CH1 out PB4, CH2 in PB5 */
    htim3.Instance = TIM3; htim3.Init.Prescaler = 15; htim3.Init.Period = 999;   /* 1 us a count */
    if (HAL_TIM_OnePulse_Init(&htim3, TIM_OPMODE_SINGLE) != HAL_OK) Error_Handler();
    op.OCMode = TIM_OCMODE_PWM2; op.Pulse = 300; op.OCPolarity = TIM_OCPOLARITY_HIGH;
    op.ICPolarity = TIM_ICPOLARITY_RISING; op.ICSelection = TIM_ICSELECTION_DIRECTTI;
    if (HAL_TIM_OnePulse_ConfigChannel(&htim3, &op, TIM_CHANNEL_1, TIM_CHANNEL_2) != HAL_OK) Error_Handler();
    if (HAL_TIM_OnePulse_Start(&htim3, TIM_CHANNEL_1) != HAL_OK) Error_Handler();
    for (;;) __WFI();                        /* the counter starts at a rising edge of PB5 (TI2FP2) */
}
"""


def test_one_pulse_mode_gives_one_pulse_a_delay_after_the_trigger_edge(tmp_path):
    run = HalRun(hal_elf(tmp_path, ONE_PULSE)).run(0.002)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    board = run.board
    gpiob, tim3 = board.gpio[1], board.timers["TIM3"]
    gpiob.set_bench(low=1 << 5)
    board.run_until(board.cycles + 1000)
    edges = gpiob.edges[4]                    # (PB4 reset: AF with a pull-up, NJTRST; low once CC1E drives it)
    assert not tim3.enabled() and not gpiob.levels() >> 4 & 1   # waiting for the trigger
    gpiob.set_bench(low=0, pull_up=1 << 5)                    # TI2FP2 rises: the counter starts
    edge = board.cycles
    board.run_until(edge + 299 * US)
    assert not gpiob.levels() >> 4 & 1                        # the delay: CNT < CCR1 = 300
    board.run_until(edge + 302 * US)
    assert gpiob.levels() >> 4 & 1                            # the pulse, PWM mode 2: CNT >= 300
    board.run_until(edge + 1100 * US)
    assert not gpiob.levels() >> 4 & 1 and gpiob.edges[4] - edges == 2   # it ended at the update
    assert not tim3.enabled()                                 # OPM: the counter stopped
