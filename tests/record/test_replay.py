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

from hilbench.front.cli import EXIT_FAIL, EXIT_PASS, EXIT_USAGE, main
from hilbench.record import redrive, rejudge, replay, rrd_frames
from hilbench.record.digests import _verify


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


@pytest.mark.slow
def test_replay_csv_is_byte_identical_to_the_run_csv(run_dir, log, tmp_path):
    where, _ = run_dir
    assert main(["replay", str(log), "--csv", str(tmp_path / "replay.csv")]) == EXIT_PASS
    assert (tmp_path / "replay.csv").read_bytes() == (where / "run.csv").read_bytes()
    with open(tmp_path / "replay.csv", newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows[0][:5] == ["t", "v", "omega", "x", "theta"] and len(rows) == 30002
    table = np.genfromtxt(tmp_path / "replay.csv", delimiter=",", names=True)
    assert table["t"][-1] == pytest.approx(30.0)


@pytest.mark.slow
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


@pytest.mark.slow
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
    assert "3000 ticks (recorded 3000)" in out and "DAC 0 codes (0 V, 0 frames differ), u1 0.00 codes" in out
    assert "redrive: PASS (within 1 DAC code)" in out


@pytest.mark.slow
def test_redrive_with_the_python_oracle_against_the_c_firmware_is_within_one_dac_code(log, capsys):
    """The C firmware (float32) and the Python oracle (float64) keep the parity bound, one DAC code:
    the default tolerance is that bound, in codes, not 1e-6 V."""
    assert main(["replay", str(log), "--redrive", "--controller", "python"]) == EXIT_PASS
    out = capsys.readouterr().out
    assert "redrive: PASS (within 1 DAC code)" in out
    result = redrive.redrive(replay.read_recording(log), controller="python")
    assert result.max_dac_diff_codes <= redrive.PARITY_DAC_CODES and result.max_dac_diff_volts < 0.01
    assert main(["replay", str(log), "--redrive", "--tolerance", "-1"]) == EXIT_USAGE


@pytest.mark.slow
def test_redrive_of_a_changed_design_shows_how_far_it_departs_without_failing(log, capsys):
    """The README's `--redrive --set controller.Qy=20`: a what-if, not a failure."""
    assert main(["replay", str(log), "--redrive", "--set", "controller.Qy=20.0"]) == EXIT_PASS
    out = capsys.readouterr().out
    result = redrive.redrive(replay.read_recording(log), overrides=["controller.Qy=20.0"])
    assert result.max_dac_diff_volts > 0.01 and result.design_hash != result.recorded_design_hash
    assert result.max_dac_diff_codes > 1 and result.dac_frames_differing > 0
    assert "redrive: FAIL" not in out and "redrive: PASS" not in out
    assert (f"redrive: the design with controller.Qy=20.0 departs from the recorded commands by up to "
            f"{result.max_dac_diff_codes} DAC codes") in out


@pytest.mark.slow
def test_replay_never_writes_into_the_recording(log, tmp_path):
    before = log.read_bytes()
    main(["replay", str(log), "--csv", str(tmp_path / "a.csv")])
    assert log.read_bytes() == before


@pytest.mark.slow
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


@pytest.mark.slow
def test_a_file_cut_mid_frame_is_read_up_to_the_cut_and_called_truncated(log, tmp_path, capsys):
    data = log.read_bytes()
    path = tmp_path / "cut.rrd"
    path.write_bytes(data[: len(data) // 2 + 7])   # almost surely inside a frame
    scan = rrd_frames.scan_frames(path.read_bytes())
    assert 0 < scan.cut_bytes < 2_000_000 and not scan.skipped and scan.frames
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
    _usage_error(["replay", str(log), "--csv", str(tmp_path / "no" / "dir" / "x.csv")], capsys,
                 "cannot write the CSV")
    _usage_error(["replay", str(log), "--mat", str(tmp_path)], capsys, "is a folder, expected the MAT capture file")
    _usage_error(["replay", str(log), "--png", str(tmp_path / "missing" / "x.png")], capsys,
                 "cannot write the PNG figure")


@pytest.mark.parametrize("option", ["--json", "--csv", "--mat", "--png"])
def test_replay_write_failures_are_one_line_and_exit_2(log, readonly_dir, capsys, option):
    """A read-only folder (found before replay reads anything) and a full disk (/dev/full: every
    write fails with ENOSPC) give one line of ours and the exit code of every other write failure."""
    _usage_error(["replay", str(log), option, str(readonly_dir / "out.png")], capsys, "cannot write the")
    if option == "--png":
        return   # /dev/full has no extension to choose a figure's format by (test_record_figure.py)
    assert main(["replay", str(log), option, "/dev/full"]) == EXIT_USAGE
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "/dev/full: cannot write the" in err and "No space left on device" in err, err
    assert "Reader needs file name" not in err and "Traceback" not in err


def test_frame_scanner_keeps_only_whole_frames():
    frames = b"RRF2" + bytes([0, 41, 0, 0, 1, 2, 0, 0])
    for payload in (b"a" * 5, b"b" * 9):
        frames += struct.pack("<QQ", 2, len(payload)) + payload
    scan = rrd_frames.scan_frames(frames + struct.pack("<QQ", 2, 100) + b"c" * 10)
    assert [(offset, kind, n) for offset, kind, n in scan.frames] == [(12, 2, 5), (33, 2, 9)]
    assert scan.cut_bytes == 26 and not scan.skipped and not scan.ended


def test_frame_scanner_skips_a_destroyed_header_and_finds_the_next_frame():
    """Frames after a damaged one are found again by their payload's opening (the store id)."""
    store_id = b"\n4\x08\x02\x12$" + b"r" * 36
    head = b"RRF2" + bytes([0, 41, 0, 0, 1, 2, 0, 0])
    good = [store_id + bytes([i]) * 20 for i in range(3)]
    frames = [struct.pack("<QQ", 2, len(p)) + p for p in good]
    data = head + frames[0] + b"\xff" * 16 + good[1] + frames[2]   # the second frame's header destroyed
    scan = rrd_frames.scan_frames(data)
    assert [o for o, _, _ in scan.frames] == [12, 12 + 2 * len(frames[0])]
    assert scan.skipped == [(12 + len(frames[0]), 12 + 2 * len(frames[0]))] and scan.cut_bytes == 0


@pytest.mark.slow
def test_a_recording_cut_anywhere_is_read_or_refused_cleanly(log, tmp_path):
    """Wherever a kill cuts the file: a truncated recording with its run info, or one clear error."""
    from hilbench.core.errors import RecordingError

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


def test_a_fifo_or_a_device_is_refused_not_read(tmp_path):
    """A FIFO would block the reader forever: anything but a regular file is refused at once."""
    fifo = tmp_path / "pipe.rrd"
    os.mkfifo(fifo)
    for path in (fifo, Path("/dev/null")):
        out = subprocess.run([sys.executable, "-m", "hilbench", "replay", str(path)], cwd=tmp_path,
                             capture_output=True, text=True, timeout=60)   # fails a reader that blocks
        assert out.returncode == EXIT_USAGE, out.stdout + out.stderr
        assert "not a regular file" in out.stderr and out.stderr.count("\n") == 1


@pytest.mark.slow
def test_rerun_log_lines_do_not_reach_the_user(tmp_path):
    """rerun's Rust side logs (ANSI-coloured even into a pipe) when a sink fails, e.g. a viewer that
    went away; hilbench turns that off when it imports rerun (HILBENCH_RERUN_LOG brings it back)."""
    script = ("from hilbench.record.rerun_recorder import import_rerun, free_port\n"
              "rr = import_rerun()\n"
              "rec = rr.RecordingStream('hilbench')\n"
              "rec.set_sinks(rr.GrpcSink(f'rerun+http://127.0.0.1:{free_port()}/proxy'))\n"
              "rec.log('x', rr.Scalars(1.0))\n"
              "rec.set_sinks()\n")
    env = {k: v for k, v in os.environ.items() if k not in ("RUST_LOG", "HILBENCH_RERUN_LOG")}
    quiet = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, env=env)
    assert quiet.returncode == 0 and quiet.stderr == "", quiet.stderr
    loud = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                          env={**env, "HILBENCH_RERUN_LOG": "warn"})
    assert "re_grpc_client" in loud.stderr   # the test sees the lines it says are gone


# -- damaged recordings: block checksums --------------------------------

def _damaged(log: Path, tmp_path: Path, name: str, edit) -> Path:
    data = bytearray(log.read_bytes())
    edit(data)
    path = tmp_path / name
    path.write_bytes(bytes(data))
    return path


def _kept_rows_are_the_recorded_ones(rec, intact) -> None:
    """Whatever a damaged file still yields is bit-exact what the run recorded at those times."""
    for stream in ("plant", "mcu"):
        good, got = intact.streams[stream], rec.streams[stream]
        rows = np.searchsorted(good["t"], got["t"])
        assert np.array_equal(good["t"][rows], got["t"])
        for column, values in got.items():
            assert np.array_equal(good[column][rows], values, equal_nan=True), (stream, column)


def _damaged_spans(rec, stream: str) -> list[tuple[float, float]]:
    return rec.damaged.get(stream, [])


@pytest.mark.slow
def test_an_intact_recording_says_its_blocks_match_their_checksums(log):
    out = subprocess.run([sys.executable, "-m", "hilbench", "replay", str(log)], capture_output=True, text=True,
                         timeout=120)
    assert "integrity: every block matches it" in out.stdout and out.returncode == EXIT_PASS
    rec = replay.read_recording(log)
    assert rec.checksums and not rec.is_damaged and not rec.unverified


@pytest.mark.slow
def test_zeroed_64k_in_the_middle_is_reported_as_damaged_time_ranges_and_the_rest_is_kept(log, tmp_path, capsys):
    intact = replay.read_recording(log)
    middle = log.stat().st_size // 2
    path = _damaged(log, tmp_path, "zeroed.rrd", lambda d: d.__setitem__(slice(middle, middle + 65536), bytes(65536)))
    assert main(["replay", str(path), "--json", str(tmp_path / "v.json")]) == EXIT_FAIL
    out = capsys.readouterr().out
    assert "integrity: DAMAGED" in out and "the same" not in out and "not compared: the recording is damaged" in out
    import json

    assert json.loads((tmp_path / "v.json").read_text())["damaged_s"]
    rec = replay.read_recording(path)
    assert rec.is_damaged and rec.damaged
    spans = [s for stream in rec.damaged.values() for s in stream]
    assert all(b - a <= 2.0 for a, b in spans), spans   # a 64 KB hole costs a block or two, not the run
    plant = rec.streams["plant"]
    assert plant["t"].size >= 30001 - 3000
    first_lost = min(a for a, _ in spans)
    assert np.count_nonzero(plant["t"] < first_lost - 1e-9) == int(round(first_lost / 0.001))   # all frames before
    assert plant["t"][-1] == pytest.approx(30.0)   # and the frames after it
    _kept_rows_are_the_recorded_ones(rec, intact)


@pytest.mark.slow
def test_one_flipped_bit_in_a_value_drops_exactly_its_block(log, tmp_path, capsys):
    intact = replay.read_recording(log)
    t = intact.streams["plant"]["t"]
    row = int(np.searchsorted(t, 15.0005))
    data = log.read_bytes()
    # the ten x values from that row on, as the file holds them (float64, little endian)
    needle = intact.streams["plant"]["x"][row:row + 10].astype("<f8").tobytes()
    at = data.find(needle)
    assert at > 0, "plant/x is not stored uncompressed: the test cannot aim its bit flip"
    path = _damaged(log, tmp_path, "flipped.rrd", lambda d: d.__setitem__(at + 3, d[at + 3] ^ 0x04))
    assert main(["replay", str(path)]) == EXIT_FAIL
    out = capsys.readouterr().out
    assert "integrity: DAMAGED" in out and "plant t = " in out
    rec = replay.read_recording(path)
    (a, b), = rec.damaged["plant"]
    assert a <= t[row] <= b and b - a <= 1.0
    assert rec.streams["plant"]["t"].size == 30001 - int(round((b - a) / 0.001)) - 1
    assert not rec.damaged.get("mcu")
    _kept_rows_are_the_recorded_ones(rec, intact)


@pytest.mark.slow
def test_a_destroyed_frame_header_mid_file_loses_that_frame_only(log, tmp_path):
    intact = replay.read_recording(log)
    data = log.read_bytes()
    frames = [f for f in rrd_frames.scan_frames(data).frames if f[1] == 2]
    offset = frames[len(frames) // 2][0]
    path = _damaged(log, tmp_path, "header.rrd", lambda d: d.__setitem__(slice(offset, offset + 16), bytes(16)))
    rec = replay.read_recording(path)
    assert rec.damaged_bytes > 0 and rec.is_damaged
    assert sum(v["t"].size for v in rec.streams.values()) >= 30001 + 3000 - 1001   # at most one block lost
    _kept_rows_are_the_recorded_ones(rec, intact)


@pytest.mark.slow
def test_random_damage_never_yields_altered_rows(log, tmp_path):
    """Zeroed or bit-flipped anywhere past its first frames: the file is read, the damage is
    reported, and every row it still yields is the recorded one."""
    from hilbench.core.errors import RecordingError

    intact = replay.read_recording(log)
    data = log.read_bytes()
    rng = np.random.default_rng(12)
    for i, at in enumerate(rng.integers(200_000, len(data) - 100, size=8).tolist()):
        def edit(d, at=at, i=i):
            if i % 2:
                d[at] ^= 1 << (i % 8)
            else:
                d[at:at + 4096] = bytes(len(d[at:at + 4096]))
        path = _damaged(log, tmp_path, f"random{i}.rrd", edit)
        try:
            rec = replay.read_recording(path)
        except RecordingError as exc:
            pytest.fail(f"damage at {at} lost the whole recording: {exc}")
        _kept_rows_are_the_recorded_ones(rec, intact)


@pytest.mark.slow
def test_a_half_file_says_what_it_knows(log, tmp_path):
    """Cut in half: the wall time is unknown, not 'infx real time'; the MCU checks of an emulated
    run are not 'not observable on this rig'; controller_ran compares over the time both streams
    cover (one stream lags the other in the file)."""
    data = log.read_bytes()
    for name, size in (("half.rrd", len(data) // 2), ("start.rrd", 400_000)):
        path = tmp_path / name
        path.write_bytes(data[:size])
        # A guard against a hang only (a loaded machine takes minutes to restart the decoding child).
        out = subprocess.run([sys.executable, "-m", "hilbench", "replay", str(path)], capture_output=True,
                             text=True, timeout=600)
        assert out.returncode == EXIT_FAIL and "TRUNCATED" in out.stdout, out.stdout + out.stderr
        assert "inf" not in out.stdout and "wall time not recorded" in out.stdout
        assert "not observable on this rig" not in out.stdout
        rec = replay.read_recording(path)
        verdict = rejudge.reevaluate(rec)
        checks = {c.name: c for c in verdict.checks}
        if not rec.streams["plant"]["t"].size:
            # The MCU stream is sent first (a full disk then still keeps it): a cut this early
            # holds no plant row, and the verdict says so instead of judging anything.
            assert not checks["recorded"].passed and "no samples were recorded" in out.stdout
        elif rec.streams["mcu"]["t"].size:
            assert checks["controller_ran"].passed, checks["controller_ran"]
        else:
            assert "controller_ran" not in checks and "not in the recording (cut before any MCU row)" in out.stdout
        assert verdict.metrics["overruns"] == 0


def test_a_column_never_recorded_is_not_counted_as_overruns(log):
    """A kill in a stream's first send leaves a column NaN on every row: rt_overrun NaN is not 1."""
    rec = replay.read_recording(log)
    plant = rec.streams["plant"]
    plant["rt_overrun"] = np.full(plant["t"].size, np.nan)
    plant["lateness_s"] = np.full(plant["t"].size, np.nan)
    verdict = rejudge.reevaluate(rec)
    assert verdict.metrics["overruns"] == 0 and verdict.metrics["lateness_s_max"] == 0


def test_the_event_count_is_the_number_of_events_listed(log, capsys):
    main(["replay", str(log)])
    out = capsys.readouterr().out
    count = int(out.split("events: ")[1].split()[0])
    listed = [line for line in out.splitlines() if line.startswith("    t = ")]
    assert count == len(listed) == 3


def test_a_damaged_recorded_config_is_not_used(tmp_path, capsys, monkeypatch):
    """The config's text carries its own CRC-32: a config whose text does not match it (damage that
    still parses, e.g. a changed limit) is reported, not used to judge the run. (The static info is
    compressed in the file, so the test writes a checksum that does not match instead of aiming a
    bit flip.)"""
    import zlib

    from hilbench.front.assemble import run_scenario
    from hilbench.config import load_config
    from hilbench.record import rerun_recorder

    class DamagedConfigCrc:
        @staticmethod
        def crc32(data, value=0):
            real = zlib.crc32(data, value)
            return real ^ 1 if bytes(data[:8]) == b'{"name":' else real

    path = tmp_path / "config.rrd"
    with monkeypatch.context() as patch:
        patch.setattr(rerun_recorder, "zlib", DamagedConfigCrc)
        run_scenario(load_config(), duration_s=0.3, recorders=[rerun_recorder.RerunRecorder(path)])
    assert main(["replay", str(path)]) == EXIT_FAIL
    assert "verdict: cannot re-evaluate (the recorded config fails its checksum" in capsys.readouterr().out


def test_a_send_lost_with_its_digest_is_damage_but_a_gap_the_digests_vouch_for_is_not():
    """Blocks and digest of one send gone: the steps between its neighbours are named. A gap the
    run itself left (a rig's missed replies) is in no digest's blocks and is not called damage."""
    import json

    from hilbench.record.rerun_recorder import block_crc

    def block(entity, steps):
        values = steps * 0.5
        return (steps, values), [entity, int(steps[0]), int(steps[-1]), int(steps.size), block_crc(steps, values)]

    parts, digests = {}, []
    for send, steps in enumerate((np.arange(0, 100), np.arange(100, 200), np.r_[200:250, 260:300])):
        part, entry = block("plant/x", steps)
        digests.append(json.dumps({"send": send, "blocks": [entry]}))
        if send != 1:
            parts.setdefault("plant/x", []).append(part)
    checked = _verify(parts, [digests[0], digests[2]])
    assert checked.lost_sends == {"plant": [(100, 199)]} and not checked.damaged
    assert [p[0].size for p in parts["plant/x"]] == [100, 90]   # both kept: they match their digests


def test_a_recording_without_checksums_says_so(tmp_path, capsys, monkeypatch):
    """Recordings from before the digests: read as before, and the summary says damage inside a
    block would go unnoticed (it does not claim they are intact)."""
    from hilbench.front.assemble import run_scenario
    from hilbench.config import load_config
    from hilbench.record import rerun_recorder

    path = tmp_path / "old.rrd"
    with monkeypatch.context() as patch:   # the recorder as it was: no digests, no integrity key
        patch.setattr(rerun_recorder, "INTEGRITY", "")
        patch.setattr(rerun_recorder.RerunRecorder, "_sealed", lambda self, items: items)
        run_scenario(load_config(), duration_s=0.3, recorders=[rerun_recorder.RerunRecorder(path)])
    main(["replay", str(path)])
    out = capsys.readouterr().out
    assert "integrity: no block checksums" in out and "DAMAGED" not in out
    rec = replay.read_recording(path)
    assert not rec.checksums and not rec.is_damaged and rec.streams["plant"]["t"].size == 301


def test_events_carry_checksums_too(tmp_path, capsys, monkeypatch):
    """An event whose text no longer matches its digest is dropped and counted, not shown as the run's."""
    from hilbench.front.assemble import run_scenario
    from hilbench.config import load_config
    from hilbench.record import rerun_recorder

    real = rerun_recorder.event_crc
    path = tmp_path / "events.rrd"
    with monkeypatch.context() as patch:   # the stop event's digest no longer matches its text
        patch.setattr(rerun_recorder, "event_crc",
                      lambda step, text: real(step, text) ^ (1 if text.startswith("stop:") else 0))
        run_scenario(load_config(), duration_s=0.3, recorders=[rerun_recorder.RerunRecorder(path)])
    rec = replay.read_recording(path)
    kinds = [e.kind for e in rec.events]
    assert "stop" not in kinds and {"start", "trigger", "verdict"} <= set(kinds)
    assert rec.events_lost == 1 and rec.is_damaged and not rec.damaged
    main(["replay", str(path)])
    out = capsys.readouterr().out
    assert "integrity: DAMAGED, no signal rows lost" in out and "1 event(s) lost" in out


@pytest.mark.slow
def test_a_flipped_option_byte_in_the_file_header_loses_no_rows(log, tmp_path):
    """The header's option bytes (compression, serializer) say how every frame decodes: damaged,
    they are retried as the writer sets them, and the whole recording is read back."""
    intact = replay.read_recording(log)
    path = _damaged(log, tmp_path, "options.rrd", lambda d: d.__setitem__(8, d[8] ^ 0x02))
    rec = replay.read_recording(path)
    assert rec.is_damaged and not rec.damaged and rec.damaged_bytes == 4
    assert rec.streams["plant"]["t"].size == 30001 and rec.streams["mcu"]["t"].size == 3000
    _kept_rows_are_the_recorded_ones(rec, intact)


FIND_CRASH = """
import sys
from pathlib import Path
from rerun.chunk import RrdReader
from hilbench.record import rrd_frames

data = Path(sys.argv[1]).read_bytes()
scan = rrd_frames.scan_frames(data)
lead = data[:rrd_frames.HEADER_BYTES] + b"".join(data[o:o + 16 + n] for o, k, n in scan.frames if k == 1)
o, _, n = [f for f in scan.frames if f[1] == 2 and f[2] > 4000][len(scan.frames) // 4]
part = Path(sys.argv[2])
for pos in range(o + 16 + 64, o + 16 + n):
    for bit in range(8):
        frame = bytearray(data[o:o + 16 + n])
        frame[pos - o] ^= 1 << bit
        print(pos, bit, flush=True)
        part.write_bytes(lead + bytes(frame))
        try:
            list(RrdReader(part).stream())
        except Exception:
            pass
"""


@pytest.mark.slow
def test_a_frame_that_crashes_rerun_s_decoder_does_not_crash_replay(log, tmp_path):
    """Some damaged frames make rerun's decoder panic and abort the process (a Rust panic in the
    Arrow reader, seen in fuzzing). Replay finds out which frames decode in a child process, so
    only that child dies: the damaged frame is dropped and the rest of the recording is read."""
    search = subprocess.run([sys.executable, "-c", FIND_CRASH, str(log), str(tmp_path / "probe.rrd")],
                            capture_output=True, text=True, timeout=600, env={**os.environ, "RUST_LOG": "off"})
    if search.returncode >= 0:
        pytest.skip("no bit flip in the chosen frame crashes rerun's decoder (a rerun that no longer panics)")
    pos, bit = map(int, search.stdout.split()[-2:])
    path = _damaged(log, tmp_path, "crashing.rrd", lambda d: d.__setitem__(pos, d[pos] ^ (1 << bit)))
    out = subprocess.run([sys.executable, "-m", "hilbench", "replay", str(path)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == EXIT_FAIL, (out.returncode, out.stdout[-2000:], out.stderr[-2000:])
    assert "integrity: DAMAGED" in out.stdout and "panicked" not in out.stderr
    rec = replay.read_recording(path)
    assert rec.damaged_bytes > 0 and rec.streams["plant"]["t"].size > 25000
    _kept_rows_are_the_recorded_ones(rec, replay.read_recording(log))
