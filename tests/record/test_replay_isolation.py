"""`hilbench replay` fully isolated from what a damaged file does: fuzzed files (bit flips, zeroed
blocks, truncations, sparse holes) give a reading or one line, never another exception; rerun's
decoder runs only in a child process, so a decoder that aborts costs that child; a 1 GB hole is
streamed past in bounded memory; blocks whose steps go backwards are damage; a replay of part of
a run does not divide the part's simulated time by the whole run's wall time."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from hilbench.front.cli import EXIT_FAIL, EXIT_PASS, EXIT_USAGE
from hilbench.core.errors import RecordingError
from hilbench.record import export, rejudge, replay, rrd_frames

ROOT = Path(__file__).resolve().parents[2]


def _hilbench(*args: str, cwd: Path, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "hilbench", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=600, env=env)


@pytest.fixture(scope="module")
def log(tmp_path_factory) -> Path:
    where = tmp_path_factory.mktemp("isolation")
    out = _hilbench("run", "--log", "run.rrd", cwd=where)
    assert out.returncode == EXIT_PASS, out.stdout + out.stderr
    return where / "run.rrd"


@pytest.fixture(scope="module")
def intact(log: Path) -> replay.Recording:
    return replay.read_recording(log)


def _write(path: Path, data: bytes | bytearray) -> Path:
    path.write_bytes(bytes(data))
    return path


def _fuzzed(data: bytes, rng: np.random.Generator, kind: str) -> bytearray:
    d = bytearray(data)
    if kind == "flips":
        for at in rng.integers(0, len(d), 1000).tolist():
            d[at] ^= 1 << int(rng.integers(8))
    elif kind == "zeros":
        at = int(rng.integers(0, len(d) - 4096))
        d[at:at + 4096] = bytes(4096)
    elif kind == "cut":
        d = d[:int(rng.integers(0, len(d)))]
    elif kind == "flips_past_start":   # the header and the store frames intact: damage in the data
        for at in rng.integers(len(d) // 10, len(d), 50).tolist():
            d[at] ^= 1 << int(rng.integers(8))
    return d


def _kept_rows_are_the_recorded_ones(rec: replay.Recording, intact: replay.Recording) -> None:
    """Every row the damaged file yields is the recorded one, except in the blocks it lists as not
    verified (their digest was destroyed too: nothing can vouch for them, and replay says so)."""
    for stream in ("plant", "mcu"):
        good, got = intact.streams[stream], rec.streams[stream]
        checked = np.ones(got["t"].size, dtype=bool)
        for a, b in rec.unverified.get(stream, []):
            checked &= ~((got["t"] >= a - 1e-9) & (got["t"] <= b + 1e-9))
        t = got["t"][checked]
        rows = np.searchsorted(good["t"], t)
        assert np.all(rows < good["t"].size) and np.array_equal(good["t"][rows], t)
        for column, values in got.items():
            assert np.array_equal(good[column][rows], values[checked], equal_nan=True), (stream, column)


@pytest.mark.slow
def test_fuzzed_recordings_are_read_or_refused_in_one_line(log: Path, intact: replay.Recording, tmp_path: Path) -> None:
    """1000 bit flips, 4 KB of zeros anywhere (the header included), a cut anywhere: in this
    process read_recording gives a Recording or a RecordingError, and every row it still yields is
    the recorded one; the verdict, the summary and the CSV export work on whatever it yields."""
    data = log.read_bytes()
    rng = np.random.default_rng(24)
    outcomes = []
    for i, kind in enumerate(["flips", "zeros", "cut", "flips_past_start"]):
        path = _write(tmp_path / f"fuzz{i}.rrd", _fuzzed(data, rng, kind))
        try:
            rec = replay.read_recording(path)
        except RecordingError as exc:
            assert "\n" not in str(exc) and str(path) in str(exc)
            outcomes.append("refused")
            continue
        if kind != "flips":   # 1000 flips also alter digests, which then vouch for nothing
            _kept_rows_are_the_recorded_ones(rec, intact)
        assert set(rec.streams["plant"]) <= set(intact.streams["plant"]) | {"t"}
        rejudge.summary(rec)
        if rec.config is not None and rec.streams["plant"]["t"].size:
            rejudge.reevaluate(rec).report()
        export.export_csv(rec, tmp_path / f"fuzz{i}.csv")
        outcomes.append("read")
    assert "read" in outcomes   # the fuzzing is not all fatal: salvage was exercised


@pytest.mark.slow
def test_the_cli_on_damaged_files_is_one_line_or_a_damaged_summary(log: Path, tmp_path: Path) -> None:
    data = log.read_bytes()
    rng = np.random.default_rng(5)
    for i, kind in enumerate(("flips", "zeros", "cut")):
        path = _write(tmp_path / f"cli{i}.rrd", _fuzzed(data, rng, kind))
        out = _hilbench("replay", str(path), cwd=tmp_path)
        assert out.returncode in (EXIT_FAIL, EXIT_USAGE), (kind, out.returncode, out.stderr[-2000:])
        assert "Traceback" not in out.stderr, out.stderr[-3000:]
        if out.returncode == EXIT_USAGE:
            assert len(out.stderr.strip().splitlines()) == 1, out.stderr


def _with_hole(log: Path, path: Path, hole_bytes: int, at: int) -> Path:
    data = log.read_bytes()
    with open(path, "wb") as handle:
        handle.write(data[:at])
        handle.seek(at + hole_bytes)
        handle.write(data[at:])
    return path


PEAK_RSS = """
import resource, subprocess, sys
done = subprocess.run([sys.executable, "-m", "hilbench", "replay", sys.argv[1]], capture_output=True, text=True)
print(done.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
sys.stdout.write(done.stdout)
"""


@pytest.mark.slow
def test_a_1_gb_sparse_hole_is_streamed_past_in_bounded_memory(log: Path, intact: replay.Recording,
                                                                 tmp_path: Path) -> None:
    """A recording with a 1 GiB hole between two frames (a sparse file: no disk used) is read
    around it; neither replay nor its decoding child ever holds the file in memory."""
    frames = rrd_frames.scan_frames(log).frames
    at = frames[len(frames) // 2][0]   # between two frames
    path = _with_hole(log, tmp_path / "hole.rrd", 1 << 30, at)
    if path.stat().st_blocks * 512 > 256 << 20:
        pytest.skip("this filesystem does not keep sparse files sparse")
    out = subprocess.run([sys.executable, "-c", PEAK_RSS, str(path)], capture_output=True, text=True, timeout=600)
    first, _, report = out.stdout.partition("\n")
    rc, peak_kib = map(int, first.split())
    assert rc == EXIT_FAIL and "integrity: DAMAGED" in report, out.stdout + out.stderr
    assert peak_kib < 700 * 1024, f"peak RSS {peak_kib / 1024:.0f} MiB for a 1 GiB hole: the file was read whole"
    rec = replay.read_recording(path)
    assert rec.damaged_bytes >= 1 << 30 and not rec.damaged   # the hole is no frame; no block is lost
    assert rec.streams["plant"]["t"].size == intact.streams["plant"]["t"].size
    _kept_rows_are_the_recorded_ones(rec, intact)


def test_a_frame_header_claiming_a_gigabyte_is_damage_not_an_allocation(log: Path, intact: replay.Recording,
                                                                         tmp_path: Path) -> None:
    """A data frame whose length field says 1 GiB, inside a file padded by a hole so that the
    length fits the file: it is no frame (longer than any frame the recorder writes)."""
    frames = rrd_frames.scan_frames(log).frames
    offset, kind, length = frames[len(frames) // 2]
    path = _with_hole(log, tmp_path / "long.rrd", 1 << 30, log.stat().st_size)   # the hole at the end
    with open(path, "r+b") as handle:
        handle.seek(offset + 8)
        handle.write((1 << 30).to_bytes(8, "little"))
    scan = rrd_frames.scan_frames(path)
    assert all(n <= rrd_frames.FRAME_PAYLOAD_MAX for _, _, n in scan.frames)
    assert any(a <= offset < b for a, b in scan.skipped)
    rec = replay.read_recording(path)
    assert rec.is_damaged
    _kept_rows_are_the_recorded_ones(rec, intact)


SITECUSTOMIZE = """
import os
from pathlib import Path

import rerun.chunk as chunk

MARKER = bytes.fromhex(os.environ["HILBENCH_TEST_CRASH_MARKER"])
_REAL = chunk.RrdReader


class _Crashing:
    def __init__(self, path, *args, **kwargs):
        self._path, self._real = path, _REAL(path, *args, **kwargs)

    def stream(self):
        if os.environ.get("HILBENCH_TEST_CRASH_EVERYWHERE") or MARKER in Path(self._path).read_bytes():
            os.abort()   # as rerun's Rust decoder does when it panics
        return self._real.stream()


chunk.RrdReader = _Crashing
"""


def _crashing_env(tmp_path: Path, marker: bytes, everywhere: bool = False) -> dict[str, str]:
    site = tmp_path / "site"
    site.mkdir(exist_ok=True)
    (site / "sitecustomize.py").write_text(textwrap.dedent(SITECUSTOMIZE), encoding="utf-8")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(site), str(ROOT), os.environ.get("PYTHONPATH", "")]),
               HILBENCH_TEST_CRASH_MARKER=marker.hex())
    if everywhere:
        env["HILBENCH_TEST_CRASH_EVERYWHERE"] = "1"
    return env


@pytest.mark.slow
def test_a_decoder_that_aborts_on_one_frame_costs_only_the_child(log: Path, tmp_path: Path) -> None:
    """rerun's decoder replaced by one that aborts the process (SIGABRT, as a Rust panic does)
    whenever the file it reads holds one given data frame: replay drops that frame, reads every
    other one and exits 1 with the damage named; the replay process itself never aborts."""
    data = log.read_bytes()
    frames = [f for f in rrd_frames.scan_frames(log).frames if f[1] == 2 and f[2] > 200]
    offset, _, length = frames[len(frames) // 3]
    marker = data[offset:offset + 16 + length]   # the whole frame: found wherever it is copied
    assert data.count(marker) == 1
    out = _hilbench("replay", str(log), cwd=tmp_path, env=_crashing_env(tmp_path, marker))
    assert out.returncode == EXIT_FAIL, (out.returncode, out.stdout[-2000:], out.stderr[-2000:])
    assert "integrity: DAMAGED" in out.stdout and f"{16 + length} bytes of the file do not decode" in out.stdout


@pytest.mark.slow
def test_a_decoder_that_aborts_on_everything_is_one_line(log: Path, tmp_path: Path) -> None:
    out = _hilbench("replay", str(log), cwd=tmp_path, env=_crashing_env(tmp_path, b"\x00", everywhere=True))
    assert out.returncode == EXIT_USAGE, (out.returncode, out.stdout[-2000:], out.stderr[-2000:])
    assert len(out.stderr.strip().splitlines()) == 1 and str(log) in out.stderr, out.stderr


def test_a_block_whose_steps_go_backwards_is_dropped_as_damage(log: Path, intact: replay.Recording,
                                                               tmp_path: Path) -> None:
    """What the child hands back is checked as data: a block whose steps run backwards (or hold a
    negative step) is damage, the rest is kept, and the verdict, summary and exports still work."""
    read = rrd_frames._isolated_read(log)
    entity = "plant/theta"
    steps, values = read.found.series[entity][3]
    read.found.series[entity][3] = (steps[::-1].copy(), values[::-1].copy())
    mcu_entity = sorted(e for e in read.found.series if e.startswith("mcu/"))[0]
    steps2, values2 = read.found.series[mcu_entity][2]
    read.found.series[mcu_entity][2] = (steps2 - 10 ** 9, values2)
    rec = replay._assemble(log, "0.0.0", log.stat().st_size, read)
    assert rec.is_damaged and rec.damaged["plant"] and rec.damaged["mcu"]
    assert any(lo == pytest.approx(steps.min() * 0.001) and hi == pytest.approx(steps.max() * 0.001)
               for lo, hi in rec.damaged["plant"]), rec.damaged
    _kept_rows_are_the_recorded_ones(rec, intact)
    rejudge.summary(rec)
    rejudge.reevaluate(rec).report()
    export.export_csv(rec, tmp_path / "backwards.csv")


def test_a_column_whose_every_block_was_dropped_is_nan_not_an_error() -> None:
    series = {"plant/theta": [(np.arange(3), np.ones(3))], "plant/x": []}
    cols = replay._stream("plant", series, 0.001, ("t", "theta", "x"))
    assert cols["t"].size == 3 and np.all(np.isnan(cols["x"]))


def test_a_recording_with_a_damaged_plant_period_is_one_line(log: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    read = rrd_frames._isolated_read(log)
    monkeypatch.setattr(replay, "_isolated_read", lambda path: read)
    read.found.info["plant_dt_s"] = -1.0
    with pytest.raises(RecordingError, match="plant_dt_s"):
        replay.read_recording(log)
    read.found.info["plant_dt_s"] = "not a number"
    with pytest.raises(RecordingError, match="damaged beyond reading"):
        replay.read_recording(log)


def test_part_of_a_run_is_not_timed_with_the_whole_run_s_wall_time(log: Path, intact: replay.Recording) -> None:
    """The recorded wall time is the whole run's: a replay holding only its first 4 s (the rest
    lost) says the wall time of that part is not recorded, instead of a real-time factor that
    divides 4 s by the whole run's wall time."""
    whole = rejudge.reevaluate(intact)
    assert whole.metrics["wall_seconds"] > 0 and "x real time" in whole.report()
    part = replay.read_recording(log)
    for name in ("plant", "mcu"):
        keep = part.streams[name]["t"] <= 4.0
        part.streams[name] = {k: v[keep] for k, v in part.streams[name].items()}
    verdict = rejudge.reevaluate(part)
    report = verdict.report()
    assert verdict.metrics["wall_seconds"] == 0 and "real time)" not in report
    assert "4.00 s simulated (wall time not recorded for this part; the whole run: 30.00 s simulated in" in report
    assert verdict.to_dict()["whole_run_sim_wall_s"][0] == pytest.approx(30.0)


def test_a_cut_before_any_sample_of_either_stream_is_judged_not_a_traceback(config) -> None:
    """Damage can leave a killed run's recording with its config but no plant and no MCU row: the
    verdict is "no samples were recorded", not a KeyError from the MCU checks it never made."""
    from hilbench.core.status import RunStatus
    from hilbench.record.rejudge import reevaluate
    from hilbench.record.replay import Recording

    empty = {"t": np.zeros(0)}
    recording = Recording(path=Path("cut.rrd"), size_bytes=1, format_version="", info={}, status=RunStatus.ABORTED,
                          truncated=True, truncation="cut", streams={"plant": dict(empty), "mcu": dict(empty)},
                          events=[], recorded_verdict=None, chunks=0, config=config)
    verdict = reevaluate(recording)
    assert not verdict.passed
    assert [check.name for check in verdict.checks] == ["recorded"]


def test_a_damaged_recording_that_lost_its_verdict_never_exits_0(intact: replay.Recording, monkeypatch, capsys) -> None:
    """Damage can take the verdict event with most of the rows: what survives may re-evaluate as
    a pass (one plant row, 200 MCU rows), which is no verdict of the run: exit 1, and it says so."""
    import dataclasses

    from hilbench.front.cli import main

    damaged = dataclasses.replace(intact, recorded_verdict=None, damaged={"plant": [(0.0, 29.0)]})
    monkeypatch.setattr(replay, "read_recording", lambda path: damaged)
    assert main(["replay", str(intact.path)]) == EXIT_FAIL
    assert "the recording is damaged" in capsys.readouterr().out
