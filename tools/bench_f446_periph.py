"""Benchmark: how fast interrupt- and DMA-driven HAL programs run on the emulated STM32F446.

Each program (small C files on ST's HAL, built as tools/f446_hal.py builds them) runs
for --seconds of virtual time (default 3); the table gives the wall time, its ratio to real time
and the interrupts taken. Programs: a TIM2 update interrupt at 1 kHz toggling PA5 with a
HAL_Delay loop in main, the ADC on TIM3's TRGO at 1 kHz with its EOC interrupt, the ADC in
continuous mode with its EOC interrupt (123 us a conversion), the ADC by DMA in circular mode,
a 1 kHz PWM on TIM3 CH3 with a HAL_Delay loop.

    .venv/bin/python tools/bench_f446_periph.py [--seconds 3] [--only NAME]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from f446_hal import HalRun, hal_elf  # noqa: E402  (tools/ is on the path: this script's folder)

TIMER_IT = r"""
TIM_HandleTypeDef htim2;
volatile uint32_t ticks, delays;
void TIM2_IRQHandler(void) { HAL_TIM_IRQHandler(&htim2); }
void HAL_TIM_PeriodElapsedCallback(TIM_HandleTypeDef *h) { (void)h; ticks++; HAL_GPIO_TogglePin(GPIOA, GPIO_PIN_5); }
int main(void)
{
    GPIO_InitTypeDef g = {0};
    HAL_Init();
    __HAL_RCC_GPIOA_CLK_ENABLE(); __HAL_RCC_TIM2_CLK_ENABLE();
    g.Pin = GPIO_PIN_5; g.Mode = GPIO_MODE_OUTPUT_PP; HAL_GPIO_Init(GPIOA, &g);
    htim2.Instance = TIM2; htim2.Init.Prescaler = 15; htim2.Init.Period = 999;
    htim2.Init.CounterMode = TIM_COUNTERMODE_UP;
    if (HAL_TIM_Base_Init(&htim2) != HAL_OK) Error_Handler();
    HAL_NVIC_SetPriority(TIM2_IRQn, 1, 0); HAL_NVIC_EnableIRQ(TIM2_IRQn);
    HAL_TIM_Base_Start_IT(&htim2);
    for (;;) { HAL_Delay(100); delays++; }
}
"""

ADC_COMMON = r"""
ADC_HandleTypeDef hadc; TIM_HandleTypeDef htim3; DMA_HandleTypeDef hdma;
volatile uint32_t conversions; uint16_t buf[64];
void ADC_IRQHandler(void) { HAL_ADC_IRQHandler(&hadc); }
void DMA2_Stream0_IRQHandler(void) { HAL_DMA_IRQHandler(&hdma); }
void HAL_ADC_ConvCpltCallback(ADC_HandleTypeDef *h) { (void)h; conversions++; }
int main(void)
{
    ADC_ChannelConfTypeDef ch = {0};
    TIM_MasterConfigTypeDef master = {0};
    HAL_Init();
    __HAL_RCC_ADC1_CLK_ENABLE(); __HAL_RCC_TIM3_CLK_ENABLE(); __HAL_RCC_DMA2_CLK_ENABLE();
    htim3.Instance = TIM3; htim3.Init.Prescaler = 15; htim3.Init.Period = 999;
    htim3.Init.CounterMode = TIM_COUNTERMODE_UP;
    HAL_TIM_Base_Init(&htim3);
    master.MasterOutputTrigger = TIM_TRGO_UPDATE; HAL_TIMEx_MasterConfigSynchronization(&htim3, &master);
    hadc.Instance = ADC1; hadc.Init.ClockPrescaler = ADC_CLOCK_SYNC_PCLK_DIV4;
    hadc.Init.Resolution = ADC_RESOLUTION_12B; hadc.Init.ContinuousConvMode = CONTINUOUS;
    hadc.Init.ExternalTrigConvEdge = EDGE; hadc.Init.ExternalTrigConv = TRIGGER;
    hadc.Init.DataAlign = ADC_DATAALIGN_RIGHT; hadc.Init.NbrOfConversion = 1;
    hadc.Init.DMAContinuousRequests = USE_DMA; hadc.Init.EOCSelection = ADC_EOC_SINGLE_CONV;
    if (HAL_ADC_Init(&hadc) != HAL_OK) Error_Handler();
    ch.Channel = ADC_CHANNEL_0; ch.Rank = 1; ch.SamplingTime = ADC_SAMPLETIME_480CYCLES;
    HAL_ADC_ConfigChannel(&hadc, &ch);
    HAL_NVIC_SetPriority(ADC_IRQn, 0, 0); HAL_NVIC_EnableIRQ(ADC_IRQn);
    if (USE_DMA) {
        hdma.Instance = DMA2_Stream0; hdma.Init.Channel = DMA_CHANNEL_0; hdma.Init.Direction = DMA_PERIPH_TO_MEMORY;
        hdma.Init.MemInc = DMA_MINC_ENABLE; hdma.Init.PeriphDataAlignment = DMA_PDATAALIGN_HALFWORD;
        hdma.Init.MemDataAlignment = DMA_MDATAALIGN_HALFWORD; hdma.Init.Mode = DMA_CIRCULAR;
        HAL_DMA_Init(&hdma); __HAL_LINKDMA(&hadc, DMA_Handle, hdma);
        HAL_NVIC_SetPriority(DMA2_Stream0_IRQn, 0, 0); HAL_NVIC_EnableIRQ(DMA2_Stream0_IRQn);
        HAL_ADC_Start_DMA(&hadc, (uint32_t *)buf, 64);
    } else {
        HAL_ADC_Start_IT(&hadc);
    }
    HAL_TIM_Base_Start(&htim3);
    for (;;) __WFI();
}
"""


def adc(trigger: str, continuous: bool, dma: bool) -> str:
    edge = "ADC_EXTERNALTRIGCONVEDGE_NONE" if trigger == "ADC_SOFTWARE_START" else "ADC_EXTERNALTRIGCONVEDGE_RISING"
    return (f"#define TRIGGER {trigger}\n#define EDGE {edge}\n#define CONTINUOUS {'ENABLE' if continuous else 'DISABLE'}\n"
            f"#define USE_DMA {int(dma)}\n" + ADC_COMMON)


PWM_DELAY = r"""
TIM_HandleTypeDef htim3;
volatile uint32_t delays;
int main(void)
{
    GPIO_InitTypeDef g = {0};
    TIM_OC_InitTypeDef oc = {0};
    HAL_Init();
    __HAL_RCC_GPIOB_CLK_ENABLE(); __HAL_RCC_TIM3_CLK_ENABLE();
    g.Pin = GPIO_PIN_0; g.Mode = GPIO_MODE_AF_PP; g.Alternate = GPIO_AF2_TIM3; HAL_GPIO_Init(GPIOB, &g);
    htim3.Instance = TIM3; htim3.Init.Prescaler = 15; htim3.Init.Period = 999;
    HAL_TIM_PWM_Init(&htim3);
    oc.OCMode = TIM_OCMODE_PWM1; oc.Pulse = 250; HAL_TIM_PWM_ConfigChannel(&htim3, &oc, TIM_CHANNEL_3);
    HAL_TIM_PWM_Start(&htim3, TIM_CHANNEL_3);
    for (;;) { HAL_Delay(100); delays++; }
}
"""

PROGRAMS = {
    "timer_it_hal_delay": TIMER_IT,
    "adc_trgo_eoc_it": adc("ADC_EXTERNALTRIGCONV_T3_TRGO", False, False),
    "adc_continuous_eoc_it": adc("ADC_SOFTWARE_START", True, False),
    "adc_continuous_dma": adc("ADC_SOFTWARE_START", True, True),
    "pwm_hal_delay": PWM_DELAY,
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="virtual time per program [s] (default 3)")
    parser.add_argument("--only", choices=sorted(PROGRAMS), help="run one program")
    args = parser.parse_args()
    print(f"{'program':24} {'virtual s':>9} {'wall s':>7} {'x real time':>11}  what it did")
    with tempfile.TemporaryDirectory() as tmp:
        for name, source in PROGRAMS.items():
            if args.only and name != args.only:
                continue
            out = Path(tmp) / name
            out.mkdir()
            run = HalRun(hal_elf(out, source, name))
            t0 = time.perf_counter()
            run.run(args.seconds)
            wall = time.perf_counter() - t0
            did = {k: run.word(k) for k in ("ticks", "delays", "conversions") if k in run.globals}
            print(f"{name:24} {run.seconds():9.2f} {wall:7.2f} {run.seconds() / wall:11.2f}  {did}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
