"""A student's own firmware as it is, on `--target f446`: the student-shaped projects of
firmware/student_shapes (CMSIS-RTOS2 through ARM's cmsis_os2.c, native FreeRTOS with and without
an idle hook, HAL_Delay with a TXE poll, printf of a float, ReceiveToIdle, ADC by DMA), built
here by `make -C firmware student-<shape>`, and small programs for the pathological cases.

- USART IDLE (RM0390 27.6.1): HAL_UARTEx_ReceiveToIdle_IT hears `MPC start` and the run passes;
- busy-wait and idle skipping: every idle-loop layout is skipped, with exactly the outcome of a
  run that skips nothing (the console bytes and the DAC writes at the same cycles);
- the ADC by DMA (DMA2 stream 0, circular) runs; an unmodelled register still stops the run at
  once naming it, its PC and function;
- a firmware writing DR without waiting for TXE is handled in the C hook, warned once with a count;
- rule warnings are bounded (the same one at the same PC once, with a count; a cap on distinct ones).
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("unicorn", reason="unicorn (pip install 'hilbench[f446]') runs the ELFs")

from unicorn.arm_const import UC_ARM_REG_R4  # noqa: E402

from tests.support.f446_programs import USART2_SETUP, build_elf, needs_arm_gcc  # noqa: E402

from hilbench.front.assemble import run_scenario  # noqa: E402
from hilbench.front.cli import main  # noqa: E402
from hilbench.config import load_config  # noqa: E402
from hilbench.devices.mcu.c_firmware import FIRMWARE_DIR  # noqa: E402
from hilbench.devices.f446.board import Board  # noqa: E402
from hilbench.devices.f446.elf import load_elf  # noqa: E402
from hilbench.devices.f446.rules import MAX_WARNINGS, RuleChecker, UnmodelledAccess  # noqa: E402
from hilbench.devices.f446.system import FirmwareFault  # noqa: E402
from hilbench.devices.f446.usart import IDLE, RXNE  # noqa: E402
from hilbench.record import MemoryRecorder  # noqa: E402

pytestmark = needs_arm_gcc

IDLE_SHAPES = ("native_idle", "native_idle_hook", "rtos2_idle", "rtos2_idle_hook", "txe_poll", "printf_float")
SHAPES = (*IDLE_SHAPES, "receive_to_idle", "adc_dma")
HCLK = 168_000_000
B_TAKEN_CYCLES = 3   # a taken B: 1 + P, the pipeline refill P = 2 (Cortex-M4 TRM, ARM DDI 0439, "Instruction timings")


@pytest.fixture(scope="module")
def shapes(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("student")
    done = subprocess.run(["make", "-s", "-j2", "-C", str(FIRMWARE_DIR), *(f"student-{s}" for s in SHAPES),
                           f"BUILD={out}", f"PYTHON={sys.executable}"], capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout + done.stderr
    return {s: out / "student" / s / "firmware.elf" for s in SHAPES}


@pytest.fixture(scope="module")
def config():
    return load_config(None)


def with_elf(config, elf: Path, **f446):
    return dataclasses.replace(config, f446=dataclasses.replace(config.f446, elf=str(elf), **f446))


# -- USART IDLE --

def test_receive_to_idle_hears_mpc_start_and_the_run_passes(shapes, config):
    result = run_scenario(with_elf(config, shapes["receive_to_idle"]), target="f446", duration_s=1.0)
    assert result.outcome.status == "completed", result.outcome.reason
    ran = next(c for c in result.verdict.checks if c.name == "controller_ran")
    assert ran.passed and ran.value >= 99


def test_idle_rises_one_frame_after_the_last_character_and_clears_by_sr_then_dr(tmp_path):
    code = "reset:\n" + USART2_SETUP + "done:\n  b done\n"
    board = Board(load_elf(build_elf(tmp_path, code)), rules=RuleChecker())
    board.run_until(2000)
    usart = board.console
    char = usart.char_cycles()
    first = board.cycles + char
    usart.receive_block(first, char, b"ab")          # two characters back to back, the last at first + char
    idle_frame_end = first + 2 * char                # one character time after the last stop bit
    # `done: b done` is all the CPU runs now, B_TAKEN_CYCLES an iteration: the clock stops at the
    # last iteration that ends before the idle frame does, where SR shows no IDLE yet.
    board.run_until(idle_frame_end - B_TAKEN_CYCLES)
    assert idle_frame_end - B_TAKEN_CYCLES <= board.cycles < idle_frame_end
    sr = board.bus.read(0x4400, 4)
    assert sr & RXNE and not sr & IDLE
    board.run_until(idle_frame_end)                  # the idle frame is complete
    assert board.bus.read(0x4400, 4) & IDLE
    board.bus.read(0x4404, 4)                        # SR (just read) then DR: IDLE clears
    assert not board.bus.read(0x4400, 4) & IDLE
    board.run_until(first + 10 * char)               # not again until a new character arrives
    assert not board.bus.read(0x4400, 4) & IDLE


def test_no_idle_between_characters_of_a_line(tmp_path):
    code = "reset:\n" + USART2_SETUP + "done:\n  b done\n"
    board = Board(load_elf(build_elf(tmp_path, code)), rules=RuleChecker())
    board.run_until(2000)
    usart = board.console
    char = usart.char_cycles()
    first = board.cycles + char
    usart.receive_block(first, char, b"MPC start\r")
    for i in range(9):                               # reading each character as it comes: no IDLE inside the line
        board.run_until(first + i * char)
        assert not board.bus.read(0x4400, 4) & IDLE
        board.bus.read(0x4404, 4)
    board.run_until(first + 10 * char)
    assert board.bus.read(0x4400, 4) & IDLE


# -- busy-wait and idle skipping --

def _run_typed(elf: Path, skip: bool, seconds: float = 0.2,
               ppb_fast: bool = True, adc_cache: bool = True) -> tuple[Board, bytes, list[tuple[int, float]], list[int]]:
    board = Board(load_elf(elf), rules=RuleChecker())
    board.hook_state.no_skip = int(not skip)
    board.hook_state.ppb_fast = int(ppb_fast)
    board.adc.cache_sr = adc_cache
    console: list[int] = []
    board.on_console = lambda byte: console.append(byte)
    sent: list[int] = []
    dac: list[tuple[int, float]] = []
    board.dac_written = lambda channel: dac.append((board.cycles, board.dac_volts()))
    board.run_until(round(0.03 * HCLK))
    char = board.console.char_cycles()
    board.console.receive_block(board.cycles + char, char, b"MPC start\r")
    board.run_until(round(seconds * HCLK))
    sent.append(board.cycles)
    return board, bytes(console), dac, sent


@pytest.mark.parametrize("shape", IDLE_SHAPES)
def test_each_idle_loop_layout_is_skipped_with_the_outcome_of_not_skipping(shapes, shape):
    fast, text, dac, _ = _run_typed(shapes[shape], skip=True)
    slow, text_slow, dac_slow, _ = _run_typed(shapes[shape], skip=False)
    assert b"MPC started" in text and b"MPC 10:" in text, text[:300]
    assert text == text_slow
    assert dac == dac_slow and len(dac) >= 15          # the task's DAC writes, at the same cycles
    assert slow.hook_state.ff_loops == 0
    st = fast.hook_state
    assert st.ff_loops > 100 and st.ff_cycles > 0.5 * st.cycles, (st.ff_loops, st.ff_cycles, st.cycles)
    assert fast.cycles == slow.cycles


def test_the_last_tick_of_a_blocking_printf_counts_though_it_is_still_printing_at_the_end(shapes, config):
    # printf_float's task is busy about 4.3 ms a tick (the float formatted, then sent blocking at
    # 115200); a 1 s run ends 3.5 ms after its 100th DAC write, with that tick's line still going out.
    result = run_scenario(with_elf(config, shapes["printf_float"]), target="f446", duration_s=1.0)
    ran = next(c for c in result.verdict.checks if c.name == "controller_ran")
    assert ran.passed and ran.value == 100, ran


@pytest.mark.parametrize("shape", ("native_idle_hook", "rtos2_idle_hook"))
def test_an_idle_hook_loop_is_skipped_again_within_three_iterations_of_each_wake(shapes, shape):
    # An interrupt or a task switch leaves the ART caches in another LRU order and some of the idle
    # loop's lines evicted: the first iteration back costs more than the loop's period, and the one
    # after it starts from another fetch state. The check looks again at once at each of those
    # visits instead of a watch period later, so each skip costs about one iteration after the
    # cut's remainder and one verified iteration (4 hook calls a skip when it looked later).
    from elftools.elf.elffile import ELFFile
    from unicorn import UC_HOOK_CODE

    with open(shapes[shape], "rb") as f:
        hook = next(s["st_value"] & ~1 for s in ELFFile(f).get_section_by_name(".symtab").iter_symbols()
                    if s.name == "vApplicationIdleHook")
    board = Board(load_elf(shapes[shape]), rules=RuleChecker())
    calls = [0]
    board.uc.hook_add(UC_HOOK_CODE, lambda uc, address, size, user: calls.__setitem__(0, calls[0] + 1),
                      begin=hook, end=hook)
    board.run_until(round(0.03 * HCLK))
    char = board.console.char_cycles()
    board.console.receive_block(board.cycles + char, char, b"MPC start\r")
    board.run_until(round(0.1 * HCLK))
    st = board.hook_state
    calls_before, skips_before = calls[0], st.ff_loops
    board.run_until(round(0.2 * HCLK))
    skips = st.ff_loops - skips_before
    assert skips > 300                                  # the kernel tick, the HAL tick, the console
    assert (calls[0] - calls_before) / skips < 3.5, (calls[0] - calls_before, skips)
    assert st.ff_cycles > 0.9 * st.cycles


@pytest.mark.parametrize("shape", ("rtos2_idle", "native_idle_hook", "receive_to_idle"))
def test_icsr_in_c_gives_the_outcome_of_the_python_model(shapes, shape):
    fast, text, dac, _ = _run_typed(shapes[shape], skip=True)
    slow, text_slow, dac_slow, _ = _run_typed(shapes[shape], skip=True, ppb_fast=False)
    assert b"MPC started" in text and b"MPC 10:" in text, text[:300]
    assert text == text_slow
    assert dac == dac_slow and len(dac) >= 15
    assert fast.cycles == slow.cycles
    assert fast.hook_state.ppb_fast_accesses > 100 and slow.hook_state.ppb_fast_accesses == 0


@pytest.mark.parametrize("shape", ("rtos2_idle", "txe_poll"))
def test_adc_sr_from_the_read_cache_gives_the_outcome_of_the_python_model(shapes, shape):
    fast, text, dac, _ = _run_typed(shapes[shape], skip=True)
    slow, text_slow, dac_slow, _ = _run_typed(shapes[shape], skip=True, adc_cache=False)
    assert b"MPC 10:" in text, text[:300]
    assert text == text_slow
    assert dac == dac_slow and len(dac) >= 15
    assert fast.cycles == slow.cycles
    # A cached SR poll in every control tick but the first, whose conversion the Python model starts.
    assert fast.wires.cached_reads >= slow.wires.cached_reads + len(dac) - 1


def test_icsr_read_and_write_in_c_match_the_scb_model(tmp_path):
    """Random exception states: hb_icsr_read is SCB.read_ICSR, hb_icsr_write does what write_ICSR does."""
    import ctypes
    import random

    from hilbench.devices.f446.native import library

    lib = library()
    code = "reset:\ndone:\n  b done\n"
    board = Board(load_elf(build_elf(tmp_path, code)), rules=RuleChecker())
    st, scb, model = board.hook_state, board.scs.scb, board.nvic
    rng = random.Random(446)
    write_bits = (31, 28, 27, 26, 25)
    for _ in range(400):
        model.enabled = rng.getrandbits(97)
        model.pending = rng.getrandbits(113) & rng.getrandbits(113) & ~0b11   # no Reset, no exception 0
        for n in range(4, 16 + 97):
            st.priority[n] = rng.randrange(16) << 4
        nested = rng.sample([2, 3, 11, 14, 15, *range(16, 16 + 97)], rng.randrange(4))
        st.n_active = len(nested)
        for i, n in enumerate(nested):
            st.active[i] = n
        model.changed()
        assert lib.hb_icsr_read(ctypes.byref(st)) == scb.read_ICSR()
        value = sum(1 << b for b in write_bits if rng.random() < 0.4)
        before = model.pending
        scb.write_ICSR(value)
        by_python = model.pending
        model.pending = before
        lib.hb_icsr_write(ctypes.byref(st), value)
        assert model.pending == by_python, hex(value)
        assert lib.hb_icsr_read(ctypes.byref(st)) == scb.read_ICSR()


def test_heads_of_one_loop_never_evict_each_other(tmp_path):
    # Nine loop heads (one loop calling eight functions placed 0x10 apart, all mapping to one slot
    # of the old 8-slot table), polling a word only an interrupt changes: skipped all the same.
    funcs = "".join(f"""
  .balign 16
f{i}:
  ldr r3, [r1]
  bx lr
""" for i in range(8))
    code = f"""
reset:
  ldr r0, =0xE000E014
  ldr r1, =15999
  str r1, [r0]
  ldr r0, =0xE000E010
  movs r1, #7
  str r1, [r0]
  ldr r1, =0x20000000
  b wait
{funcs}
wait:
""" + "".join(f"  bl f{i}\n" for i in range(8)) + """  ldr r2, [r1]
  cmp r2, #200
  blo wait
done:
  b done
systick:
  ldr r0, =0x20000000
  ldr r1, [r0]
  adds r1, #1
  str r1, [r0]
  bx lr
"""
    elf = build_elf(tmp_path, code, {15: "systick"})
    outcomes = []
    for skip in (True, False):
        board = Board(load_elf(elf), rules=RuleChecker())
        board.hook_state.no_skip = int(not skip)
        board.run_until(16000 * 250)
        outcomes.append((bytes(board.uc.mem_read(0x2000_0000, 4)), board.pc, board.hook_state.ff_cycles))
    (ticks_fast, pc_fast, ff_fast), (ticks_slow, pc_slow, ff_slow) = outcomes
    assert ticks_fast == ticks_slow and pc_fast == pc_slow
    assert ff_slow == 0 and ff_fast > 16000 * 150


@pytest.mark.parametrize(("tail_nops", "stop_every"), [(6, 97), (6, 251), (12, 131), (12, 173), (20, 173), (20, 1000)])
def test_a_txe_poll_is_not_skipped_past_a_character_that_ended_after_its_read(tmp_path, tail_nops, stop_every):
    # The SR read opens the loop and a tail of NOPs follows it: a character's stop bit that
    # passes in the tail, after the verified iteration's read but before the head comes round
    # again, is seen by the next read, so that iteration is not skipped. The run stops every
    # `stop_every` cycles (each stop starts a new check a few iterations in, at a phase that drifts
    # through the loop against the characters); the skipping run is where the plain run is at
    # every stop: the same cycle, PC and characters left.
    tail = "\n".join(["  nop"] * tail_nops)
    code = "reset:\n" + USART2_SETUP + f"""
  ldr r4, =40              @ characters to send, back to back
  movs r0, #65
send:
  ldr r2, [r1]             @ SR
  lsls r2, r2, #24         @ TXE into N
  bpl wait
  str r0, [r1, #4]         @ DR
  subs r4, r4, #1
  bne send
done:
  b done
wait:
{tail}
  b send
"""
    elf = build_elf(tmp_path, code)
    runs = []
    for skip in (True, False):
        board = Board(load_elf(elf), rules=RuleChecker())
        board.hook_state.no_skip = int(not skip)
        board.run_until(1000)
        char = board.console.char_cycles()
        seen = []
        for stop in range(1000, 1000 + 42 * char, stop_every):
            board.run_until(stop)
            seen.append((board.cycles, board.pc, board.uc.reg_read(UC_ARM_REG_R4)))
        runs.append((seen, board.hook_state.ff_loops))
    (fast, skipped), (slow, _) = runs
    assert slow[-1][2] == 0                              # all 40 characters sent
    apart = next((i for i, (a, b) in enumerate(zip(fast, slow)) if a != b), None)
    assert apart is None, f"at stop {apart}: skipping {fast[apart]}, not skipping {slow[apart]}"
    assert skipped > 60


# -- unmodelled means loud --

def test_the_adc_by_dma_shape_runs_with_the_potentiometer_from_dma2(shapes, config):
    rec = MemoryRecorder()
    result = run_scenario(with_elf(config, shapes["adc_dma"]), target="f446", duration_s=0.15, recorders=[rec])
    assert result.outcome.status == "completed", result.outcome.reason
    warnings = [e.message for e in rec.events if e.kind == "warning"]
    assert not any("DMA" in m or "unmodelled" in m for m in warnings), warnings


def test_an_unmodelled_register_still_stops_the_run_naming_it(tmp_path):
    code = "reset:\n" + USART2_SETUP + """
  ldr r1, =0x40023830      @ RCC_AHB1ENR: DMA2
  ldr r2, [r1]
  orr r2, r2, #(1 << 22)
  str r2, [r1]
  ldr r1, =0x40026400      @ DMA2
  .type poke, %function
poke:
  ldr r2, [r1, #0xd4]      @ past S7FCR: not a DMA register
done:
  b done
"""
    board = Board(load_elf(build_elf(tmp_path, code)), rules=RuleChecker())
    with pytest.raises(UnmodelledAccess, match=r"DMA2\+0xd4 .*at PC 0x0800[0-9a-f]+ \(poke\).*--lenient"):
        board.run_until(100_000)


# -- pathological firmwares --

def test_dr_written_without_waiting_for_txe_is_handled_in_c_and_warned_once_with_a_count(tmp_path):
    writes = 100_000
    code = "reset:\n" + USART2_SETUP + f"""
  ldr r3, ={writes}
  movs r2, #65
  .type spam, %function
spam:
  str r2, [r1, #4]         @ DR, never looking at TXE
  subs r3, r3, #1
  bne spam
done:
  b done
"""
    board = Board(load_elf(build_elf(tmp_path, code)), rules=RuleChecker())
    console: list[int] = []
    board.on_console = console.append
    board.run_until(2_000_000)
    overwrites = [m for m in board.rules.warnings if "USART2_DR written with TXE = 0" in m]
    assert len(overwrites) == 1 and "(spam)" in overwrites[0]
    # each one but those that found DR empty: about one per character shifted out
    assert 100 < len(console) < 2_000_000 / board.console.char_cycles()
    assert abs(board.rules.counts[overwrites[0]] - (writes - len(console))) <= 2
    assert board.wires.fast_writes >= writes                    # each one in the C hook, none in Python


def test_warnings_are_bounded_and_counted_per_pc(tmp_path):
    code = """
reset:
  ldr r1, =0x40040000      @ USB_OTG_HS: not modelled
  ldr r3, =1000
  .type again, %function
again:
  ldr r2, [r1]             @ the same register at the same PC, 1000 times: one warning, counted
  subs r3, r3, #1
  bne again
  ldr r3, =4096
touch_all:
  ldr r2, [r1]             @ 4096 registers: at most MAX_WARNINGS distinct warnings, the rest counted
  adds r1, r1, #4
  subs r3, r3, #1
  bne touch_all
done:
  b done
"""
    board = Board(load_elf(build_elf(tmp_path, code)), rules=RuleChecker(lenient=True))
    board.run_until(400_000)
    rules = board.rules
    first = rules.warnings[0]
    assert "USB_OTG_HS_GOTGCTL" in first and "(again)" in first and rules.counts[first] == 1000   # named, not +0x0
    assert len(rules.warnings) == MAX_WARNINGS
    assert sum(rules.counts.values()) + rules.suppressed == 1000 + 4096
    assert rules.report_lines(limit=5)[-1].startswith("... and")


# -- SCB_CCR.DIV_0_TRP --

DIVIDE = """
reset:
  ldr r0, =0xE000ED14      @ SCB_CCR
  ldr r1, [r0]
  orr r1, r1, #{trap}
  str r1, [r0]
  bl init_rest             @ as a firmware sets CCR in its start-up code and divides later
  movs r2, #7
  movs r3, #0
  .type divide, %function
divide:
  udiv r4, r2, r3
  ldr r5, =0x20000000
  str r4, [r5]
  movs r6, #1
  str r6, [r5, #4]
done:
  b done
init_rest:
  bx lr
"""


def test_a_udiv_by_zero_faults_when_div_0_trp_is_set(tmp_path):
    board = Board(load_elf(build_elf(tmp_path, DIVIDE.format(trap=1 << 4))), rules=RuleChecker())
    with pytest.raises(FirmwareFault, match=r"UsageFault.*PC 0x0800....*\(divide\).*division by zero.*DIVBYZERO"):
        board.run_until(10_000)


def test_a_udiv_by_zero_gives_0_when_div_0_trp_is_clear(tmp_path):
    board = Board(load_elf(build_elf(tmp_path, DIVIDE.format(trap=0))), rules=RuleChecker())
    board.run_until(10_000)
    assert bytes(board.uc.mem_read(0x2000_0000, 8)) == bytes([0, 0, 0, 0, 1, 0, 0, 0])
