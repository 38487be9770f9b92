"""`hilbench replay`: same verdict as the run, exports that open in their own tools, redrive, bad input."""

from __future__ import annotations

import csv
import os
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.io

from hilbench.cli import EXIT_FAIL, EXIT_PASS, EXIT_USAGE, main
from hilbench.record import replay


def hilbench(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k != "HILBENCH_RUNS_DIR"}   # runs/ under cwd, as a user has it
    return subprocess.run([sys.executable, "-m", "hilbench", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300, env=env)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """The default `hilbench run` (the full scenario), as a fresh clone's user runs it."""
    where = tmp_path_factory.mktemp("clone")
    out = hilbench("run", "--csv", "run.csv", "--json", "run.json", cwd=where)
    assert out.returncode == EXIT_PASS, out.stdout + out.stderr
    return where, out


@pytest.fixture(scope="module")
def log(run_dir):
    where, out = run_dir
    logs = sorted((where / "runs").glob("*.rrd"))
    assert len(logs) == 1
    assert f"recording: runs/{logs[0].name}" in out.stdout
    return logs[0]


def test_default_run_leaves_a_recording_and_replay_gives_the_same_verdict(run_dir, log):
    where, _ = run_dir
    out = hilbench("replay", str(log.relative_to(where)), cwd=where)
    assert out.returncode == EXIT_PASS, out.stdout + out.stderr
    assert "verdict: PASS" in out.stdout and "recorded verdict: PASS, the same" in out.stdout
    assert "status: completed" in out.stdout and "stream plant: 30001 rows" in out.stdout


def test_replay_csv_is_byte_identical_to_the_run_csv(run_dir, log, tmp_path):
    where, _ = run_dir
    assert main(["replay", str(log), "--csv", str(tmp_path / "replay.csv")]) == EXIT_PASS
    assert (tmp_path / "replay.csv").read_bytes() == (where / "run.csv").read_bytes()
    with open(tmp_path / "replay.csv", newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows[0][:5] == ["t", "v", "omega", "x", "theta"] and len(rows) == 30002
    table = np.genfromtxt(tmp_path / "replay.csv", delimiter=",", names=True)
    assert table["t"][-1] == pytest.approx(30.0)


def test_mat_export_is_a_controldesk_like_capture(log, tmp_path):
    path = tmp_path / "capture.mat"
    assert main(["replay", str(log), "--mat", str(path)]) == EXIT_PASS
    mat = scipy.io.loadmat(path, squeeze_me=True, struct_as_record=False)
    capture = mat["capture"]
    t = np.asarray(capture.X.Data)
    assert t.shape == (30001,) and t[0] == 0.0 and t[-1] == pytest.approx(30.0)
    signals = {y.Name: y for y in capture.Y}
    assert {"theta", "v", "u_volts", "compute_s", "mu_theta"} <= set(signals)
    assert signals["theta"].Unit == "rad" and signals["u_volts"].Unit == "V"
    rec = replay.read_recording(log)
    assert np.array_equal(np.asarray(signals["theta"].Data), rec.streams["plant"]["theta"])
    # mcu signals are held between ticks on the plant raster
    held = np.asarray(signals["u_next_volts"].Data)
    assert np.isnan(held[:10]).all()
    assert held[10] == rec.streams["mcu"]["u_next_volts"][0] == held[19]


def test_png_export_is_an_image(log, tmp_path):
    import matplotlib.image

    path = tmp_path / "states.png"
    assert main(["replay", str(log), "--png", str(path)]) == EXIT_PASS
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    image = matplotlib.image.imread(path)
    assert image.shape[0] > 400 and image.shape[1] > 400 and np.std(image[..., 0]) > 0.01


def test_redrive_with_the_same_controller_matches_exactly(log, capsys):
    assert main(["replay", str(log), "--redrive"]) == EXIT_PASS
    out = capsys.readouterr().out
    assert "3000 ticks (recorded 3000)" in out and "DAC 0 V, u1 0 V" in out


def test_redrive_reports_a_changed_controller(log, capsys):
    assert main(["replay", str(log), "--redrive", "--set", "controller.Qy=20.0"]) == EXIT_FAIL
    out = capsys.readouterr().out
    result = replay.redrive(replay.read_recording(log), overrides=["controller.Qy=20.0"])
    assert result.max_dac_diff_volts > 0.01 and result.design_hash != result.recorded_design_hash
    assert "redrive: FAIL" in out


def test_replay_never_writes_into_the_recording(log, tmp_path):
    before = log.read_bytes()
    main(["replay", str(log), "--csv", str(tmp_path / "a.csv")])
    assert log.read_bytes() == before


def test_run_refuses_to_overwrite_a_recording_unless_forced(tmp_path):
    path = tmp_path / "keep.rrd"
    path.write_bytes(b"old run")
    out = hilbench("run", "--duration", "0.2", "--log", str(path), cwd=tmp_path)
    assert out.returncode == EXIT_USAGE and "already exists" in out.stderr and "Traceback" not in out.stderr
    assert path.read_bytes() == b"old run"
    out = hilbench("run", "--duration", "0.2", "--log", str(path), "--force", cwd=tmp_path)
    assert out.returncode == EXIT_FAIL   # 0.2 s is too short to settle: the verdict fails, the run records
    assert replay.read_recording(path).status == "completed"


def test_no_log_leaves_no_recording(tmp_path):
    out = hilbench("run", "--duration", "0.2", "--no-log", cwd=tmp_path)
    assert "recording" not in out.stdout and not (tmp_path / "runs").exists()


# -- bad input ------------------------------------------------------------------------------------

def _usage_error(args: list[str], capsys, match: str) -> None:
    assert main(args) == EXIT_USAGE
    err = capsys.readouterr().err
    assert match in err and "Traceback" not in err and err.count("\n") == 1, err


def test_missing_empty_and_foreign_files(tmp_path, capsys):
    _usage_error(["replay", str(tmp_path / "nope.rrd")], capsys, "no such recording")
    (tmp_path / "empty.rrd").write_bytes(b"")
    _usage_error(["replay", str(tmp_path / "empty.rrd")], capsys, "empty file")
    (tmp_path / "text.rrd").write_text("time,theta\n0,0\n")
    _usage_error(["replay", str(tmp_path / "text.rrd")], capsys, "not a rerun recording")
    _usage_error(["replay", str(tmp_path)], capsys, "is a directory")


def test_a_recording_from_a_newer_rerun_is_refused(log, tmp_path, capsys):
    data = bytearray(log.read_bytes())
    data[4:7] = bytes([0, 99, 0])   # format version 0.99.0
    path = tmp_path / "newer.rrd"
    path.write_bytes(bytes(data))
    _usage_error(["replay", str(path)], capsys, "newer than the installed rerun-sdk")


def test_a_rerun_file_hilbench_did_not_write_is_refused(tmp_path, capsys):
    import rerun as rr

    path = tmp_path / "other.rrd"
    rec = rr.RecordingStream("someone_else")
    rec.save(str(path))
    rec.log("points", rr.Scalars(1.0))
    rec.flush()
    rec.set_sinks()
    _usage_error(["replay", str(path)], capsys, "not one hilbench wrote")


def test_a_file_cut_inside_its_header_is_refused(log, tmp_path, capsys):
    path = tmp_path / "cut.rrd"
    path.write_bytes(log.read_bytes()[:8])
    _usage_error(["replay", str(path)], capsys, "truncated before the end of its header")


def test_a_file_cut_mid_frame_is_read_up_to_the_cut_and_called_truncated(log, tmp_path, capsys):
    data = log.read_bytes()
    path = tmp_path / "cut.rrd"
    path.write_bytes(data[: len(data) // 2 + 7])   # almost surely inside a frame
    prefix, cut = replay.salvage_frames(path)
    assert 0 < cut < 2_000_000 and prefix[:4] == b"RRF2"
    assert main(["replay", str(path)]) == EXIT_FAIL
    out = capsys.readouterr().out
    assert "TRUNCATED" in out and "last frame is incomplete" in out
    rec = replay.read_recording(path)
    # Less than the whole run, in whatever order the columns were sent (the compiled loop's 10 ms
    # run goes out in one send: the cut then keeps whole plant columns and loses the mcu stream).
    samples = {name: stream["t"].size for name, stream in rec.streams.items()}
    whole = {name: stream["t"].size for name, stream in replay.read_recording(log).streams.items()}
    assert rec.truncated and 0 < sum(samples.values()) < sum(whole.values())
    assert rec.streams["plant"]["t"].size == rec.streams["plant"]["theta"].size


def test_unwritable_export_paths(log, tmp_path, capsys):
    _usage_error(["replay", str(log), "--csv", str(tmp_path / "no" / "dir" / "x.csv")], capsys, "cannot write CSV")
    _usage_error(["replay", str(log), "--mat", str(tmp_path)], capsys, "is a directory, cannot write MAT")
    _usage_error(["replay", str(log), "--png", str(tmp_path / "missing" / "x.png")], capsys, "cannot write PNG")


def test_frame_scanner_keeps_only_whole_frames(tmp_path):
    frames = b"RRF2" + bytes([0, 41, 0, 0, 1, 2, 0, 0])
    for payload in (b"a" * 5, b"b" * 9):
        frames += struct.pack("<QQ", 2, len(payload)) + payload
    path = tmp_path / "f.rrd"
    path.write_bytes(frames + struct.pack("<QQ", 2, 100) + b"c" * 10)
    prefix, cut = replay.salvage_frames(path)
    assert prefix == frames and cut == 26


def test_a_recording_cut_anywhere_is_read_or_refused_cleanly(log, tmp_path):
    """Wherever a kill cuts the file: a truncated recording with its run info, or one clear error."""
    from hilbench.errors import RecordingError

    data = log.read_bytes()
    rng = np.random.default_rng(7)
    cuts = sorted({*rng.integers(12, len(data), size=14).tolist(), 13, 200, 5_000, 150_000})
    read = 0
    for cut in cuts:
        path = tmp_path / f"cut{cut}.rrd"
        path.write_bytes(data[:cut])
        try:
            rec = replay.read_recording(path)
        except RecordingError as exc:
            assert str(exc).startswith(str(path)), exc
            assert cut < 200_000, f"cut at {cut} of {len(data)} bytes lost the run info: {exc}"
            continue
        read += 1
        assert rec.truncated and rec.info["config_name"] == "type1_dc"
        plant = rec.streams["plant"]
        assert all(v.size == plant["t"].size for v in plant.values())
    assert read >= len(cuts) - 4


def test_a_stream_cut_in_its_first_send_still_has_every_column():
    """A SIGKILL can land while a stream's first block is being sent column by column: the
    columns that made it keep their rows, the others are NaN there, and the verdict still reads."""
    from hilbench.record.base import MCU_COLUMNS

    steps = np.arange(10, 110, 10)
    series = {"mcu/tick": [(steps, np.arange(1.0, 11.0))], "mcu/compute_s": [(steps, np.full(10, 1e-5))]}
    mcu = replay._stream("mcu", series, 0.001, MCU_COLUMNS)
    assert set(mcu) == set(MCU_COLUMNS)
    assert np.array_equal(mcu["tick"], np.arange(1.0, 11.0)) and np.allclose(mcu["t"], steps * 0.001)
    assert mcu["qp_converged"].size == 10 and np.all(np.isnan(mcu["qp_converged"]))
