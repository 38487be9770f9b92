"""--target f446 with a student's firmware as it is: the task judged from the chip (a tick per DAC
write period, its busy cycles to the core's next sleep or idle), the firmware's own console line
a bonus beside it, the console in the recording, in replay and in fault messages, and the start
typed only once the console went quiet. The firmwares are the student shapes of
firmware/student_shapes (the HAL + FreeRTOS app in a student's own words), built here."""

from __future__ import annotations

import dataclasses
import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("unicorn")

from tests.support.f446_programs import PULL_PA12, PUTC, USART2_SETUP, build_elf, needs_arm_gcc   # noqa: E402

from hilbench.front.assemble import run_scenario   # noqa: E402
from hilbench.front.cli import main   # noqa: E402
from hilbench.config.schema import COMMON_TELEMETRY_PATTERN   # noqa: E402
from hilbench.devices.console_lines import TelemetryParser   # noqa: E402
from hilbench.record import MemoryRecorder   # noqa: E402

pytestmark = needs_arm_gcc
FIRMWARE = Path(__file__).resolve().parents[2] / "firmware"


def shape_elf(tmp_path_factory: pytest.TempPathFactory, shape: str) -> Path:
    build = tmp_path_factory.mktemp(f"student-{shape}")
    done = subprocess.run(["make", "-s", "-C", str(FIRMWARE), f"BUILD={build}", f"student-{shape}"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    return build / "student" / shape / "firmware.elf"


@pytest.fixture(scope="module")
def own_words(tmp_path_factory):
    return shape_elf(tmp_path_factory, "own_words")


@pytest.fixture(scope="module")
def odd_words(tmp_path_factory):
    return shape_elf(tmp_path_factory, "odd_words")


def with_elf(config, elf: Path, **f446):
    return dataclasses.replace(config, f446=dataclasses.replace(config.f446, elf=str(elf), **f446))


@pytest.mark.parametrize("line, tick, cycles, us, qp", [
    ("MPC 12: 18981 cycles, 112 us, qp 0", 12, 18981, None, 0),
    ("tick 99: 1273 cycles, 7 us", 99, 1273, None, 0),
    ("tick 12: 1834 cycles 10.19 us, qp 3", 12, 1834, None, 3),
    ("compute took 10.19 µs", -1, -1, 10.19, 0),
    ("step 7 0.25 ms", 7, -1, 250.0, 0),
])
def test_the_default_pattern_reads_the_common_forms(line, tick, cycles, us, qp):
    tm = TelemetryParser(COMMON_TELEMETRY_PATTERN, 5).parse(line, 168e6)
    assert tm is not None and (tm.tick, tm.compute_instructions, tm.qp_iterations) == (tick, cycles, qp)
    if us is not None:
        assert tm.compute_s == pytest.approx(us * 1e-6)
    else:
        assert tm.compute_s == pytest.approx(cycles / 168e6)


@pytest.mark.parametrize("line", ["MPC started", "", "==============================", " Lab 6 MPC - student build",
                                  "[12] solver 1834 clk / 3 it", "hilbench MPC firmware, design 0123abcd"])
def test_the_default_pattern_leaves_other_lines(line):
    assert TelemetryParser(COMMON_TELEMETRY_PATTERN, 5).parse(line, 168e6) is None


def test_a_tick_whose_core_is_still_busy_at_the_run_end_counts_with_its_busy_time_so_far():
    from types import SimpleNamespace

    from hilbench.devices.f446.telemetry import TaskObserver

    task = TaskObserver(SimpleNamespace(idle_at=0))
    task.start(origin_cycle=1000, period_cycles=10_000)
    task.dac_written(1000)
    task.st.idle_at = 3000                       # the first tick's core idled
    task.dac_written(11_000)                     # the last one is still busy (printing) at the end
    task.finish(14_500)
    first, last = task.closed
    assert (first.busy_cycles, last.busy_cycles) == (2000, 3500)
    assert task.count == 2 and task.never_idled == 0


def test_a_student_firmware_in_its_own_words_passes_with_no_option(own_words, capsys, tmp_path):
    code = main(["run", "--target", "f446", "--elf", str(own_words), "--no-log", "--duration", "2.5",
                 "--json", str(tmp_path / "v.json")])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "verdict: PASS" in out and "250 telemetry lines" in out
    chip = re.search(r"task on the chip: (\d+) ticks .* period p50 10\.000 ms.*busy p50 (\d+), max (\d+) cycles.*"
                     r"the firmware's own figure \((\d+) lines\): p50 (\d+), max (\d+) cycles", out)
    assert chip is not None, out
    ticks, busy_p50, _, lines, own_p50, _ = map(int, chip.groups())
    assert ticks == 250 and lines == 250
    assert busy_p50 > own_p50 > 1000   # the chip's window holds the firmware's DWT window and the RTOS around it
    task = json.loads((tmp_path / "v.json").read_text())["task_on_chip"]
    assert task["ticks"] == 250 and task["period_s_p50"] == pytest.approx(0.01) and task["never_idled"] == 0
    assert (task["busy_cycles_p50"], task["firmware_cycles_p50"]) == (busy_p50, own_p50) and task["unmatched"] is None


def test_controller_ran_and_compute_are_judged_from_the_chip(odd_words, config, design):
    rec = MemoryRecorder()
    result = run_scenario(with_elf(config, odd_words), design=design, target="f446", duration_s=2.5, recorders=[rec])
    checks = {c.name: c for c in result.verdict.checks}
    assert result.verdict.passed, result.verdict.report()
    assert checks["controller_ran"].value == 250 and checks["compute_in_period"].passed
    mcu = rec.columns("mcu")
    assert np.array_equal(mcu["tick"], np.arange(1, 251))
    assert np.allclose(np.diff(mcu["t"]), config.controller.T)       # one tick per period, on the plant's steps
    assert np.all(mcu["compute_instructions"] > 1000)                # busy cycles on the chip
    assert np.allclose(mcu["compute_s"], mcu["compute_instructions"] / 168e6)


def test_unmatched_console_lines_are_named_with_the_pattern_to_set(odd_words, config, design, capsys):
    code = main(["run", "--target", "f446", "--elf", str(odd_words), "--no-log", "--duration", "2.5"])
    out = capsys.readouterr().out
    assert code == 0, out
    said = re.search(r"(\d+) console lines arrived, none matched; last: '\[(\d+)\] solver \d+ clk / \d+ it'; "
                     r"set f446\.telemetry_pattern", out)
    assert said is not None, out
    assert int(said.group(1)) >= 90   # said once the task timeout (1 s) passed: about 100 lines by then
    assert "never started" not in out
    rec = MemoryRecorder()
    run_scenario(with_elf(config, odd_words), design=design, target="f446", duration_s=1.5, recorders=[rec])
    warnings = [e.message for e in rec.events if e.kind == "warning"]
    assert len(warnings) == 1 and re.fullmatch(r"\d+ console lines arrived, none matched; last: '\[\d+\] solver \d+ "
                                               r"clk / \d+ it'; set f446\.telemetry_pattern", warnings[0])


def test_the_start_waits_for_a_quiet_console_and_its_answer_comes_after_it(own_words, config, design):
    """The banner is sent with a blocking HAL_UART_Transmit before reception is armed: a command typed
    at its first line is lost (the MCU never pulls PA12), and its next banner line is no answer."""
    rec = MemoryRecorder()
    result = run_scenario(with_elf(config, own_words), design=design, target="f446", duration_s=0.2, recorders=[rec])
    assert result.outcome.status == "completed", result.outcome.reason
    start = [e.message for e in rec.events if e.kind == "start"]
    assert start == ["MPC start -> MPC started"]
    console = [e.message for e in rec.events if e.kind == "console"]
    typed = console.index("> MPC start")
    assert "==============================" in console[:typed]   # the whole banner came before the command
    assert console[typed + 1] == "MPC started"


def test_the_console_is_in_the_recording_and_in_replay(own_words, tmp_path, capsys):
    log = tmp_path / "run.rrd"
    assert main(["run", "--target", "f446", "--elf", str(own_words), "--log", str(log), "--duration", "0.3"]) == 0
    capsys.readouterr()
    assert main(["replay", str(log)]) == 0
    out = capsys.readouterr().out
    assert re.search(r"board console: \d+ lines \(the last 10; --console for all\)", out), out
    assert re.search(r"t = +0\.3\d\d s  > MPC stop", out) and "MPC stopped" in out
    assert main(["replay", str(log), "--console"]) == 0
    every = capsys.readouterr().out
    assert " Lab 6 MPC - student build" in every and re.search(r"t = +0\.000 s  > MPC start", every)
    assert re.search(r"t = +0\.01\d s  tick 1: \d+ cycles \d+\.\d\d us, qp \d+", every), every
    from hilbench.record.replay import read_recording

    recording = read_recording(log)
    assert not recording.is_damaged and all(e.kind == "console" for e in recording.console)
    assert [e.message for e in recording.console].count("> MPC start") == 1
    assert all(e.kind != "console" for e in recording.events)   # its own text log, not among the events


SAY_HI = USART2_SETUP + """
  movs r0, #'h'
  bl putc
  movs r0, #'i'
  bl putc
  movs r0, #10
  bl putc
"""


def test_a_fault_message_quotes_the_last_console_lines(tmp_path, config, design):
    elf = build_elf(tmp_path, "reset:\n" + SAY_HI + "\ndone:\n  wfi\n  b done\n" + PUTC)
    result = run_scenario(with_elf(config, elf), design=design, target="f446", duration_s=0.5)
    reason = result.outcome.reason
    assert "the MCU did not pull PA12 low after `MPC start`" in reason
    assert reason.endswith("the board's console, last lines: 'hi' | '> MPC start'"), reason
    assert "\n" not in reason


def test_never_started_names_the_dac_and_the_pattern(tmp_path, config, design):
    elf = build_elf(tmp_path, "reset:\n" + SAY_HI + PULL_PA12 + "\ndone:\n  wfi\n  b done\n" + PUTC)
    result = run_scenario(with_elf(config, elf), design=design, target="f446", duration_s=2.0)
    assert "the firmware never started its task: no write to the DAC (PA4) and no console line matching " \
           "f446.telemetry_pattern within 1 s after the trigger (last line: 'hi')" in result.outcome.reason


def test_a_wired_rig_fault_message_quotes_the_board_console(tmp_path):
    from hilbench.config import load_config
    from hilbench.devices.rig.load import load_rig

    elf = build_elf(tmp_path, "reset:\n" + SAY_HI + "\ndone:\n  wfi\n  b done\n" + PUTC)
    config = with_elf(load_config(None), elf)
    rig = load_rig(Path(__file__).resolve().parents[2] / "configs" / "rigs" / "emulated_wires.toml")
    rec = MemoryRecorder()
    result = run_scenario(config, rig=rig, duration_s=0.5, recorders=[rec])
    reason = result.outcome.reason
    assert result.outcome.status == "fault", reason
    assert "the board's console, last lines: " in reason and "'hi'" in reason and "'> MPC start'" in reason, reason
    # in the order they reached the bench: the relay hands over what the board printed before the command after it
    assert {"> MPC start", "hi"} <= {e.message for e in rec.events if e.kind == "console"}
