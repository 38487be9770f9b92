"""The review fixes of the board and shim firmwares (issue 13, item 8), checked on the ELFs.

Each test runs the real cross-built ELF's code under unicorn with a register-access trace
(tests/register_trace.py) and checks an RM0390 / datasheet rule on what the code did; each
failed on the code before its fix:

- shim: ADC clock PCLK2 / 2 = 42 MHz, over the 36 MHz maximum (ADCPRE never set);
- shim: the first conversion started right after ADON, without waiting t_STAB (3 us);
- shim: PLLR left at 0 (R < 2 is invalid);
- board: USART2's interrupt read DR only with RXNE set, so ORE with RXNE = 0 was never cleared
  and re-raised the interrupt forever;
- board: a line completed between the main loop's check and its WFI waited for the next
  interrupt (the check and the WFI now run with PRIMASK set).

The HAL + FreeRTOS application's init is traced too: its clock tree and the lab's wiring.
"""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

pytest.importorskip("unicorn", reason="unicorn (pip install 'hilbench[f446]') runs the ELFs' code")
if shutil.which("arm-none-eabi-gcc") is None:
    pytest.skip("arm-none-eabi-gcc not installed (Debian gcc-arm-none-eabi)", allow_module_level=True)

from hilbench.mcu.c_firmware import FIRMWARE_DIR  # noqa: E402
from register_trace import (  # noqa: E402
    RCC_CFGR,
    RCC_PLLCFGR,
    USART_SR_ORE,
    USART_SR_RXNE,
    RegisterTrace,
    apb1_hz,
    apb2_hz,
    sysclk_hz,
)

ADC_CCR, ADC1_CR2 = 0x4001_2304, 0x4001_2008
USART2_SR, USART2_DR = 0x4000_4400, 0x4000_4404
ADC_CLOCK_MAX_HZ = 36e6      # STM32F446 datasheet, ADC characteristics (VDDA >= 2.4 V)
T_STAB_S = 3e-6              # ADC power-up time, max


def build(*make_args: str):
    done = subprocess.run(["make", *make_args, f"PYTHON={sys.executable}"], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.fixture(scope="module")
def shim_elf(tmp_path_factory):
    out = tmp_path_factory.mktemp("shim")
    build("-C", str(FIRMWARE_DIR / "shim"), f"BUILD={out}", f"{out}/shim.elf")
    return out / "shim.elf"


@pytest.fixture(scope="module")
def board_elf(tmp_path_factory):
    out = tmp_path_factory.mktemp("board")
    build("-C", str(FIRMWARE_DIR), "arm", f"BUILD={out}")
    return out / "arm" / "firmware.elf"


@pytest.fixture(scope="module")
def hal_elf(tmp_path_factory):
    out = tmp_path_factory.mktemp("hal")
    build("-C", str(FIRMWARE_DIR), "hal", f"BUILD={out}")
    return out / "hal" / "firmware.elf"


@pytest.fixture(scope="module")
def shim_boot(shim_elf):
    trace = RegisterTrace(shim_elf)
    trace.run_from_reset_to_wfi()
    return trace


def first_swstart(trace: RegisterTrace):
    starts = [a for a in trace.writes(ADC1_CR2) if a.value & (1 << 30)]
    assert starts, "no ADC conversion started"
    return starts[0]


def clocks_at(trace: RegisterTrace, instruction: int) -> tuple[float, int]:
    """SYSCLK and RCC_CFGR as programmed before the given instruction."""
    pll = [a.value for a in trace.writes(RCC_PLLCFGR) if a.instruction <= instruction][-1]
    cfgr = [a.value for a in trace.writes(RCC_CFGR) if a.instruction <= instruction][-1]
    return sysclk_hz(pll), cfgr


def test_shim_runs_its_adc_at_most_at_36_mhz(shim_boot):
    start = first_swstart(shim_boot)
    sysclk, cfgr = clocks_at(shim_boot, start.instruction)
    ccr = ([a.value for a in shim_boot.writes(ADC_CCR) if a.instruction <= start.instruction] or [0])[-1]
    adc_hz = apb2_hz(sysclk, cfgr) / (2 * (((ccr >> 16) & 3) + 1))
    assert sysclk == 168e6 and apb2_hz(sysclk, cfgr) == 84e6
    assert adc_hz <= ADC_CLOCK_MAX_HZ, f"ADCCLK {adc_hz / 1e6:g} MHz"


def test_shim_waits_t_stab_between_adon_and_the_first_conversion(shim_boot):
    start = first_swstart(shim_boot)
    adon = [a for a in shim_boot.writes(ADC1_CR2) if a.value & 1][0]
    sysclk, _ = clocks_at(shim_boot, start.instruction)
    waited_s = (start.instruction - adon.instruction) / sysclk
    assert waited_s >= T_STAB_S, f"SWSTART {waited_s * 1e9:.0f} ns after ADON"


def test_shim_programs_a_valid_pllr(shim_boot):
    pll = shim_boot.writes(RCC_PLLCFGR)[-1].value
    assert (pll >> 28) & 7 >= 2, f"PLLCFGR {pll:#010x}: PLLR < 2 is invalid"
    assert sysclk_hz(pll) == 168e6


@pytest.fixture
def board(board_elf):
    trace = RegisterTrace(board_elf)
    trace.run_from_reset_to_wfi()
    return trace


def type_line(trace: RegisterTrace, text: bytes, overrun_at: int | None = None) -> None:
    """Bytes arriving on USART2, one interrupt each; at `overrun_at` the next byte was lost."""
    for k, byte in enumerate(text):
        sr = USART_SR_RXNE | (USART_SR_ORE if k == overrun_at else 0)
        trace.set_usart_sr("USART2", sr, dr=byte)
        trace.call("USART2_IRQHandler")


def test_board_usart2_interrupt_clears_an_overrun_without_rxne(board):
    # ORE with RXNE = 0 (the byte in DR was read between the flags): ORE raises the interrupt
    # (RXNEIE) until an SR read followed by a DR read clears it.
    board.set_usart_sr("USART2", USART_SR_ORE)
    before = len(board.accesses)
    board.call("USART2_IRQHandler")
    assert [a for a in board.accesses[before:] if not a.write and a.address == USART2_DR], \
        "the handler never read DR: ORE stays set and the interrupt re-enters forever"
    assert board.usart_sr_extra[USART2_SR] & USART_SR_ORE == 0


def test_board_drops_a_line_that_lost_a_byte_and_takes_the_next(board):
    type_line(board, b"MPC stop\r", overrun_at=2)
    assert board.read_ram("line_ready", 4) == b"\0\0\0\0"      # "MP?C stop" is not executed
    type_line(board, b"MPC stop\r")
    assert board.read_ram("line_ready", 4) != b"\0\0\0\0"
    assert board.read_ram("line_buf", 9) == b"MPC stop\0"


def test_board_main_loop_checks_for_a_line_and_sleeps_with_interrupts_masked(board_elf):
    # The check of line_ready and the WFI after it run with PRIMASK = 1: an interrupt that
    # completes a line in between stays pending and wakes the WFI (ARMv7-M: WFI wakes on a
    # pending interrupt whatever PRIMASK), and its handler runs at the cpsie after it.
    trace = RegisterTrace(board_elf)
    trace.watch_ram("line_ready")
    trace.run_from_reset_to_wfi()
    checks = trace.ram_reads["line_ready"]
    assert checks, "the main loop never looked at line_ready before sleeping"
    assert checks[-1][1] == 1 and trace.wfi_primask[0] == 1, \
        "check and WFI with interrupts enabled: a line completed in between is not seen until the next interrupt"
    # and nothing but the sleep happens between the last check and the WFI with interrupts on
    assert all(a.primask == 1 for a in trace.accesses if a.instruction >= checks[-1][0])


@pytest.fixture(scope="module")
def hal_init(hal_elf):
    trace = RegisterTrace(hal_elf)
    trace.run_from_reset_to("vTaskStartScheduler")
    return trace


def test_hal_application_programs_the_lab_clock_tree(hal_init):
    pll = hal_init.writes(RCC_PLLCFGR)[-1].value
    cfgr = hal_init.writes(RCC_CFGR)[-1].value
    sysclk = sysclk_hz(pll)
    assert sysclk == 168e6 and (pll >> 28) & 7 == 2 and (pll >> 24) & 15 == 7
    assert apb1_hz(sysclk, cfgr) == 42e6 and apb2_hz(sysclk, cfgr) == 84e6
    assert cfgr & 3 == 2                                            # SYSCLK from the PLL
    assert hal_init.writes(0x4002_3C00)[-1].value & 0xF == 5         # FLASH_ACR: 5 wait states
    ccr = hal_init.writes(ADC_CCR)[-1].value
    assert apb2_hz(sysclk, cfgr) / (2 * (((ccr >> 16) & 3) + 1)) <= ADC_CLOCK_MAX_HZ


def test_hal_application_wires_the_lab_pins(hal_init):
    last = {a.address: a.value for a in hal_init.accesses if a.write}
    moder, otyper, afrl = last[0x4002_0000], last[0x4002_0004], last[0x4002_0020]
    mode = {pin: (moder >> (2 * pin)) & 3 for pin in (0, 2, 3, 4, 6, 7, 12)}
    assert mode == {0: 3, 2: 2, 3: 2, 4: 3, 6: 2, 7: 2, 12: 1}        # analog, AF, output
    assert otyper >> 12 & 1                                         # PA12 open drain
    assert [(afrl >> (4 * pin)) & 15 for pin in (2, 3, 6, 7)] == [7, 7, 2, 2]   # USART2, TIM3
    assert last[0x4000_0408] & 7 == 3                               # TIM3 SMCR: encoder mode 3 (x4)
    assert last[0x4000_0400] & 1                                    # TIM3 counting
    assert last[0x4000_7400] & 1                                    # DAC channel 1 on
    assert round(42e6 / last[0x4000_4408]) == pytest.approx(115200, rel=0.01)   # USART2 BRR
    assert last[0x4000_440C] & (1 << 5)                             # RXNEIE: HAL_UART_Receive_IT armed
