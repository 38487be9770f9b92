"""Crash safety: Ctrl-C and SIGTERM leave a complete recording marked aborted; SIGKILL a readable prefix.

Each test starts a long run in a subprocess, waits until the recording has grown (the recorder
flushes a few times a second), signals it, and reads the file back.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pytest

from hilbench.front.cli import EXIT_FAIL
from hilbench.record import rejudge, replay

LONG_RUN_S = "3000"        # far longer than any test waits: the signal always lands mid-run
# The Python loop: the compiled core (the default) runs 3000 s in seconds, bound by the recorder,
# and keeps every sample in memory meanwhile; one test signals a compiled run too.
GROWN_BYTES = 300_000      # a few flushed sends


def start_run(tmp_path: Path, loop: str = "python") -> tuple[subprocess.Popen[str], Path]:
    log = tmp_path / "long.rrd"
    # SIGINT back to its default in the child: a runner started in the background (SIGINT ignored)
    # would otherwise pass that on, and Python installs no Ctrl-C handler for an ignored SIGINT.
    proc = subprocess.Popen([sys.executable, "-m", "hilbench", "run", "--duration", LONG_RUN_S, "--log", str(log),
                             "--loop", loop],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            out, err = proc.communicate()
            pytest.fail(f"run ended early ({proc.returncode}): {out}{err}")
        if log.exists() and log.stat().st_size > GROWN_BYTES:
            return proc, log
        time.sleep(0.05)
    proc.kill()
    proc.communicate()
    pytest.fail("the recording did not grow")


def finish(proc: subprocess.Popen[str]) -> tuple[int, str, str]:
    try:
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        pytest.fail("the run did not stop after the signal")
    return proc.returncode, out, err


REASONS = {signal.SIGINT: "interrupted (Ctrl-C)", signal.SIGTERM: "terminated (SIGTERM)"}


def wait_for_plant_rows(log: Path, proc: subprocess.Popen[str], tmp_path: Path, rows: int = 1000) -> None:
    """Until the recording holds `rows` plant rows. The task stream is sent ahead of the plant's,
    so a file that grew may hold only a new MCU block; what is in the file stays there. Each look
    reads a snapshot of the bytes written so far (a cut file, which replay reads), never the
    file still being written."""
    snapshot = tmp_path / "snapshot.rrd"
    deadline = time.monotonic() + 60
    while True:
        snapshot.write_bytes(log.read_bytes())
        if replay.read_recording(snapshot).streams["plant"]["t"].size >= rows:
            return
        if proc.poll() is not None or time.monotonic() > deadline:
            pytest.fail(f"the recording holds fewer than {rows} plant rows ({log.stat().st_size} bytes)")
        time.sleep(0.2)


def assert_complete_and_aborted(log: Path, reason: str = "interrupted") -> replay.Recording:
    with warnings.catch_warnings():
        warnings.simplefilter("error")   # a footer-less file would warn here
        rec = replay.read_recording(log)
    assert rec.status == "aborted" and not rec.truncated, rec.truncation
    assert reason in rec.reason()
    kinds = [e.kind for e in rec.events]
    assert {"start", "stop", "aborted"} <= set(kinds) and kinds[-1] == "verdict"
    plant, mcu = rec.streams["plant"], rec.streams["mcu"]
    assert plant["t"].size >= 1000 and all(v.size == plant["t"].size for v in plant.values())   # >= one 1 s block
    assert rec.recorded_verdict is not None and rec.recorded_verdict["status"] == "aborted"
    assert rejudge.same_verdict(rec.recorded_verdict, rejudge.reevaluate(rec))
    assert mcu["t"].size > 100
    return rec


@pytest.mark.parametrize("sig, loop", [(signal.SIGINT, "python"), (signal.SIGTERM, "python"),
                                       (signal.SIGINT, "compiled")], ids=["SIGINT", "SIGTERM", "SIGINT-compiled"])
@pytest.mark.slow
def test_interrupt_or_terminate_leaves_a_complete_recording_marked_aborted(tmp_path, sig, loop):
    proc, log = start_run(tmp_path, loop)
    os.kill(proc.pid, sig)
    code, out, err = finish(proc)
    assert code == EXIT_FAIL, out + err
    assert "Traceback" not in err
    assert f"verdict: FAIL (run aborted: {REASONS[sig]})" in out   # SIGTERM is not called a Ctrl-C
    assert "(aborted)" in out
    assert_complete_and_aborted(log, REASONS[sig])
    replayed = subprocess.run([sys.executable, "-m", "hilbench", "replay", str(log)], capture_output=True,
                              text=True, timeout=120)
    assert replayed.returncode == EXIT_FAIL and "status: aborted" in replayed.stdout
    assert "recorded verdict: FAIL, the same" in replayed.stdout


@pytest.mark.slow
def test_kill_leaves_a_readable_prefix_that_replay_calls_truncated(tmp_path):
    proc, log = start_run(tmp_path)
    try:
        wait_for_plant_rows(log, proc, tmp_path)
    except BaseException:
        proc.kill()
        proc.communicate()
        raise
    os.kill(proc.pid, signal.SIGKILL)
    finish(proc)
    rec = replay.read_recording(log)
    assert rec.truncated and rec.status == "truncated"
    assert "never closed" in rec.truncation
    plant = rec.streams["plant"]
    assert plant["t"].size >= 1000 and all(v.size == plant["t"].size for v in plant.values())   # >= one 1 s block
    verdict = rejudge.reevaluate(rec)
    assert not verdict.passed and verdict.status == "aborted" and "truncated" in verdict.reason
    # The MCU stream is sent after the plant stream, so a kill leaves it behind: the MCU checks
    # compare over the time both streams cover, and the task ran every period of it.
    if rec.streams["mcu"]["t"].size:
        ran = next(c for c in verdict.checks if c.name == "controller_ran")
        assert ran.passed, ran
    else:   # killed before the first MCU block reached the file: not judged, not failed
        assert "controller_ran" in verdict.extra["not_recorded"]
    out = subprocess.run([sys.executable, "-m", "hilbench", "replay", str(log)], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == EXIT_FAIL and "TRUNCATED" in out.stdout and "Traceback" not in out.stderr
