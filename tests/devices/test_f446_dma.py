"""DMA1/DMA2 on the emulated STM32F446, driven by small programs on ST's HAL (built in the test):
memory to memory with its TC interrupt, the ADC by DMA in circular mode (HT/TC callbacks), USART2
TX by DMA (the console text), USART2 ReceiveToIdle_DMA, and the DAC fed by DMA on TIM6's TRGO.
Data move per beat at the cycles they would, not all at once."""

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
CYCCNT_ON = """
    CoreDebug->DEMCR |= CoreDebug_DEMCR_TRCENA_Msk;
    DWT->CYCCNT = 0;
    DWT->CTRL |= DWT_CTRL_CYCCNTENA_Msk;
"""

M2M = r"""
DMA_HandleTypeDef hdma;
static const uint32_t src[64] = {
#define R(i) (0x01000193u * (i) + 0x811C9DC5u)
    R(0), R(1), R(2), R(3), R(4), R(5), R(6), R(7), R(8), R(9), R(10), R(11), R(12), R(13), R(14), R(15),
    R(16), R(17), R(18), R(19), R(20), R(21), R(22), R(23), R(24), R(25), R(26), R(27), R(28), R(29), R(30), R(31),
    R(32), R(33), R(34), R(35), R(36), R(37), R(38), R(39), R(40), R(41), R(42), R(43), R(44), R(45), R(46), R(47),
    R(48), R(49), R(50), R(51), R(52), R(53), R(54), R(55), R(56), R(57), R(58), R(59), R(60), R(61), R(62), R(63)};
uint32_t dst[64];
volatile uint32_t tc_count, start_cycle, tc_cycle, last_right_after_start;
void DMA2_Stream0_IRQHandler(void) { HAL_DMA_IRQHandler(&hdma); }
static void done(DMA_HandleTypeDef *h) { (void)h; tc_cycle = DWT->CYCCNT; tc_count++; }
int main(void)
{
    HAL_Init();
    __HAL_RCC_DMA2_CLK_ENABLE();
    hdma.Instance = DMA2_Stream0;
    hdma.Init.Channel = DMA_CHANNEL_0; hdma.Init.Direction = DMA_MEMORY_TO_MEMORY;
    hdma.Init.PeriphInc = DMA_PINC_ENABLE; hdma.Init.MemInc = DMA_MINC_ENABLE;
    hdma.Init.PeriphDataAlignment = DMA_PDATAALIGN_WORD; hdma.Init.MemDataAlignment = DMA_MDATAALIGN_WORD;
    hdma.Init.Mode = DMA_NORMAL; hdma.Init.Priority = DMA_PRIORITY_HIGH; hdma.Init.FIFOMode = DMA_FIFOMODE_ENABLE;
    hdma.Init.FIFOThreshold = DMA_FIFO_THRESHOLD_FULL; hdma.Init.MemBurst = DMA_MBURST_SINGLE;
    hdma.Init.PeriphBurst = DMA_PBURST_SINGLE;
    if (HAL_DMA_Init(&hdma) != HAL_OK) Error_Handler();
    HAL_DMA_RegisterCallback(&hdma, HAL_DMA_XFER_CPLT_CB_ID, done);
    HAL_NVIC_SetPriority(DMA2_Stream0_IRQn, 0, 0);
    HAL_NVIC_EnableIRQ(DMA2_Stream0_IRQn);
""" + CYCCNT_ON + r"""
    start_cycle = DWT->CYCCNT;
    if (HAL_DMA_Start_IT(&hdma, (uint32_t)src, (uint32_t)dst, 64) != HAL_OK) Error_Handler();
    last_right_after_start = dst[63];
    while (!tc_count) { }
    for (;;) __WFI();
}
"""


def test_memory_to_memory_copies_item_by_item_and_raises_tc(tmp_path):
    from hilbench.devices.f446.dma import M2M_ITEM_CYCLES
    run = HalRun(hal_elf(tmp_path, M2M)).run(0.005)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    expected = [(0x01000193 * i + 0x811C9DC5) & 0xFFFFFFFF for i in range(64)]
    assert run.words("dst", 64) == expected
    assert run.word("tc_count") == 1
    assert run.word("last_right_after_start") == 0          # the copy takes time: not all at once
    took = run.word("tc_cycle") - run.word("start_cycle")
    assert 64 * M2M_ITEM_CYCLES <= took < 64 * M2M_ITEM_CYCLES + 400


ADC_DMA = r"""
ADC_HandleTypeDef hadc; DMA_HandleTypeDef hdma_adc;
uint16_t samples[16];
volatile uint32_t halves, fulls;
void DMA2_Stream0_IRQHandler(void) { HAL_DMA_IRQHandler(&hdma_adc); }
void HAL_ADC_ConvHalfCpltCallback(ADC_HandleTypeDef *h) { (void)h; halves++; }
void HAL_ADC_ConvCpltCallback(ADC_HandleTypeDef *h) { (void)h; fulls++; }
int main(void)
{
    GPIO_InitTypeDef g = {0};
    ADC_ChannelConfTypeDef ch = {0};
    HAL_Init();
    __HAL_RCC_GPIOA_CLK_ENABLE(); __HAL_RCC_ADC1_CLK_ENABLE(); __HAL_RCC_DMA2_CLK_ENABLE();
    g.Pin = GPIO_PIN_0; g.Mode = GPIO_MODE_ANALOG; HAL_GPIO_Init(GPIOA, &g);
    hdma_adc.Instance = DMA2_Stream0; hdma_adc.Init.Channel = DMA_CHANNEL_0;
    hdma_adc.Init.Direction = DMA_PERIPH_TO_MEMORY; hdma_adc.Init.PeriphInc = DMA_PINC_DISABLE;
    hdma_adc.Init.MemInc = DMA_MINC_ENABLE; hdma_adc.Init.PeriphDataAlignment = DMA_PDATAALIGN_HALFWORD;
    hdma_adc.Init.MemDataAlignment = DMA_MDATAALIGN_HALFWORD; hdma_adc.Init.Mode = DMA_CIRCULAR;
    hdma_adc.Init.Priority = DMA_PRIORITY_HIGH; hdma_adc.Init.FIFOMode = DMA_FIFOMODE_DISABLE;
    if (HAL_DMA_Init(&hdma_adc) != HAL_OK) Error_Handler();
    __HAL_LINKDMA(&hadc, DMA_Handle, hdma_adc);
    HAL_NVIC_SetPriority(DMA2_Stream0_IRQn, 0, 0); HAL_NVIC_EnableIRQ(DMA2_Stream0_IRQn);
    hadc.Instance = ADC1; hadc.Init.ClockPrescaler = ADC_CLOCK_SYNC_PCLK_DIV4;
    hadc.Init.Resolution = ADC_RESOLUTION_12B; hadc.Init.ScanConvMode = DISABLE;
    hadc.Init.ContinuousConvMode = ENABLE; hadc.Init.DiscontinuousConvMode = DISABLE;
    hadc.Init.ExternalTrigConvEdge = ADC_EXTERNALTRIGCONVEDGE_NONE; hadc.Init.ExternalTrigConv = ADC_SOFTWARE_START;
    hadc.Init.DataAlign = ADC_DATAALIGN_RIGHT; hadc.Init.NbrOfConversion = 1;
    hadc.Init.DMAContinuousRequests = ENABLE; hadc.Init.EOCSelection = ADC_EOC_SINGLE_CONV;
    if (HAL_ADC_Init(&hadc) != HAL_OK) Error_Handler();
    ch.Channel = ADC_CHANNEL_0; ch.Rank = 1; ch.SamplingTime = ADC_SAMPLETIME_480CYCLES;
    if (HAL_ADC_ConfigChannel(&hadc, &ch) != HAL_OK) Error_Handler();
    if (HAL_ADC_Start_DMA(&hadc, (uint32_t *)samples, 16) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def test_adc_by_dma_in_circular_mode_fills_ram_and_calls_back_at_half_and_full(tmp_path):
    run = HalRun(hal_elf(tmp_path, ADC_DMA))
    run.board.set_inputs(0, 1.1, False)
    run.run(0.03)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    code = round(1.1 / 3.3 * 4095)
    assert run.words("samples", 16, size=2) == [code] * 16
    conversions = run.board.adc.conversions
    # 480 + 12 ADC clocks at PCLK2 / 4 = 4 MHz: 123 us a conversion, 16 a pass
    per_conversion_s = (480 + 12) * 4 / HSI_HZ
    assert conversions == pytest.approx(0.03 / per_conversion_s, abs=40)
    passes = run.board.dmas[1].streams[0].items // 16
    assert passes >= 10 and run.word("fulls") == passes
    assert run.word("halves") in (passes, passes + 1)


def test_adc_samples_follow_the_input_as_the_dma_moves_them(tmp_path):
    run = HalRun(hal_elf(tmp_path, ADC_DMA))
    run.board.set_inputs(0, 0.0, False)
    run.run(0.01)
    run.board.set_inputs(0, 3.3, False)
    run.run(0.001)   # 1 ms: about 8 of the 16 slots take the new value
    values = run.words("samples", 16, size=2)
    assert 4095 in values and 0 in values
    run.run(0.003)
    assert run.words("samples", 16, size=2) == [4095] * 16


UART_TX = r"""
DMA_HandleTypeDef hdma_tx;
static const char first[] = "hello from DMA\r\n";
static const char second[] = "again\r\n";
volatile uint32_t tx_done, start_cycle, done_cycle, busy_right_after;
void DMA1_Stream6_IRQHandler(void) { HAL_DMA_IRQHandler(&hdma_tx); }
void USART2_IRQHandler(void) { HAL_UART_IRQHandler(&huart2); }
void HAL_UART_TxCpltCallback(UART_HandleTypeDef *h) { (void)h; if (!tx_done) done_cycle = DWT->CYCCNT; tx_done++; }
int main(void)
{
    HAL_Init();
    console_init();
    __HAL_RCC_DMA1_CLK_ENABLE();
    hdma_tx.Instance = DMA1_Stream6; hdma_tx.Init.Channel = DMA_CHANNEL_4;
    hdma_tx.Init.Direction = DMA_MEMORY_TO_PERIPH; hdma_tx.Init.PeriphInc = DMA_PINC_DISABLE;
    hdma_tx.Init.MemInc = DMA_MINC_ENABLE; hdma_tx.Init.PeriphDataAlignment = DMA_PDATAALIGN_BYTE;
    hdma_tx.Init.MemDataAlignment = DMA_MDATAALIGN_BYTE; hdma_tx.Init.Mode = DMA_NORMAL;
    hdma_tx.Init.Priority = DMA_PRIORITY_LOW; hdma_tx.Init.FIFOMode = DMA_FIFOMODE_DISABLE;
    if (HAL_DMA_Init(&hdma_tx) != HAL_OK) Error_Handler();
    __HAL_LINKDMA(&huart2, hdmatx, hdma_tx);
    HAL_NVIC_SetPriority(DMA1_Stream6_IRQn, 1, 0); HAL_NVIC_EnableIRQ(DMA1_Stream6_IRQn);
    HAL_NVIC_SetPriority(USART2_IRQn, 1, 0); HAL_NVIC_EnableIRQ(USART2_IRQn);
""" + CYCCNT_ON + r"""
    start_cycle = DWT->CYCCNT;
    if (HAL_UART_Transmit_DMA(&huart2, (uint8_t *)first, sizeof first - 1) != HAL_OK) Error_Handler();
    busy_right_after = HAL_UART_Transmit_DMA(&huart2, (uint8_t *)second, 1) == HAL_BUSY;
    while (!tx_done) __WFI();
    if (HAL_UART_Transmit_DMA(&huart2, (uint8_t *)second, sizeof second - 1) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def test_usart_tx_by_dma_sends_the_text_at_the_baud_rate_and_calls_back(tmp_path):
    run = HalRun(hal_elf(tmp_path, UART_TX)).run(0.01)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    assert run.text() == "hello from DMA\r\nagain\r\n"
    assert run.word("tx_done") == 2 and run.word("busy_right_after") == 1
    char_cycles = 10 * HSI_HZ / (HSI_HZ / 139)              # BRR 139 at 16 MHz
    took = run.word("done_cycle") - run.word("start_cycle")
    assert 16 * char_cycles <= took < 17 * char_cycles       # the callback after the 16th stop bit


UART_RX_IDLE = r"""
DMA_HandleTypeDef hdma_rx;
uint8_t rx[64];
char line[64];
volatile uint32_t events, last_size, sizes[4];
void DMA1_Stream5_IRQHandler(void) { HAL_DMA_IRQHandler(&hdma_rx); }
void USART2_IRQHandler(void) { HAL_UART_IRQHandler(&huart2); }
void HAL_UARTEx_RxEventCallback(UART_HandleTypeDef *h, uint16_t size)
{
    (void)h;
    memcpy(line, rx, size); line[size] = 0;
    last_size = size;
    if (events < 4) sizes[events] = size;
    events++;
    HAL_UARTEx_ReceiveToIdle_DMA(&huart2, rx, sizeof rx);
    __HAL_DMA_DISABLE_IT(&hdma_rx, DMA_IT_HT);
}
int main(void)
{
    HAL_Init();
    console_init();
    __HAL_RCC_DMA1_CLK_ENABLE();
    hdma_rx.Instance = DMA1_Stream5; hdma_rx.Init.Channel = DMA_CHANNEL_4;
    hdma_rx.Init.Direction = DMA_PERIPH_TO_MEMORY; hdma_rx.Init.PeriphInc = DMA_PINC_DISABLE;
    hdma_rx.Init.MemInc = DMA_MINC_ENABLE; hdma_rx.Init.PeriphDataAlignment = DMA_PDATAALIGN_BYTE;
    hdma_rx.Init.MemDataAlignment = DMA_MDATAALIGN_BYTE; hdma_rx.Init.Mode = DMA_NORMAL;
    hdma_rx.Init.Priority = DMA_PRIORITY_LOW; hdma_rx.Init.FIFOMode = DMA_FIFOMODE_DISABLE;
    if (HAL_DMA_Init(&hdma_rx) != HAL_OK) Error_Handler();
    __HAL_LINKDMA(&huart2, hdmarx, hdma_rx);
    HAL_NVIC_SetPriority(DMA1_Stream5_IRQn, 1, 0); HAL_NVIC_EnableIRQ(DMA1_Stream5_IRQn);
    HAL_NVIC_SetPriority(USART2_IRQn, 1, 0); HAL_NVIC_EnableIRQ(USART2_IRQn);
    if (HAL_UARTEx_ReceiveToIdle_DMA(&huart2, rx, sizeof rx) != HAL_OK) Error_Handler();
    __HAL_DMA_DISABLE_IT(&hdma_rx, DMA_IT_HT);
    for (;;) __WFI();
}
"""


def test_usart_receive_to_idle_by_dma_returns_each_line_at_the_idle_frame(tmp_path):
    run = HalRun(hal_elf(tmp_path, UART_RX_IDLE)).run(0.003)
    usart = run.board.usarts["USART2"]
    char = usart.char_cycles()
    now = run.board.cycles
    usart.receive_block(now + char, char, b"MPC start\r")
    run.run(0.003)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    assert run.word("events") == 1 and run.word("last_size") == 10
    assert bytes(run.board.uc.mem_read(run.globals["line"], 10)) == b"MPC start\r"
    usart.receive_block(run.board.cycles + char, char, b"ab")
    run.run(0.002)
    assert run.words("sizes", 2) == [10, 2]
    assert bytes(run.board.uc.mem_read(run.globals["line"], 3)) == b"ab\0"


DAC_DMA = r"""
DAC_HandleTypeDef hdac; DMA_HandleTypeDef hdma_dac; TIM_HandleTypeDef htim6;
static const uint16_t wave[8] = {100, 600, 1100, 1600, 2100, 2600, 3100, 3600};
int main(void)
{
    GPIO_InitTypeDef g = {0};
    DAC_ChannelConfTypeDef ch = {0};
    TIM_MasterConfigTypeDef master = {0};
    HAL_Init();
    __HAL_RCC_GPIOA_CLK_ENABLE(); __HAL_RCC_DAC_CLK_ENABLE(); __HAL_RCC_DMA1_CLK_ENABLE(); __HAL_RCC_TIM6_CLK_ENABLE();
    g.Pin = GPIO_PIN_4; g.Mode = GPIO_MODE_ANALOG; HAL_GPIO_Init(GPIOA, &g);
    htim6.Instance = TIM6; htim6.Init.Prescaler = 15; htim6.Init.Period = 99;   /* 16 MHz / 16 / 100: 10 kHz */
    htim6.Init.CounterMode = TIM_COUNTERMODE_UP;
    if (HAL_TIM_Base_Init(&htim6) != HAL_OK) Error_Handler();
    master.MasterOutputTrigger = TIM_TRGO_UPDATE; master.MasterSlaveMode = TIM_MASTERSLAVEMODE_DISABLE;
    if (HAL_TIMEx_MasterConfigSynchronization(&htim6, &master) != HAL_OK) Error_Handler();
    hdma_dac.Instance = DMA1_Stream5; hdma_dac.Init.Channel = DMA_CHANNEL_7;
    hdma_dac.Init.Direction = DMA_MEMORY_TO_PERIPH; hdma_dac.Init.PeriphInc = DMA_PINC_DISABLE;
    hdma_dac.Init.MemInc = DMA_MINC_ENABLE; hdma_dac.Init.PeriphDataAlignment = DMA_PDATAALIGN_HALFWORD;
    hdma_dac.Init.MemDataAlignment = DMA_MDATAALIGN_HALFWORD; hdma_dac.Init.Mode = DMA_CIRCULAR;
    hdma_dac.Init.Priority = DMA_PRIORITY_HIGH; hdma_dac.Init.FIFOMode = DMA_FIFOMODE_DISABLE;
    if (HAL_DMA_Init(&hdma_dac) != HAL_OK) Error_Handler();
    hdac.Instance = DAC;
    if (HAL_DAC_Init(&hdac) != HAL_OK) Error_Handler();
    __HAL_LINKDMA(&hdac, DMA_Handle1, hdma_dac);
    ch.DAC_Trigger = DAC_TRIGGER_T6_TRGO; ch.DAC_OutputBuffer = DAC_OUTPUTBUFFER_ENABLE;
    if (HAL_DAC_ConfigChannel(&hdac, &ch, DAC_CHANNEL_1) != HAL_OK) Error_Handler();
    if (HAL_DAC_Start_DMA(&hdac, DAC_CHANNEL_1, (uint32_t *)wave, 8, DAC_ALIGN_12B_R) != HAL_OK) Error_Handler();
    if (HAL_TIM_Base_Start(&htim6) != HAL_OK) Error_Handler();
    for (;;) __WFI();
}
"""


def test_dac_by_dma_steps_through_the_table_at_each_tim6_trgo(tmp_path):
    run = HalRun(hal_elf(tmp_path, DAC_DMA)).run(0.002)
    assert run.word("error_seen") == 0 and run.board.rules.warnings == []
    board = run.board
    period = HSI_HZ // 10_000
    # sample DOR1 mid-way between two updates, 24 periods
    start = board.cycles + period - (board.cycles - board.timers["TIM6"].c0) % period + period // 2
    board.run_until(start)
    seen = []
    for k in range(24):
        board.run_until(start + k * period)
        seen.append(board.dac.value[0x2C])
    wave = [100, 600, 1100, 1600, 2100, 2600, 3100, 3600]
    first = wave.index(seen[0])
    assert seen == [wave[(first + k) % 8] for k in range(24)]
    assert board.dac.volts(0) == pytest.approx(seen[-1] / 4095 * 3.3)


def test_fifo_mode_packs_halfwords_into_words_and_writes_at_the_threshold(tmp_path):
    from tests.support.f446_programs import build_elf

    from hilbench.devices.f446.board import Board
    from hilbench.devices.f446.elf import load_elf
    from hilbench.devices.f446.rules import RuleChecker
    board = Board(load_elf(build_elf(tmp_path, "reset:\n  b reset\n")), rules=RuleChecker())

    def w(addr: int, value: int) -> None:
        board.bus.write(addr - 0x4000_0000, 4, value)

    def r(addr: int) -> int:
        return board.bus.read(addr - 0x4000_0000, 4)

    adc, s0, dest = 0x4001_2000, 0x4002_6410, 0x2000_1000
    w(0x4002_3830, 1 << 22)                   # RCC_AHB1ENR.DMA2EN
    w(0x4002_3844, 1 << 8)                    # RCC_APB2ENR.ADC1EN
    w(s0 + 0x04, 8)                           # NDTR: 8 halfwords
    w(s0 + 0x08, adc + 0x4C)                  # PAR: ADC1_DR
    w(s0 + 0x0C, dest)                        # M0AR
    w(s0 + 0x14, 1 << 2 | 1)                  # FCR: DMDIS (FIFO mode), FTH = 1/2 (8 bytes)
    w(s0, 1 << 16 | 2 << 13 | 1 << 11 | 1 << 10 | 1)   # PL, MSIZE word, PSIZE halfword, MINC, EN
    w(0x4001_2304, 1 << 16)                   # ADCCLK = 16 MHz / 4
    w(adc + 0x08, 1)                          # ADON
    board.cycles += 1000
    board.set_inputs(0, 3.3, False)
    w(adc + 0x08, 1 | 1 << 1 | 1 << 8 | 1 << 9 | 1 << 30)   # CONT, DMA, DDS, SWSTART
    per_conversion = (3 + 12) * 4

    def after(conversions: int) -> None:
        for _ in range(conversions):          # each conversion is scheduled when the one before ends
            board.cycles += per_conversion
            board.events.fire_due(board.cycles)
        board.cycles += 8                     # the DMA's latency
        board.events.fire_due(board.cycles)

    after(3)
    assert bytes(board.uc.mem_read(dest, 8)) == bytes(8)          # 6 bytes in the FIFO, below the threshold
    assert r(s0 + 0x14) >> 3 & 7 == 0b001 and r(s0 + 0x04) == 5   # FS: 1/4..1/2 full; 5 items left
    after(1)
    assert bytes(board.uc.mem_read(dest, 8)) == (0x0FFF0FFF).to_bytes(4, "little") * 2   # packed, two words
    assert r(s0 + 0x14) >> 3 & 7 == 0b100                          # FIFO empty
    after(4)
    assert r(s0) & 1 == 0 and r(0x4002_6400) & 1 << 5              # stream done: EN cleared, TCIF0
    assert board.rules.warnings == []
