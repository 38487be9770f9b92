"""Record layer: a recording's verdict re-evaluated from its signals, and what the recording says of itself.

`reevaluate` judges the recorded streams with the recorded config's limits (the live run's very floats:
replay.py rebuilt the times from the step timeline); `summary`, `integrity_lines` and `console_lines`
are what `hilbench replay` prints.
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from hilbench.config.schema import BenchConfig
from hilbench.core.errors import RecordingError
from hilbench.core.status import RunStatus
from hilbench.record.base import EventKind
from hilbench.record.replay import Recording


def reevaluate(recording: Recording, config: BenchConfig | None = None) -> Any:
    """The verdict from the recorded signals with the recorded config's limits."""
    from hilbench.scenario.verdict import evaluate

    config = config or recording.config
    if config is None:
        raise RecordingError(f"{recording.path}: cannot re-evaluate the verdict: {recording.config_error}")
    metrics = (recording.recorded_verdict or {}).get("metrics", {})
    wall = float(metrics.get("wall_seconds", 0.0)) if isinstance(metrics, Mapping) else 0.0
    status = recording.status if recording.status.closed else RunStatus.ABORTED
    plant, mcu = dict(recording.streams["plant"]), dict(recording.streams["mcu"])
    for column in OPTIONAL_PLANT_COLUMNS:
        if column in plant and plant[column].size and np.all(np.isnan(plant[column])):
            del plant[column]   # never recorded (a kill cut the stream's first send): not 25 200 overruns
    observable = mcu_observable(recording)
    not_recorded = False
    if recording.truncated and status == RunStatus.ABORTED and observable:
        # A killed run's MCU stream lags its plant stream (it is sent after it): compare over the
        # time both cover, or, if the cut came before any MCU row, leave the MCU checks out.
        if mcu["t"].size == 0:
            not_recorded = True
        else:
            plant = {k: v[plant["t"] <= mcu["t"][-1] + 1e-9] for k, v in plant.items()}
            if plant["t"].size:
                mcu = {k: v[mcu["t"] <= plant["t"][-1] + 1e-9] for k, v in mcu.items()}
    whole_run: tuple[float, float] | None = None
    recorded_sim = metrics.get("sim_seconds") if isinstance(metrics, Mapping) else None
    t = plant["t"]
    here_s = float(t[-1] - t[0]) if t.size else 0.0
    if wall > 0 and isinstance(recorded_sim, (int, float)) and abs(here_s - float(recorded_sim)) > 0.5 * config.plant.dt:
        # The recorded wall time is the whole run's: against part of its simulated time it would
        # claim a pace the run never had. This part's own wall time is not in the file.
        whole_run, wall = (float(recorded_sim), wall), 0.0
    verdict = evaluate(config, plant, mcu, wall, status, recording.reason(),
                       mcu_observable=observable and not not_recorded, board_counts=recording.target == "rig",
                       emulated_cycles=recording.target == "f446")
    if whole_run is not None:
        verdict.extra["whole_run_sim_wall_s"] = list(whole_run)
    if not_recorded and "not_observable" in verdict.extra:   # absent when no plant sample survived either
        verdict.extra["not_recorded"] = verdict.extra.pop("not_observable")
    if recording.damaged:   # `replay --json` says what the verdict could not see
        verdict.extra["damaged_s"] = {stream: [[a, b] for a, b in spans] for stream, spans in recording.damaged.items()}
    return verdict


OPTIONAL_PLANT_COLUMNS = ("lateness_s", "rt_overrun")   # the verdict reads them only when present


def mcu_observable(recording: Recording) -> bool:
    """Could the run see the board's task? An emulated or QEMU run always could; a rig's board only
    with telemetry. The live verdict says so; a killed run's recording tells by its target."""
    if recording.recorded_verdict is not None:
        return "not_observable" not in recording.recorded_verdict
    return recording.target != "rig" or recording.streams["mcu"]["t"].size > 0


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
    lines += integrity_lines(recording)
    shown = [e for e in recording.events if e.kind != EventKind.VERDICT]   # the verdict is printed below
    lines.append(f"  events: {len(shown)}" + (" (and the verdict)" if len(shown) < len(recording.events) else ""))
    for e in shown[:8]:
        lines.append(f"    t = {e.t_s:7.3f} s  {e.kind}: {e.message}")
    if len(shown) > 8:
        lines.append(f"    ... {len(shown) - 8} more")
    lines += console_lines(recording, CONSOLE_SUMMARY_LINES)
    return "\n".join(lines)


CONSOLE_SUMMARY_LINES = 10   # the board console's last lines in the replay summary (--console: all)


def console_lines(recording: Recording, last: int | None = None) -> list[str]:
    """The board's console as recorded: a count, then its lines with their run times (`> ...`: typed
    by the bench); the last `last` of them, or all."""
    console = recording.console
    if not console:
        return []
    shown = console if last is None or len(console) <= last else console[-last:]
    head = f"  board console: {len(console)} lines" + (f" (the last {len(shown)}; --console for all)"
                                                      if len(shown) < len(console) else "")
    return [head, *(f"    t = {e.t_s:7.3f} s  {e.message}" for e in shown)]


def _spans(ranges: Mapping[str, Sequence[tuple[float, float]]]) -> str:
    return "; ".join(f"{stream} " + ", ".join(f"t = {a:.3f} .. {b:.3f} s" for a, b in spans)
                     for stream, spans in ranges.items())


def integrity_lines(recording: Recording) -> list[str]:
    """What the block checksums say: intact, or exactly which time ranges are gone."""
    if not recording.checksums:
        lines = ["  integrity: no block checksums (written by an older hilbench): damage inside a block "
                 "would go unnoticed"]
    elif recording.is_damaged:
        lines = ["  integrity: DAMAGED" + (f", lost (or failing their checksum, dropped): {_spans(recording.damaged)}"
                                          if recording.damaged else ", no signal rows lost")]
        if recording.damaged_bytes:
            lines.append(f"    {recording.damaged_bytes} bytes of the file do not decode")
        if recording.events_lost:
            lines.append(f"    {recording.events_lost} event(s) lost or failing their checksum (dropped)")
        if recording.unreadable_chunks:
            lines.append(f"    {recording.unreadable_chunks} chunk(s) decode but do not hold what they should (dropped)")
        lines.append("    every other block matches its checksum and is kept")
    else:
        lines = ["  integrity: every block " + ("that has its checksum " if recording.unverified else "")
                 + "matches it"]
    if recording.unverified:
        lines.append(f"  not verified (their checksum is not in the file; the run was cut): "
                     f"{_spans(recording.unverified)}")
    return lines
