"""The hand-in figure: title with the design and the verdict, the verdict's limits, the observer error,
changes marked on the time axis, formats by extension, bad paths."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from PIL import Image

from hilbench.front.assemble import run_scenario
from hilbench.front.cli import EXIT_FAIL, EXIT_USAGE, main
from hilbench.config import load_config
from hilbench.record import replay
from hilbench.record.base import Event
from hilbench.record.figure import CHANGE_COLOR, LIMIT_COLOR, draw_figure, estimation_errors, figure_export, title_lines
from hilbench.record.measurement import ExportRecorder, Measurement

DURATION_S = 2.0


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    path = tmp_path_factory.mktemp("figure") / "run.rrd"
    assert main(["run", "--duration", str(DURATION_S), "--log", str(path)]) in (0, 1)
    return replay.read_recording(path)


@pytest.fixture(scope="module")
def measurement(recording):
    return Measurement.from_recording(recording)


def _axes(fig):
    return [ax for sub in fig.subfigs for ax in sub.axes]


def _axes_titled(fig, start):
    [ax] = [ax for ax in _axes(fig) if ax.get_title(loc="left").startswith(start)]
    return ax


def _horizontal_lines(ax):
    out = {}
    for line in ax.lines:
        x, y = (np.asarray(v, dtype=float) for v in line.get_data())
        if y.size == 2 and y[0] == y[1] and tuple(x) == (0.0, 1.0):
            out[float(y[0])] = line
    return out


def _vertical_lines(ax, color):
    xs = []
    for line in ax.lines:
        x, y = (np.asarray(v, dtype=float) for v in line.get_data())
        if x.size == 2 and x[0] == x[1] and tuple(y) == (0.0, 1.0) and line.get_color() == color:
            xs.append(float(x[0]))
    return xs


def test_the_title_has_the_design_and_the_verdict(measurement, recording):
    headline, design, run = title_lines(measurement)
    verdict = "PASS" if measurement.passed else "FAIL"
    assert headline.startswith(f"type1_dc — {verdict}")
    assert recording.info["design_hash"] in design
    for part in ("N = 20", "T = 10 ms", "Qy = 10", "Ru = 0.01"):
        assert part in design
    assert "run completed" in run and "C firmware (host build) on the emulated MCU" in run
    assert "C firmware's ARM ELF in qemu-system-arm" in title_lines(dataclasses.replace(measurement, target="qemu"))[2]
    rig = dataclasses.replace(measurement, controller="board", target="rig", transport="serial shim on /dev/ttyACM0")
    assert "the board's own firmware, real time over serial shim on /dev/ttyACM0" in title_lines(rig)[2]
    fig = draw_figure(measurement)
    assert fig.get_suptitle() == headline
    assert design in fig.subfigs[0].get_suptitle()


def test_a_failed_check_is_named_in_the_title_and_its_limit_drawn_red(tmp_path):
    config = load_config(None, ["verdict.theta_max_abs_rad=0.04"])   # the start transient leans further
    path = tmp_path / "fail.rrd"
    assert main(["run", "--duration", "1", "--set", "verdict.theta_max_abs_rad=0.04", "--log", str(path)]) == EXIT_FAIL
    measurement = Measurement.from_recording(replay.read_recording(path))
    headline, _, run = title_lines(measurement)
    assert "FAIL" in headline and "failed: theta_bounded" in run
    ax = _axes_titled(draw_figure(measurement), "Pendulum angle")
    lines = _horizontal_lines(ax)
    assert {0.04, -0.04} <= set(lines) and lines[0.04].get_color() == LIMIT_COLOR
    theta = measurement.streams["plant"]["theta"]
    outside = int(np.count_nonzero(np.abs(theta) > 0.04))
    assert outside > 0 and f"outside the limit ({outside} samples)" in [ln.get_label() for ln in ax.lines]
    low, high = ax.get_ylim()
    assert low <= theta.min() and theta.max() <= high   # every sample on the plot, not cut at the band
    assert config.verdict.theta_max_abs_rad == 0.04


def test_the_verdicts_limits_are_drawn(measurement):
    fig = draw_figure(measurement)
    theta = _horizontal_lines(_axes_titled(fig, "Pendulum angle"))
    assert {0.35, -0.35} <= set(theta)
    u_axes = _axes_titled(fig, "Armature voltage")
    assert {12.0, -12.0} <= set(_horizontal_lines(u_axes))
    assert u_axes.get_legend() is None   # a legend only says which samples broke a bound
    notes = [t.get_text() for t in _axes_titled(fig, "Pendulum angle").texts]
    assert any("max |θ|" in n and "limit 0.35" in n for n in notes)
    assert any("mean |v − v*|" in t.get_text() for t in _axes_titled(fig, "Cart velocity").texts)


def test_the_observer_error_is_the_estimate_minus_the_state_one_period_later(measurement, recording):
    """Computed here from the two streams, it equals what the rerun recorder derived live."""
    errors = estimation_errors(measurement)
    assert set(errors) == {"theta", "omega", "v", "x", "current"}
    recorded = recording.extra["estimation_error"]
    for state, (t, err) in errors.items():
        assert t.size > 0
        assert np.allclose(t, recorded["t"] + measurement.task_period_s) and np.array_equal(err, recorded[state])
    fig = draw_figure(measurement)
    observer = fig.subfigs[1]
    assert "Observer error" in observer.get_suptitle() and len(observer.axes) == 5
    assert all(ax.lines[-1].get_xydata().shape[0] == errors["theta"][0].size for ax in observer.axes)


def test_changes_are_marked_on_every_time_axis_and_listed(measurement):
    changes = [Event(0.5, "calibration", "controller.Ru: 0.01 -> 0.05"), Event(1.2, "push", "impulse 0.2 N s")]
    changed = dataclasses.replace(measurement, events=[*measurement.events, *changes])
    fig = draw_figure(changed)
    for ax in _axes(fig):
        assert _vertical_lines(ax, CHANGE_COLOR) == [0.5, 1.2]
    listed = " ".join(t.get_text() for t in fig.subfigs[2].texts)
    assert "calibration: controller.Ru: 0.01 -> 0.05" in listed and "push: impulse 0.2 N s" in listed
    # the run's own events (start, trigger, stop, verdict) are not changes
    plain = draw_figure(measurement)
    assert all(_vertical_lines(ax, CHANGE_COLOR) == [] for ax in _axes(plain))
    assert not any("Changes" in t.get_text() for t in plain.subfigs[2].texts)


@pytest.mark.slow
@pytest.mark.parametrize("suffix, magic", [(".png", b"\x89PNG\r\n\x1a\n"), (".pdf", b"%PDF-"), (".svg", b"<?xml")])
def test_the_format_follows_the_extension(recording, tmp_path, suffix, magic):
    path = tmp_path / f"figure{suffix}"
    assert main(["replay", str(recording.path), "--png", str(path)]) in (0, 1)
    data = path.read_bytes()
    assert data.startswith(magic) and len(data) > 20_000
    if suffix == ".svg":
        assert b"<svg" in data[:2000]
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]   # no temporary file left


@pytest.mark.slow
def test_the_png_says_what_it_shows_in_its_metadata(recording, measurement, tmp_path):
    path = tmp_path / "figure.png"
    assert main(["replay", str(recording.path), "--png", str(path)]) in (0, 1)
    with Image.open(path) as image:
        assert image.size[0] > 1200 and image.size[1] > 1000
        title = image.text["Title"]
    assert recording.info["design_hash"] in title and title_lines(measurement)[0] in title


def test_run_png_draws_the_runs_figure_even_when_it_is_interrupted(tmp_path):
    def interrupt(t_s: float, duration_s: float) -> None:
        if t_s > 0.5:
            raise KeyboardInterrupt

    path = tmp_path / "aborted.svg"
    result = run_scenario(load_config(), duration_s=2.0, recorders=[ExportRecorder([figure_export(path)])], progress=interrupt)
    assert result.outcome.status == "aborted"
    assert path.read_bytes().startswith(b"<?xml")


def test_run_png_shortcut(tmp_path, capsys):
    path = tmp_path / "run.pdf"
    assert main(["run", "--duration", "1", "--no-log", "--png", str(path)]) in (0, 1)
    assert path.read_bytes().startswith(b"%PDF-") and f"figure written to {path}" in capsys.readouterr().out


def test_an_empty_recording_still_draws(measurement):
    empty = dataclasses.replace(measurement, streams={"plant": {"t": np.zeros(0)}, "mcu": {"t": np.zeros(0)}},
                                verdict=None, status="truncated")
    fig = draw_figure(empty)
    assert "NO VERDICT" in fig.get_suptitle()


def test_bad_figure_paths_exit_2(recording, tmp_path, capsys):
    assert main(["replay", str(recording.path), "--png", str(tmp_path / "figure.docx")]) == EXIT_USAGE
    err = capsys.readouterr().err
    assert "cannot write a figure as .docx" in err and ".pdf" in err and ".svg" in err
    log = tmp_path / "never.rrd"
    assert main(["run", "--log", str(log), "--png", str(tmp_path / "figure")]) == EXIT_USAGE
    assert "no file extension to choose the figure's format by" in capsys.readouterr().err and not log.exists()
    assert main(["run", "--no-log", "--png", str(tmp_path / "no" / "f.png")]) == EXIT_USAGE
    assert "cannot write the PNG figure" in capsys.readouterr().err


def test_a_redesign_during_the_run_is_named_beside_the_starting_design(measurement):
    """The title's design is the one the run started with; a weight change says so and points at it."""
    redesign = Event(0.5, "calibration", "controller.Ru: [[0.01]] -> [[0.05]] (design d7f4 -> 945c)")
    push = Event(1.2, "calibration", "push 0.05 N s on the pendulum")
    _, design, _ = title_lines(dataclasses.replace(measurement, events=[*measurement.events, push, redesign]))
    assert design.startswith("at start: design ") and design.endswith("redesigned during the run: change 2")
    assert not title_lines(measurement)[1].startswith("at start")
