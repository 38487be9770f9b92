"""One owner per run: run_scenario opens and closes
every resource of a run, the verdict is recorded before the recorders close, a recorder that fails
mid-run (a full disk) neither ends the run nor hides its verdict, and a signal after the loop does
not change the outcome."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

import hilbench.front.assemble as assemble
from hilbench.front.assemble import run_scenario
from hilbench.front.cli import _sigterm_as_interrupt, main
from hilbench.config import load_config
from hilbench.core.errors import ConfigError
from hilbench.physics.plants.base import PlantError
from hilbench.devices.mcu.transport import EmulatedTransport
from hilbench.devices.mcu import CONTROLLERS, EmulatedMcu, PythonFirmware
from hilbench.physics.model.robot import STATE_NAMES
from hilbench.record.base import MCU_COLUMNS, PLANT_COLUMNS, McuRow, MemoryRecorder, PlantRow, Recorder
from hilbench.core.status import RunStatus
from hilbench.devices.targets import TARGETS, Supplies, Target, check_target

REPO = Path(__file__).resolve().parents[2]
OPENED: list["SpyTransport"] = []


class SpyTransport(EmulatedTransport):
    """The emulated MCU with the Python oracle, as a target that supplies a whole Transport."""

    name = "spy transport"
    on_stop = None   # called when the bench types `MPC stop`

    def _console(self, line: str) -> str:
        if line == "MPC stop" and self.on_stop is not None:
            self.on_stop()
        return super()._console(line)


def make_spy_transport(controller, config, design):
    transport = SpyTransport(EmulatedMcu(PythonFirmware(config, design), config.sensors, config.controller.T))
    OPENED.append(transport)
    return transport


@pytest.fixture
def spy_target(monkeypatch):
    """A target registered as ONE entry that supplies a lockstep Transport (as an F446 emulator would)."""
    OPENED.clear()
    monkeypatch.setitem(TARGETS, "spy", Target(f"{__name__}:make_spy_transport", Supplies.TRANSPORT, ("python",),
                                               "a spy of the emulated MCU"))
    yield OPENED
    SpyTransport.on_stop = None


class ListRecorder(Recorder):
    """Notes the order of what it is told."""

    def __init__(self) -> None:
        self.calls: list[str] = []
        self.closed_with: list[RunStatus] = []

    def _open(self, info) -> None:
        self.calls.append("open")

    def _record_block(self, stream, columns) -> None:
        self.calls.append(stream)

    def _verdict(self, t_s, verdict) -> None:
        self.calls.append("verdict")

    def _close(self, status) -> None:
        self.calls.append("close")
        self.closed_with.append(status)


class FullDiskRecorder(ListRecorder):
    """Fails as rerun's file sink does on a full disk, from the block at `fail_at_s` on."""

    where = "/full/disk/run.rrd"

    def __init__(self, fail_at_s: float) -> None:
        super().__init__()
        self.fail_at_s = fail_at_s

    def _record_block(self, stream, columns) -> None:
        if columns["t"][-1] >= self.fail_at_s:
            raise RuntimeError("File-writer thread shut down prematurely")
        super()._record_block(stream, columns)


def short_config(seconds: float = 2.0):
    return load_config(None, [f"scenario.duration={seconds}"])


def test_rows_build_the_stream_columns_in_the_plant_state_order():
    assert PLANT_COLUMNS == PlantRow._fields and MCU_COLUMNS == McuRow._fields
    assert PLANT_COLUMNS[1:1 + len(STATE_NAMES)] == STATE_NAMES
    assert tuple(c for c in MCU_COLUMNS if c.startswith("mu_")) == tuple(f"mu_{s}" for s in STATE_NAMES)


def test_run_status_keeps_the_recorded_strings():
    assert [str(s) for s in (RunStatus.COMPLETED, RunStatus.ABORTED, RunStatus.FAULT)] == ["completed", "aborted",
                                                                                          "fault"]
    assert RunStatus.of_recording("aborted") is RunStatus.ABORTED
    assert RunStatus.of_recording("running") is RunStatus.TRUNCATED   # written at open: the run was killed
    assert RunStatus.of_recording("") is RunStatus.TRUNCATED
    assert json.dumps({"status": RunStatus.FAULT}) == '{"status": "fault"}'


def test_controller_and_target_are_checked_apart():
    assert TARGETS["emulated"].controllers == CONTROLLERS
    assert check_target("emulated", None) == "c" and check_target("qemu", None) == "c"
    with pytest.raises(ConfigError, match="--target qemu runs --controller c only"):
        check_target("qemu", "python")
    with pytest.raises(ConfigError, match="unknown controller; known: c, python"):
        check_target("emulated", "fortran")
    with pytest.raises(ConfigError, match="unknown target; known: emulated, qemu"):
        check_target("f999", None)


def test_cli_refuses_a_target_with_a_rig(capsys):
    assert main(["run", "--rig", str(REPO / "configs" / "rigs" / "serial_shim.toml"), "--target", "qemu"]) == 2
    assert "--rig" in capsys.readouterr().err


def test_a_target_supplying_a_transport_runs_and_is_recorded(spy_target):
    rec = ListRecorder()
    result = run_scenario(short_config(), controller="python", target="spy", recorders=[rec])
    assert result.verdict.passed, result.verdict.report()
    assert result.memory.info.controller == "python" and result.memory.info.target == "spy"
    assert spy_target[0]._closed   # run_scenario closed what the target opened
    # The verdict is recorded before the recorders close, and they close once, with the run's status.
    assert rec.calls[0] == "open" and rec.calls[-2:] == ["verdict", "close"]
    assert rec.closed_with == [RunStatus.COMPLETED]


def test_a_plant_that_fails_to_open_closes_the_opened_transport(spy_target, monkeypatch):
    def broken_plant(config):
        raise PlantError("robot.fmu: cannot be loaded")

    monkeypatch.setattr(assemble, "make_plant", broken_plant)
    rec = ListRecorder()
    with pytest.raises(PlantError):
        run_scenario(short_config(), controller="python", target="spy", recorders=[rec])
    assert spy_target and spy_target[0]._closed
    assert rec.calls == []   # never opened: nothing to close


def test_a_bug_in_the_loop_closes_everything_as_fault_at_the_time_reached(spy_target, monkeypatch):
    from hilbench.loop import bench as bench_module

    def broken(*args, **kwargs):
        raise ZeroDivisionError("a bug")

    monkeypatch.setattr(bench_module, "mcu_row_of", broken)   # fails at the first task tick (t = 10 ms)
    rec = ListRecorder()
    memory_events = []
    monkeypatch.setattr(MemoryRecorder, "_event", lambda self, e: memory_events.append(e))
    with pytest.raises(ZeroDivisionError):
        run_scenario(short_config(), controller="python", target="spy", recorders=[rec])
    assert rec.closed_with == [RunStatus.FAULT]
    fault = [e for e in memory_events if e.kind == "fault"]
    assert fault and fault[-1].t_s == pytest.approx(0.01)
    assert spy_target[0]._closed


def test_a_recorder_failing_mid_run_leaves_the_run_and_its_verdict(spy_target):
    """A full disk cuts the recording, not the run."""
    full = FullDiskRecorder(fail_at_s=0.5)
    result = run_scenario(short_config(), controller="python", target="spy", recorders=[full])
    assert result.outcome.status == RunStatus.COMPLETED and result.verdict.passed
    assert result.memory.columns("plant")["t"][-1] == pytest.approx(2.0)   # the run went on
    (failure,) = result.recording_failures
    assert failure.where == "/full/disk/run.rrd" and "File-writer thread" in failure.error
    assert 0.4 <= failure.t_s <= 0.6   # the block it failed on
    events = [e for e in result.memory.events if e.kind == "recording"]
    assert events and "File-writer thread" in events[0].message
    assert full.closed_with == [RunStatus.COMPLETED]   # still told to close (release what it holds)


def test_cli_prints_the_verdict_and_writes_json_when_the_recording_fails(monkeypatch, tmp_path, capsys):
    from hilbench.record import rerun_recorder

    original = rerun_recorder.RerunRecorder._record_block

    def full_disk(self, stream, columns):
        if columns["t"][-1] > 0.3:
            raise RuntimeError("File-writer thread shut down prematurely")
        original(self, stream, columns)

    monkeypatch.setattr(rerun_recorder.RerunRecorder, "_record_block", full_disk)
    js = tmp_path / "verdict.json"
    log = tmp_path / "run.rrd"
    code = main(["run", "--duration", "2", "--controller", "python", "--log", str(log), "--json", str(js)])
    out, err = capsys.readouterr()
    assert code == 1
    assert "verdict: PASS" in out and json.loads(js.read_text())["verdict"] == "pass"
    assert "recording written to" not in out
    assert "recording cut at" in err and str(log) in err and "Traceback" not in err


def test_sigterm_during_the_stop_phase_still_gives_a_verdict_marked_aborted(spy_target):
    """The stop phase runs to its end; the abort is stamped where the run was."""
    SpyTransport.on_stop = staticmethod(lambda: os.kill(os.getpid(), signal.SIGTERM))
    with _sigterm_as_interrupt():
        result = run_scenario(short_config(), controller="python", target="spy")
    assert result.outcome.status == RunStatus.ABORTED and "SIGTERM" in result.outcome.reason
    assert "Ctrl-C" not in result.outcome.reason
    assert not result.verdict.passed and result.verdict.status == RunStatus.ABORTED
    kinds = [e.kind for e in result.memory.events]
    assert "stop" in kinds   # MPC stop went through
    aborted = [e for e in result.memory.events if e.kind == "aborted"]
    assert aborted and aborted[0].t_s == pytest.approx(2.0)   # the time it happened, not t = 0


def test_a_signal_after_the_loop_is_noted_and_the_next_run_is_interruptible_again(spy_target):
    from hilbench.record.interrupts import Interrupted, interrupt_handler, run_ending, run_scope

    with run_scope():
        run_ending()
        interrupt_handler(signal.SIGINT, None)   # noted, not raised
    with pytest.raises(Interrupted):
        with run_scope():
            interrupt_handler(signal.SIGTERM, None)


def test_ctrl_c_after_the_verdict_was_printed_keeps_the_verdicts_exit_code(monkeypatch, tmp_path, capsys):
    from hilbench.scenario.verdict import Verdict

    write_json = Verdict.write_json

    def interrupted_write(self, path):
        os.kill(os.getpid(), signal.SIGINT)   # the user presses Ctrl-C right after the verdict is out
        write_json(self, path)

    monkeypatch.setattr(Verdict, "write_json", interrupted_write)
    js = tmp_path / "v.json"
    assert main(["run", "--duration", "2", "--controller", "python", "--no-log", "--json", str(js)]) == 0
    assert "verdict: PASS" in capsys.readouterr().out and js.exists()


@pytest.fixture
def small_disk(tmp_path):
    """A 2 MB tmpfs (root only); skipped with the reason where mounting is not permitted."""
    disk = tmp_path / "disk"
    disk.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(disk)], capture_output=True,
                             text=True)
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here: {mounted.stderr.strip() or mounted.returncode}")
    try:
        yield disk
    finally:
        subprocess.run(["umount", "-l", str(disk)], check=False)


@pytest.mark.slow
def test_full_disk_while_recording_gives_the_verdict_and_one_line(small_disk, tmp_path):
    """As found: `--log` on a 2 MB tmpfs; the verdict and --json come out, exit 1."""
    js = tmp_path / "verdict.json"
    run = subprocess.run([sys.executable, "-m", "hilbench", "run", "--controller", "python", "--log",
                          str(small_disk / "run.rrd"), "--json", str(js)], cwd=tmp_path, capture_output=True,
                         text=True, timeout=300, env=dict(os.environ, PYTHONPATH=str(REPO)))
    assert run.returncode == 1, run.stdout + run.stderr
    assert "verdict: PASS" in run.stdout and json.loads(js.read_text())["verdict"] == "pass"
    assert "Traceback" not in run.stderr
    lines = [line for line in run.stderr.splitlines() if line.startswith("hilbench run: error:")]
    assert len(lines) == 1 and "disk full: recording cut at" in lines[0], run.stderr
    cut_s = float(lines[0].split("recording cut at ")[1].split(" s")[0])
    assert 0.0 < cut_s < 30.0
    # What was written is readable, and holds the task stream too (it is sent ahead of the plant's).
    from hilbench.record.replay import read_recording
    from hilbench.record.view import recording_cut_s

    recording = read_recording(small_disk / "run.rrd")
    assert recording.truncated and recording_cut_s(recording) == pytest.approx(cut_s, abs=0.05)
    assert recording.streams["mcu"]["t"].size > 0


class StuckRerun:
    """rerun's recording stream with its file writer stuck (a full disk): set_sinks never returns."""

    def __init__(self) -> None:
        import threading

        self.release = threading.Event()
        self.unregistered = False

    def set_sinks(self) -> None:
        self.release.wait(30)

    def unregister_shutdown(self) -> None:   # (the module's function, on the same stand-in)
        self.unregistered = True


def test_a_stuck_rerun_writer_fails_the_recording_within_the_timeout(tmp_path):
    """Finishing the file is bounded; rerun's exit hook is dropped so the process can exit."""
    import time

    from hilbench.core.errors import RecordingError
    from hilbench.record.rerun_recorder import RerunRecorder

    recorder = RerunRecorder(tmp_path / "stuck.rrd")
    stuck = StuckRerun()
    recorder._rec, recorder._rr = stuck, stuck
    started = time.monotonic()
    try:
        with pytest.raises(RecordingError, match="could not be finished within 0.2 s"):
            recorder._release_sinks(wait_s=0.2)
        assert time.monotonic() - started < 5.0
        assert stuck.unregistered
    finally:
        stuck.release.set()   # let the worker thread end (the leak check looks for it)


def test_a_recorder_whose_close_fails_still_leaves_the_verdict(spy_target):
    class FailingClose(ListRecorder):
        where = "/full/disk/close.rrd"

        def _close(self, status) -> None:
            raise RuntimeError("File-writer thread shut down prematurely")

    result = run_scenario(short_config(), controller="python", target="spy", recorders=[FailingClose()])
    assert result.verdict.passed
    (failure,) = result.recording_failures
    assert failure.where == "/full/disk/close.rrd" and failure.t_s == pytest.approx(2.0)


@pytest.mark.parametrize("info, expected", [
    ({"controller": "python", "target": "emulated"}, ("python", "emulated")),
    ({"controller": "c", "target": "qemu"}, ("c", "qemu")),
    ({"controller": "board", "target": "rig", "rig": "serial_shim"}, ("board", "rig")),
    # Recordings written before the target was recorded put it into the controller's text.
    ({"controller": "qemu"}, ("c", "qemu")),
    ({"controller": "the board's (serial_shim rig)"}, ("board", "rig")),
    ({"controller": "python"}, ("python", "emulated")),
])
def test_replay_reads_controller_and_target_as_names(info, expected):
    from hilbench.record.replay import _controller_and_target

    assert _controller_and_target(info) == expected


def test_a_rig_run_records_the_board_as_its_controller(tmp_path):
    from hilbench.record.rerun_recorder import RerunRecorder
    from hilbench.record.rejudge import summary
    from hilbench.record.replay import read_recording
    from tests.support.transport_rigs import shim_over_tcp

    log = tmp_path / "rig.rrd"
    with shim_over_tcp() as rig:
        result = run_scenario(load_config(None, ["scenario.duration=0.3"]), rig=rig, recorders=[RerunRecorder(log)])
    assert result.memory.info.controller == "board" and result.memory.info.rig == "serial_shim"
    recording = read_recording(log)
    assert (recording.controller, recording.target) == ("board", "rig")
    assert "controller board on rig serial_shim" in summary(recording)
