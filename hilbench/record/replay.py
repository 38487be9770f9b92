"""Record layer: read a run's .rrd back, re-check its verdict, export it, re-drive a controller with it.

`read_recording` streams the chunks with `rerun.chunk.RrdReader` and rebuilds the loop's column
dicts (`STREAMS`), the run's static facts and its events. A recording whose status was never
closed, whose footer is missing, or whose last frame was cut (a killed run) is read as far as it
goes and marked truncated. Times are rebuilt from the `step` timeline (t = step * plant.dt, as the
loop computes them), so the re-evaluated verdict sees the very floats the live run saw.

Exports: CSV (the run CSV's plant columns), MAT shaped like a dSPACE ControlDesk capture
(`X` time vector, `Y` array of named signals), PNG state plots like the handout's Figure 1.
"""

from __future__ import annotations

import json
import os
import re
import struct
import tempfile
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from hilbench.config.schema import BenchConfig
from hilbench.errors import ConfigError, RecordingError
from hilbench.record.base import STREAMS, Event, EventKind, RecorderFailure
from hilbench.record.rerun_recorder import (
    DERIVED,
    ENTITY_EVENTS,
    ENTITY_INFO,
    ENTITY_STATUS,
    ENTITY_VERDICT,
    import_rerun,
    label,
)
from hilbench.scenario.status import RunStatus

FOURCC = b"RRF2"
HEADER_BYTES = 12          # FourCC, 4 version bytes (major, minor, patch, suffix), 4 option bytes
FRAME_HEADER_BYTES = 16    # u64 kind, u64 payload length, little endian
FRAME_KINDS_DATA = (1, 2, 3)   # store info, arrow chunk, blueprint activation; 0 ends a stream
# Recordings written before the run's target was recorded name it in `controller`: "qemu" was the
# C firmware in QEMU, "the board's (NAME rig)" a rig's board.
LEGACY_TARGET_CONTROLLERS = {"qemu": ("c", "qemu")}
LEGACY_BOARD_PREFIX = "the board's"


@dataclass
class Recording:
    """A recording read back: its static facts, streams as column dicts, events, how it ended."""

    path: Path
    size_bytes: int
    format_version: str
    info: dict[str, Any]
    status: RunStatus                 # completed, aborted, fault; truncated if never closed
    truncated: bool
    truncation: str                   # why it is called truncated ("" if complete)
    streams: dict[str, dict[str, np.ndarray]]
    events: list[Event]
    recorded_verdict: dict[str, Any] | None
    chunks: int
    config: BenchConfig | None = None
    config_error: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def duration_s(self) -> float:
        t = self.streams.get("plant", {}).get("t", np.zeros(0))
        return float(t[-1] - t[0]) if t.size else 0.0

    @property
    def controller(self) -> str:
        """The firmware that ran: c, python, or board (a rig's own)."""
        return _controller_and_target(self.info)[0]

    @property
    def target(self) -> str:
        """Where it ran: emulated, qemu, ... or rig."""
        return _controller_and_target(self.info)[1]

    def reason(self) -> str:
        """Why the run ended, as the run said (the event of its status), or why it is truncated."""
        if self.truncated and not self.status.closed:
            return f"recording truncated: {self.truncation}"
        if self.recorded_verdict and self.recorded_verdict.get("reason"):
            return str(self.recorded_verdict["reason"])
        for event in reversed(self.events):
            if event.kind == self.status:
                return event.message
        return ""


def _controller_and_target(info: Mapping[str, Any]) -> tuple[str, str]:
    controller = str(info.get("controller") or "")
    if "target" in info:
        return controller, str(info["target"])
    if controller in LEGACY_TARGET_CONTROLLERS:
        return LEGACY_TARGET_CONTROLLERS[controller]
    if controller.startswith(LEGACY_BOARD_PREFIX):
        return "board", "rig"
    return controller, "emulated"


def _version_tuple(text: str) -> tuple[int, ...]:
    return tuple(int(p) for p in re.findall(r"\d+", text)[:3])


def check_header(path: Path) -> tuple[str, int]:
    """The recording's format version and size; a clear error for a missing or foreign file."""
    if not path.exists():
        raise RecordingError(f"{path}: no such recording")
    if path.is_dir():
        raise RecordingError(f"{path}: is a directory, expected an .rrd recording")
    try:
        with open(path, "rb") as handle:
            head = handle.read(HEADER_BYTES)
        size = path.stat().st_size
    except OSError as exc:
        raise RecordingError(f"{path}: cannot read the recording ({exc.strerror})") from exc
    if len(head) < 4 or head[:4] != FOURCC:
        if len(head) == 0:
            raise RecordingError(f"{path}: empty file, not a rerun recording")
        raise RecordingError(f"{path}: not a rerun recording (expected the RRF2 header, got {head[:4]!r})")
    if len(head) < HEADER_BYTES:
        raise RecordingError(f"{path}: truncated before the end of its header ({size} bytes)")
    version = f"{head[4]}.{head[5]}.{head[6]}"
    rr = import_rerun()
    if _version_tuple(version)[:2] > _version_tuple(rr.__version__)[:2]:
        raise RecordingError(f"{path}: written by rerun {version}, newer than the installed rerun-sdk "
                             f"{rr.__version__}; install a rerun-sdk of at least {head[4]}.{head[5]} to read it")
    return version, size


def salvage_frames(path: Path) -> tuple[bytes, int]:
    """The longest prefix of whole frames (a killed writer can leave half a frame), and the bytes cut."""
    data = path.read_bytes()
    offset, good = 0, 0
    while offset + FRAME_HEADER_BYTES <= len(data) or data[offset:offset + 4] == FOURCC:
        if data[offset:offset + 4] == FOURCC:
            if offset + HEADER_BYTES > len(data):
                break
            offset += HEADER_BYTES
            good = offset
            continue
        kind, length = struct.unpack_from("<QQ", data, offset)
        end = offset + FRAME_HEADER_BYTES + length
        if kind not in FRAME_KINDS_DATA or end > len(data):
            break
        offset = good = end
    return data[:good], len(data) - good


def _first(rb: Any, column: str) -> Any:
    value = rb.column(column)[0].as_py()
    return value[0] if isinstance(value, list) and value else value


def _chunks(path: Path) -> tuple[list[Any], bool, str]:
    """All chunks of the file; (chunks, footer missing, salvage note)."""
    import_rerun()
    from rerun.chunk import RrdReader

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            chunks = list(RrdReader(path).stream())
            note = ""
        except (RuntimeError, ValueError, OSError) as exc:
            prefix, cut = salvage_frames(path)
            if len(prefix) <= HEADER_BYTES:
                raise RecordingError(f"{path}: not a readable rerun recording ({exc})") from exc
            with tempfile.TemporaryDirectory(prefix="hilbench-salvage-") as tmp:
                part = Path(tmp) / "prefix.rrd"
                part.write_bytes(prefix)
                try:
                    chunks = list(RrdReader(part).stream())
                except (RuntimeError, ValueError, OSError) as exc2:
                    raise RecordingError(f"{path}: not a readable rerun recording ({exc2})") from exc2
            note = f"its last frame is incomplete ({cut} bytes cut off)"
    footer_missing = any("no footer" in str(w.message) for w in caught)
    return chunks, footer_missing, note


def read_recording(path: str | Path) -> Recording:
    """Read a hilbench .rrd (complete, aborted or truncated) into column dicts and metadata."""
    path = Path(path)
    version, size = check_header(path)
    chunks, footer_missing, salvage_note = _chunks(path)
    info: dict[str, Any] = {}
    status = ""
    verdict: dict[str, Any] | None = None
    events: list[tuple[int, Event]] = []
    series: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {}
    for chunk in chunks:
        entity = chunk.entity_path.lstrip("/")
        rb = chunk.to_record_batch()
        names = set(rb.schema.names)
        if chunk.is_static:
            if entity == ENTITY_INFO:
                info.update({n: _first(rb, n) for n in names if n != "rerun.controls.RowId"})
            elif entity == ENTITY_STATUS and "status" in names:
                status = str(_first(rb, "status"))
            elif entity == ENTITY_VERDICT and "verdict_json" in names:
                verdict = json.loads(str(_first(rb, "verdict_json")))
            continue
        if entity == ENTITY_EVENTS and "TextLog:text" in names:
            t_ns = rb.column("sim_time").cast("int64").to_numpy(zero_copy_only=False)
            for i, text in enumerate(rb.column("TextLog:text").to_pylist()):
                text = text[0] if isinstance(text, list) else str(text)
                kind, _, message = text.partition(": ")
                events.append((int(t_ns[i]), Event(t_ns[i] * 1e-9, kind, message)))
            continue
        if "Scalars:scalars" in names and "step" in names:
            steps = rb.column("step").to_numpy(zero_copy_only=False).astype(np.int64)
            values = rb.column("Scalars:scalars").flatten().to_numpy(zero_copy_only=False).astype(np.float64)
            if values.size == steps.size:
                series.setdefault(entity, []).append((steps, values))
    if not info:
        if footer_missing or salvage_note:
            raise RecordingError(f"{path}: truncated before it says what produced it (no {ENTITY_INFO}; "
                                 f"the run was killed as it started?)")
        raise RecordingError(f"{path}: a rerun recording, but not one hilbench wrote (no {ENTITY_INFO} static data)")
    dt = float(info.get("plant_dt_s", 0.001))
    try:
        order = json.loads(str(info.get("streams_json", "{}")))
    except json.JSONDecodeError:
        order = {}
    streams = {name: _stream(name, series, dt, order.get(name, STREAMS.get(name, ()))) for name in
               sorted(set(STREAMS) | set(order) | {e.split("/", 1)[0] for e in series if "/" in e})
               if name + "/" not in DERIVED}
    truncation = []
    closed = RunStatus.of_recording(status)
    if not closed.closed:
        truncation.append("the run never closed it (killed?)")
    if footer_missing:
        truncation.append("the file has no footer")
    if salvage_note:
        truncation.append(salvage_note)
    recording = Recording(path=path, size_bytes=size, format_version=version, info=info,
                          status=closed,
                          truncated=bool(truncation), truncation="; ".join(truncation), streams=streams,
                          events=[e for _, e in sorted(events, key=lambda p: p[0])], recorded_verdict=verdict,
                          chunks=len(chunks))
    recording.extra["estimation_error"] = _stream("estimation_error", series, dt, ())
    recording.extra["codes"] = _stream("codes", series, dt, ())
    recording.config, recording.config_error = _rebuild_config(path, info)
    return recording


def _stream(name: str, series: Mapping[str, list[tuple[np.ndarray, np.ndarray]]], dt: float,
            order: Sequence[str]) -> dict[str, np.ndarray]:
    """One stream's columns on the steps every column has (a cut-off last send leaves ragged ends)."""
    prefix = name + "/"
    cols: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for entity, parts in series.items():
        if not entity.startswith(prefix):
            continue
        steps = np.concatenate([p[0] for p in parts])
        values = np.concatenate([p[1] for p in parts])
        steps, first = np.unique(steps, return_index=True)
        cols[entity[len(prefix):]] = (steps, values[first])
    if not cols:
        return {"t": np.zeros(0), **{c: np.zeros(0) for c in order if c != "t"}}
    common = cols[next(iter(cols))][0]
    for steps, _ in cols.values():
        common = np.intersect1d(common, steps, assume_unique=True)
    out = {"t": common * dt}
    names = [c for c in order if c in cols] + sorted(set(cols) - set(order))
    for column in names:
        steps, values = cols[column]
        out[column] = values[np.searchsorted(steps, common)]
    for column in order:
        # A column the recording never got (a kill cut the stream's first send short, before
        # that column): NaN on every row, so every reader still finds every column.
        if column not in out:
            out[column] = np.full(common.size, np.nan)
    return out


def _rebuild_config(path: Path, info: Mapping[str, Any]) -> tuple[BenchConfig | None, str]:
    from hilbench.config import parse_config

    text = info.get("config_json")
    if not text:
        return None, "the recording has no config"
    try:
        raw = json.loads(str(text))
        return parse_config(raw, f"{path} (recorded config)", default_name=str(info.get("config_name", "bench"))), ""
    except json.JSONDecodeError as exc:
        return None, f"recorded config is not valid JSON: {exc}"
    except ConfigError as exc:
        return None, str(exc)


def recorded_config_raw(recording: Recording) -> dict[str, Any]:
    return json.loads(str(recording.info.get("config_json", "{}")))


# -- checks --------------------------------------------------------------------------------------

def reevaluate(recording: Recording, config: BenchConfig | None = None) -> Any:
    """The verdict from the recorded signals with the recorded config's limits."""
    from hilbench.scenario.verdict import evaluate

    config = config or recording.config
    if config is None:
        raise RecordingError(f"{recording.path}: cannot re-evaluate the verdict: {recording.config_error}")
    metrics = (recording.recorded_verdict or {}).get("metrics", {})
    wall = float(metrics.get("wall_seconds", 0.0)) if isinstance(metrics, Mapping) else 0.0
    status = recording.status if recording.status.closed else RunStatus.ABORTED
    # A rig whose board reports no task telemetry left the MCU checks out of the live verdict.
    if recording.recorded_verdict is not None:
        mcu_observable = "not_observable" not in recording.recorded_verdict
    else:
        mcu_observable = recording.streams["mcu"]["t"].size > 0
    return evaluate(config, recording.streams["plant"], recording.streams["mcu"], wall, status, recording.reason(),
                    mcu_observable=mcu_observable)


def same_verdict(recorded: Mapping[str, Any] | None, verdict: Any) -> bool:
    """Same pass/fail, same checks with the same outcome and values."""
    if recorded is None:
        return False
    now = verdict.to_dict()
    if recorded.get("verdict") != now["verdict"] or recorded.get("status") != now["status"]:
        return False
    a = {c["name"]: (c["passed"], c["value"]) for c in recorded.get("checks", [])}
    b = {c["name"]: (c["passed"], c["value"]) for c in now["checks"]}
    return a == b


def summary(recording: Recording) -> str:
    i = recording.info
    where = f"rig {i.get('rig')}" if recording.target == "rig" and i.get("rig") else f"target {recording.target}"
    lines = [f"recording: {recording.path} ({recording.size_bytes / 1e6:.2f} MB, rerun format "
             f"{recording.format_version}, {recording.chunks} chunks)",
             f"  config {i.get('config_name')} from {i.get('config_source')}, design {i.get('design_hash')}, "
             f"controller {recording.controller} on {where}, {i.get('transport')}, seed {i.get('seed')}",
             f"  written by hilbench {i.get('hilbench_version')} with rerun-sdk {i.get('rerun_version')}"]
    for name, cols in recording.streams.items():
        t = cols["t"]
        span = f"t = {t[0]:.3f} .. {t[-1]:.3f} s" if t.size else "empty"
        lines.append(f"  stream {name}: {t.size} rows x {len(cols)} columns, {span}")
    status = recording.status
    if recording.truncated:
        lines.append(f"  status: TRUNCATED ({recording.truncation}); read what was written")
    else:
        lines.append(f"  status: {status}" + (f" ({recording.reason()})" if status != RunStatus.COMPLETED else ""))
    shown = [e for e in recording.events if e.kind != EventKind.VERDICT]
    lines.append(f"  events: {len(recording.events)}")
    for e in shown[:8]:
        lines.append(f"    t = {e.t_s:7.3f} s  {e.kind}: {e.message}")
    if len(shown) > 8:
        lines.append(f"    ... {len(shown) - 8} more")
    return "\n".join(lines)


# -- exports -------------------------------------------------------------------------------------

def _writable(path: Path, what: str) -> None:
    if path.is_dir():
        raise RecordingError(f"{path}: is a directory, cannot write {what}")
    if not path.parent.exists():
        raise RecordingError(f"{path}: cannot write {what} (no directory {path.parent})")


def export_csv(recording: Recording, path: str | Path) -> None:
    """The plant stream's columns, as `hilbench run --csv` writes them."""
    from hilbench.record.base import write_csv
    from hilbench.errors import HilbenchError

    path = Path(path)
    _writable(path, "CSV")
    try:
        write_csv(path, recording.streams["plant"])
    except HilbenchError as exc:
        raise RecordingError(str(exc)) from exc


def _matlab_name(text: str) -> str:
    name = re.sub(r"\W", "_", text)
    if not name or not name[0].isalpha():
        name = "run_" + name
    return name[:63]


def controldesk_struct(recording: Recording) -> dict[str, Any]:
    """A dSPACE ControlDesk-like capture: X (time, plant raster) and Y (1xN named signals).

    MCU-stream signals (100 Hz) are held between ticks onto the plant raster, the way a 1 kHz
    capture of a 100 Hz variable shows them; before the first tick they are NaN.
    """
    plant, mcu = recording.streams["plant"], recording.streams.get("mcu", {})
    t = plant["t"]
    signal_dtype = [("Name", object), ("Type", object), ("Path", object), ("Raster", object), ("Data", object),
                    ("Unit", object)]
    rows = []
    for stream, cols in (("plant", plant), ("mcu", mcu)):
        if not cols or "t" not in cols:
            continue
        for column, values in cols.items():
            if column == "t":
                continue
            if stream == "plant":
                data = np.asarray(values, dtype=float)
            else:
                idx = np.searchsorted(cols["t"], t + 1e-12, side="right") - 1
                data = np.where(idx >= 0, np.asarray(values, dtype=float)[np.maximum(idx, 0)], np.nan)
            unit = label(column).rpartition("[")[2].rstrip("]") if "[" in label(column) else ""
            raster = "plant (1/dt)" if stream == "plant" else "mcu task (held)"
            rows.append((column, "Signal", f"{stream}/{column}", raster, data.reshape(1, -1), unit))
    Y = np.empty((1, len(rows)), dtype=signal_dtype)
    for i, row in enumerate(rows):
        Y[0, i] = row
    X = np.empty((1, 1), dtype=[("Name", object), ("Type", object), ("Data", object), ("Unit", object)])
    X[0, 0] = ("Time", "Time", t.reshape(1, -1), "s")
    i = recording.info
    description = (f"hilbench run of {i.get('config_name')} ({recording.controller} on {recording.target}, "
                   f"{i.get('transport')}), "
                   f"design {i.get('design_hash')}, status {recording.status}")
    capture = np.empty((1, 1), dtype=[("Length", object), ("SamplingPeriod", object), ("Status", object)])
    capture[0, 0] = (float(t.size), float(recording.info.get("plant_dt_s", 0.0)), recording.status)
    return {"X": X, "Y": Y, "Description": description, "Capture": capture}


def export_mat(recording: Recording, path: str | Path) -> str:
    """Write the capture struct under a variable named after the file; returns that name."""
    import scipy.io

    path = Path(path)
    _writable(path, "MAT")
    name = _matlab_name(path.stem)
    try:
        scipy.io.savemat(path, {name: controldesk_struct(recording)}, oned_as="row", do_compression=True)
    except OSError as exc:
        raise RecordingError(f"{path}: cannot write MAT ({exc.strerror or exc})") from exc
    return name


def export_png(recording: Recording, path: str | Path) -> None:
    """State plots like the handout's Figure 1 (ControlDesk's plotter), drawn headless."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    _writable(path, "PNG")
    p = recording.streams["plant"]
    panels = [("theta", "pendulum angle θ [rad]"), ("v", "cart velocity v [m/s]"), ("x", "cart position x [m]"),
              ("omega", "pendulum rate ω [rad/s]"), ("current", "motor current i [A]"),
              ("u_volts", "armature voltage u [V]")]
    panels = [pn for pn in panels if pn[0] in p]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 1.7 * len(panels) + 1), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (column, title) in zip(axes, panels):
        ax.plot(p["t"], p[column], lw=1.0, label=column)
        if column == "v" and "v_ref" in p:
            ax.plot(p["t"], p["v_ref"], lw=1.0, ls="--", label="v* reference")
            ax.legend(loc="upper right", fontsize=7)
        if column == "u_volts" and recording.config is not None:
            c = recording.config.controller
            for bound in (c.u_min, c.u_max):
                ax.axhline(bound, color="tab:red", lw=0.8, ls=":")
        ax.set_ylabel(title, fontsize=8)
        ax.grid(True, alpha=0.4)
    axes[-1].set_xlabel("sim time t [s]")
    i = recording.info
    fig.suptitle(f"hilbench {i.get('config_name')}: {recording.status}"
                 f"{' (truncated)' if recording.truncated else ''}", fontsize=10)
    fig.tight_layout()
    try:
        fig.savefig(path, dpi=100)
    except OSError as exc:
        raise RecordingError(f"{path}: cannot write PNG ({exc.strerror or exc})") from exc
    finally:
        plt.close(fig)


# -- re-drive ------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RedriveResult:
    controller: str
    plant_rows: int
    ticks: int
    recorded_ticks: int
    max_dac_diff_volts: float
    max_u_next_diff_volts: float
    design_hash: str
    recorded_design_hash: str

    def report(self) -> str:
        same = "same design" if self.design_hash == self.recorded_design_hash else \
            f"design {self.design_hash} (recorded {self.recorded_design_hash})"
        return (f"redrive: controller {self.controller}, {same}: {self.plant_rows} sensor frames, "
                f"{self.ticks} ticks (recorded {self.recorded_ticks}); largest difference to the recorded "
                f"commands: DAC {self.max_dac_diff_volts:.3g} V, u1 {self.max_u_next_diff_volts:.3g} V")


def redrive(recording: Recording, controller: str | None = None, overrides: Sequence[str] = ()) -> RedriveResult:
    """Feed the recorded sensor stream (t, encoder edges, pot volts, PA12) to a fresh emulated MCU.

    The controller is today's code built from the recorded config (plus `overrides`); the
    result is the largest difference between its commands and the recorded ones.
    """
    from hilbench.config import apply_override, parse_config
    from hilbench.design.design import design_from_config
    from hilbench.mcu import EmulatedMcu, make_firmware

    if recording.config is None:
        raise RecordingError(f"{recording.path}: cannot redrive: {recording.config_error}")
    config = recording.config
    if overrides:
        raw = recorded_config_raw(recording)
        for item in overrides:
            apply_override(raw, item, f"{recording.path} (recorded config)")
        config = parse_config(raw, f"{recording.path} (recorded config)", default_name=config.name)
    from hilbench.mcu import CONTROLLERS

    recorded = recording.controller
    # A rig run's controller was the board's own: re-drive today's oracle unless told otherwise. The
    # re-drive runs on the emulated MCU whatever the recorded target was (QEMU runs the C firmware).
    controller = controller or (recorded if recorded in CONTROLLERS else "python")
    design = design_from_config(config)
    mcu = EmulatedMcu(make_firmware(controller, config, design), config.sensors, config.controller.T,
                      task_jitter_s=config.faults.task_jitter_s, seed=config.plant.seed)
    p, m = recording.streams["plant"], recording.streams["mcu"]
    for column in ("t", "encoder_count", "pot_volts", "pa12_high", "dac_volts"):
        if column not in p:
            raise RecordingError(f"{recording.path}: cannot redrive: the plant stream has no {column!r} column")
    n = p["t"].size
    dac = np.empty(n)
    u_next: list[float] = []
    try:
        mcu.power_on()
        mcu.console("MPC start")
        t, enc, pot, pa12 = p["t"], p["encoder_count"], p["pot_volts"], p["pa12_high"]
        for i in range(n):
            out = mcu.exchange(float(t[i]), int(enc[i]), float(pot[i]), bool(pa12[i] > 0.5))
            dac[i] = out.dac_volts
            if out.telemetry is not None:
                u_next.append(out.telemetry.u_next_volts)
        mcu.console("MPC stop")
    finally:
        mcu.close()
    recorded_u = m.get("u_next_volts", np.zeros(0))
    k = min(len(u_next), recorded_u.size)
    u_diff = float(np.max(np.abs(np.asarray(u_next[:k]) - recorded_u[:k]))) if k else 0.0
    dac_diff = float(np.max(np.abs(dac - p["dac_volts"]))) if n else 0.0
    return RedriveResult(controller=controller, plant_rows=n, ticks=len(u_next), recorded_ticks=int(recorded_u.size),
                         max_dac_diff_volts=dac_diff, max_u_next_diff_volts=u_diff, design_hash=design.design_hash,
                         recorded_design_hash=str(recording.info.get("design_hash", "")))


def describe_failure(failure: RecorderFailure) -> str:
    """One line for a recorder that failed mid-run: "disk full: recording cut at 27.7 s (PATH)".

    The time is the last plant sample the file holds (read back, as replay reads a killed run's
    file), or the last one the recorder was handed if the file cannot be read at all.
    """
    import shutil

    path = Path(failure.where) if failure.where else None
    cut_s = failure.t_s
    if path is not None:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                cut_s = recording_cut_s(read_recording(path))
        except (RecordingError, OSError):
            pass
    why = f"recording failed ({failure.error})"
    if path is not None:
        try:
            if shutil.disk_usage(path.parent).free < DISK_FULL_BYTES:
                why = "disk full"
        except OSError:
            pass
    return f"{why}: recording cut at {cut_s:.1f} s" + (f" ({path})" if path is not None else "")


DISK_FULL_BYTES = 1 << 16   # less free space than this where a recording failed: the disk is full


def recording_cut_s(recording: Recording) -> float:
    """The last simulated time the recording holds a plant sample of [s] (0 if none)."""
    t = recording.streams.get("plant", {}).get("t", np.zeros(0))
    return float(t[-1]) if t.size else 0.0


def view(path: str | Path, mode: str | None = None) -> Any:
    """Open the recording in a viewer bound to 127.0.0.1 (native with a display, else web)."""
    from hilbench.record.rerun_recorder import Viewer

    return Viewer.start(mode, paths=[os.fspath(path)])
