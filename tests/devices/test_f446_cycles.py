"""The emulated F446's clock counts cycles as the Cortex-M4 spends them: hand-written kernels timed
with DWT CYCCNT against the TRM's figures (tools/f446_cycle_kernels.py), the flash wait states
FLASH_ACR sets with the ART accelerator on and off, CYCCNT read exactly in the middle of a
translation block, and CoreMark's own figure."""

from __future__ import annotations

import struct
import sys
from pathlib import Path

import pytest

pytest.importorskip("unicorn")

# The kernels are the cycle benchmark's (tools/bench_cycles.py): one definition for both.
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from f446_cycle_kernels import (ACR_0WS, ACR_ART_OFF_5WS, ACR_ART_ON_5WS, Kernel, build,  # noqa: E402
                                have_arm_gcc, kernels, measure, program)

from hilbench.devices.f446.board import Board   # noqa: E402
from hilbench.devices.f446.elf import load_elf   # noqa: E402

pytestmark = pytest.mark.skipif(not have_arm_gcc(), reason="arm-none-eabi-gcc missing")


@pytest.mark.parametrize("kernel", kernels(), ids=lambda k: k.name)
def test_a_kernel_takes_the_cycles_the_trm_gives_within_10_percent(tmp_path, kernel):
    cycles = measure(tmp_path, kernel)
    assert abs(cycles - kernel.trm_cycles) <= 0.10 * kernel.trm_cycles, \
        f"{kernel.name}: {cycles} cycles by CYCCNT, the TRM gives {kernel.trm_cycles:.0f}"


def test_a_divide_takes_longer_the_more_quotient_bits_it_produces(tmp_path):
    """SDIV/UDIV stop early (2-12 cycles): by the operands, read at run time."""
    def udiv(dividend: int, divisor: int) -> int:
        return measure(tmp_path, Kernel(f"udiv_{dividend}_{divisor}", "  udiv r2, r3, r4",
                                        0, setup=f"ldr r3, ={dividend}\n  ldr r4, ={divisor}"))
    figures = [udiv(n, d) for n, d in ((5, 9), (200, 3), (70_000, 3), (0xFFFF_FFFF, 1))]
    assert figures[0] == 2 and figures[-1] == 12
    assert figures == sorted(figures) and len(set(figures)) == 4
    assert udiv(1000, 0) == 2   # a divide by zero (no trap: CCR.DIV_0_TRP clear) ends at once


STRAIGHT_LINE = "\n".join(["  add r0, r0, #1"] * 64)   # 64 32-bit instructions: 16 flash lines


def _straight_line_loop(tmp: Path, acr: int, iterations: int = 4) -> int:
    body = "1:\n  subs r7, r7, #1\n" + STRAIGHT_LINE + "\n  bne 1b\n"
    return measure(tmp, Kernel(f"straight_{acr:x}", body, 0, setup=f"movs r7, #{iterations}", acr=acr))


def test_the_art_accelerator_hides_the_flash_wait_states_that_it_off_costs(tmp_path):
    trm = 4 * (1 + 64 + 1 + 2) - 2                          # SUBS, 64 ADDs, BNE taken (1 + P)
    zero_ws = _straight_line_loop(tmp_path, ACR_0WS)
    art_on = _straight_line_loop(tmp_path, ACR_ART_ON_5WS)
    art_off = _straight_line_loop(tmp_path, ACR_ART_OFF_5WS)
    assert zero_ws == trm                                   # no wait states, nothing to hide
    # ART off: every 128-bit line costs LATENCY (5) wait states, 16+ lines an iteration.
    assert art_off >= trm + 4 * 16 * 5
    # ART on: the first pass fills the instruction cache (the prefetch hides part of each miss);
    # the next three run at zero wait states.
    assert trm < art_on < trm + 16 * 5
    assert art_off > 2 * art_on - trm


def test_code_in_sram_does_not_see_the_flash_wait_states(tmp_path):
    """The same loop copied to SRAM and run there: LATENCY 5 with the ART off changes nothing."""
    def run_in_sram(acr: int) -> int:
        body = "1:\n  subs r7, r7, #1\n" + STRAIGHT_LINE + "\n  bne 1b\n"
        code = ("  adr r0, sram_fn\n  ldr r1, =0x20004000\n  adr r2, sram_fn_end\n  subs r2, r2, r0\n"
                "  lsrs r2, r2, #2\n"
                "4:\n  ldr r3, [r0], #4\n  str r3, [r1], #4\n  subs r2, r2, #1\n  bne 4b\n"
                "  dsb\n  isb\n  movs r7, #4\n  ldr r0, =0x20004001\n  blx r0\n  b 5f\n"
                f"  .p2align 2\nsram_fn:\n  ldr r5, [r11]\n{body}  ldr r6, [r11]\n  bx lr\n  .p2align 2\nsram_fn_end:\n5:\n")
        source = program("", acr=acr).replace("  ldr r11, =0xE0001004     @ DWT_CYCCNT\n  ldr r9, [r11]\n",
                                               "  ldr r11, =0xE0001004\n" + code)
        elf = build(tmp_path, f"sram_{acr:x}", source)
        board = Board(load_elf(elf))
        board.run_until(200_000)
        t0, t1 = board.uc.reg_read(_reg("r5")), board.uc.reg_read(_reg("r6"))
        return (t1 - t0) & 0xFFFF_FFFF
    trm = 2 + 4 * (1 + 64 + 1 + 2) - 2   # the first CYCCNT read (LDR 2), then the loop as in flash at 0 WS
    assert run_in_sram(ACR_ART_OFF_5WS) == run_in_sram(ACR_0WS) == run_in_sram(ACR_ART_ON_5WS) == trm


def _reg(name: str) -> int:
    from unicorn import arm_const
    return getattr(arm_const, f"UC_ARM_REG_{name.upper()}")


def test_cyccnt_read_in_the_middle_of_a_block_counts_the_instructions_before_it(tmp_path):
    """Three reads in one translation block (no branch between them): each sees the TRM cycles of
    the instructions before it, not the block's start or end."""
    body = ("\n".join(["  nop"] * 10) + "\n  ldr r8, [r11]\n" + "\n".join(["  mul r2, r3, r4"] * 5)
            + "\n  mla r2, r3, r4, r2\n  ldr r7, [r11]\n")
    source = program(body)
    elf = build(tmp_path, "midblock", source)
    board = Board(load_elf(elf))
    board.run_until(50_000)
    t0, t1, t2 = (board.uc.reg_read(_reg(r)) for r in ("r9", "r8", "r7"))
    (span,) = struct.unpack("<I", board.uc.mem_read(0x2000_0000, 4))   # the last read less the first
    t3 = t0 + span
    assert t1 - t0 == 2 + 10          # the first read (LDR 2: its base is the load just before), 10 NOPs
    assert t2 - t1 == 2 + 5 + 2       # the second read (LDR 2 after a NOP), 5 MUL, 1 MLA
    assert t3 - t2 == 2               # the third read (LDR 2 after MLA); the last pipelines behind it


def test_cyccnt_runs_with_the_board_clock_that_every_timer_counts(tmp_path):
    """Virtual time is cycles / HCLK: CYCCNT advances as the board's clock between CPU runs."""
    body = "1:\n  subs r7, r7, #1\n  mul r2, r3, r4\n  bne 1b\n"
    elf = build(tmp_path, "coherent", program(body, setup="ldr r7, =100000"))
    board = Board(load_elf(elf))
    dwt = board.scs.dwt
    board.run_until(50_000)
    c0, k0 = dwt.read_CYCCNT(), board.cycles
    board.run_until(150_000)
    assert dwt.read_CYCCNT() - c0 == board.cycles - k0 >= 100_000


def test_coremark_reports_a_trm_priced_figure_and_less_with_the_art_off(tmp_path):
    from coremark_f446 import build_coremark, run_coremark

    on = run_coremark(build_coremark(tmp_path, art=True, iterations=10))
    off = run_coremark(build_coremark(tmp_path, art=False, iterations=10))
    assert on.crcs_ok and off.crcs_ok
    # One cycle per instruction gave 3.39 CoreMark/MHz; the TRM-priced Cortex-M4 at 5 wait states
    # with the ART on gives 1.9-2.6 for STM32F4 parts with published compilers (docs/incoming/cycles.md).
    assert 1.9 <= on.coremark_per_mhz <= 2.8
    assert off.coremark_per_mhz < 0.7 * on.coremark_per_mhz


def test_a_flash_load_inside_an_it_block_leaves_no_it_state_behind(tmp_path):
    """The flash data-read hook (the wait states) matches a literal load inside an IT block; unicorn
    restores that instruction's IT state for the hook, and the next block must not decode as if it
    were still in the IT block (a conditional branch there is UNDEFINED: the HAL + FreeRTOS ELF
    faulted so)."""
    body = """
  movs r6, #0
  ldr r7, =1000
1:
  cmp r7, r7
  ite eq
  ldreq r1, =0x12345678      @ a literal in flash, inside the IT block
  movne r1, #0
  b 2f
2:
  cmp r1, #0
  beq 3f                     @ a conditional branch right after: not in any IT block
  adds r6, r6, #1
3:
  subs r7, r7, #1
  bne 1b
  ldr r0, =0x20000004
  str r6, [r0]
"""
    for acr in (ACR_0WS, ACR_ART_ON_5WS):
        elf = build(tmp_path, f"it_literal_{acr:x}", program(body, acr=acr))
        board = Board(load_elf(elf))
        board.run_until(200_000)   # a leaked IT state: a UsageFault (undefined instruction) here
        assert struct.unpack("<I", board.uc.mem_read(0x2000_0004, 4))[0] == 1000


def test_the_benchmarks_virtual_tlb_alias_sees_every_data_read_from_flash(tmp_path):
    """tools/bench_cycles.py's claim that flash data reads can be seen without a memory hook (which
    would put every load and store on unicorn's slow path): its alias counts what a hook counts."""
    from bench_cycles import build_probes, unicorn_alone
    from coremark_f446 import build_coremark

    elf = build_coremark(tmp_path, art=True, iterations=1)
    probes = build_probes(tmp_path)
    hooked = [0]
    unicorn_alone(elf, count_flash_reads=hooked)
    before = probes.probe_alias_reads()
    unicorn_alone(elf, probes=probes, flash_alias=True)
    assert hooked[0] > 100   # literal pools and CoreMark's constant tables
    assert probes.probe_alias_reads() - before == hooked[0]


def test_a_warning_names_the_exact_instruction_in_the_middle_of_a_block(tmp_path):
    """No memory hook keeps PC in step any more (it would slow every load and store): the MMIO
    regions' protection hook does, for a register access after other loads and stores of its block
    and after an access to the same page (so no TLB fill, which also restores PC, comes between)."""
    body = """  ldr r0, =0x20001000
  ldr r1, =0x4000042C      @ TIM3_ARR, its clock (RCC_APB1ENR bit 1) off
  ldr r2, =1234
  str r2, [r0]
  ldr r3, [r1, #-8]        @ TIM3_CNT first: the page is in unicorn's TLB after it
  str r3, [r0, #4]
.global poke
.type poke, %function
poke:
  str r2, [r1]
  ldr r3, [r0, #4]
  str r3, [r0, #8]"""
    elf = build(tmp_path, "poke", program(body))
    image = load_elf(elf)
    poke = next(addr for addr, name in image.symbols.items() if name == "poke") & ~1
    board = Board(image)
    board.run_until(100_000)
    warned = [m for m in board.rules.warnings if "TIM3_ARR write" in m]
    assert warned and f"PC {poke:#010x}" in warned[0], (hex(poke), warned)
