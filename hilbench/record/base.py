"""Record layer: the Recorder interface and the in-memory recorder every run keeps.

The loop buffers samples and hands recorders whole blocks of columns (numpy arrays), a few per
second, so a recorder never pays per-sample costs. Two streams: `plant` at the plant rate and
`mcu` at the task rate (one row per MPC tick). On a real-time rig the plant stream also says how
late each tick woke (`lateness_s`, 0 in lockstep) and whether its deadline had passed before the
loop came to it (`rt_overrun`, 0 or 1).
"""

from __future__ import annotations

import csv
from abc import ABC, abstractmethod
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, Mapping, Sequence

import numpy as np

from hilbench.errors import HilbenchError

PLANT_COLUMNS = ("t", "v", "omega", "x", "theta", "current", "v_ref", "u_volts", "encoder_count", "pot_volts",
                 "dac_volts", "pa12_high", "lateness_s", "rt_overrun")
MCU_COLUMNS = ("t", "tick", "compute_s", "qp_iterations", "qp_converged", "u_next_volts", "phi_meas", "theta_meas",
               "mu_v", "mu_omega", "mu_x", "mu_theta", "mu_current", "compute_instructions")
STREAMS: dict[str, Sequence[str]] = {"plant": PLANT_COLUMNS, "mcu": MCU_COLUMNS}


@dataclass(frozen=True)
class RunInfo:
    """Static facts of a run: what produced it."""

    config_name: str
    config_source: str
    design_hash: str
    controller: str
    transport: str
    seed: int
    config: Mapping[str, object] = field(default_factory=dict)


@dataclass(frozen=True)
class Event:
    t_s: float
    kind: str          # start, trigger, stop, fault, verdict, ...
    message: str


class Recorder(ABC):
    """open(info), record_block(stream, columns), event(t, kind, message), close(status)."""

    def open(self, info: RunInfo) -> None:
        self._open(info)

    def record_block(self, stream: str, columns: Mapping[str, np.ndarray]) -> None:
        self._record_block(stream, columns)

    def event(self, t_s: float, kind: str, message: str) -> None:
        self._event(Event(t_s, kind, message))

    def verdict(self, t_s: float, verdict: Mapping[str, object]) -> None:
        """The run's verdict (`Verdict.to_dict()`), known only after the loop, before `close`."""
        self._verdict(t_s, verdict)

    def close(self, status: str) -> None:
        """status: completed, aborted (Ctrl-C, stop) or fault. Safe to call twice."""
        self._close(status)

    def _open(self, info: RunInfo) -> None:
        pass

    @abstractmethod
    def _record_block(self, stream: str, columns: Mapping[str, np.ndarray]) -> None: ...

    def _event(self, event: Event) -> None:
        pass

    def _verdict(self, t_s: float, verdict: Mapping[str, object]) -> None:
        self._event(Event(t_s, "verdict", verdict_summary(verdict)))

    def _close(self, status: str) -> None:
        pass


def verdict_summary(verdict: Mapping[str, object]) -> str:
    """One line: PASS/FAIL, the failed checks, the run status."""
    checks = verdict.get("checks", [])
    failed = [str(c.get("name")) for c in checks if isinstance(c, Mapping) and not c.get("passed")]
    head = "PASS" if verdict.get("verdict") == "pass" else "FAIL"
    text = f"{head}: {len(checks) - len(failed)}/{len(checks)} checks passed" if isinstance(checks, list) else head
    if failed:
        text += f" (failed: {', '.join(failed)})"
    if verdict.get("status") not in (None, "completed"):
        text += f"; run {verdict.get('status')}: {verdict.get('reason', '')}"
    return text


class MemoryRecorder(Recorder):
    """Keeps every block in memory; the verdict and the CSV export read from it."""

    def __init__(self) -> None:
        self.info: RunInfo | None = None
        self.blocks: dict[str, list[Mapping[str, np.ndarray]]] = {name: [] for name in STREAMS}
        self.events: list[Event] = []
        self.status: str | None = None

    def _open(self, info: RunInfo) -> None:
        self.info = info

    def _record_block(self, stream: str, columns: Mapping[str, np.ndarray]) -> None:
        self.blocks[stream].append(columns)

    def _event(self, event: Event) -> None:
        self.events.append(event)

    def _close(self, status: str) -> None:
        if self.status is None:
            self.status = status

    def columns(self, stream: str) -> dict[str, np.ndarray]:
        names = STREAMS[stream]
        blocks = self.blocks[stream]
        if not blocks:
            return {name: np.zeros(0) for name in names}
        return {name: np.concatenate([b[name] for b in blocks]) for name in names}


def write_csv(path: str | Path, columns: Mapping[str, np.ndarray]) -> None:
    """One header row of column names, then one row per sample."""
    names = list(columns)
    try:
        with open(path, "w", newline="", encoding="utf-8") as handle:
            writer = csv.writer(handle)
            writer.writerow(names)
            writer.writerows(zip(*(np.asarray(columns[n]).tolist() for n in names)))
    except OSError as exc:
        raise HilbenchError(f"{path}: cannot write CSV ({exc.strerror})") from exc


class _Interrupts:
    depth = 0
    pending: int | None = None


@contextmanager
def uninterrupted() -> Iterator[None]:
    """A section a Ctrl-C or SIGTERM must not cut (a block half delivered to the recorders, a file
    half closed). With `interrupt_handler` installed, a signal arriving inside is raised as
    KeyboardInterrupt when the outermost section ends; without it, this changes nothing."""
    _Interrupts.depth += 1
    try:
        yield
    finally:
        _Interrupts.depth -= 1
        if _Interrupts.depth == 0 and _Interrupts.pending is not None:
            _Interrupts.pending = None
            raise KeyboardInterrupt("interrupted")


def interrupt_handler(signum: int, frame: object) -> None:
    """SIGINT/SIGTERM handler: KeyboardInterrupt now, or at the end of an `uninterrupted` section."""
    if _Interrupts.depth:
        _Interrupts.pending = signum
        return
    raise KeyboardInterrupt(f"signal {signum}")


class BlockBuffer:
    """Rows appended one at a time, handed to the recorders as column blocks."""

    def __init__(self, stream: str, recorders: Sequence[Recorder], block_rows: int) -> None:
        self.stream, self.names = stream, STREAMS[stream]
        self.recorders, self.block_rows = recorders, block_rows
        self.rows: list[tuple[float, ...]] = []

    def append(self, row: tuple[float, ...]) -> None:
        self.rows.append(row)
        if len(self.rows) >= self.block_rows:
            self.flush()

    def flush(self) -> None:
        if not self.rows:
            return
        table = np.array(self.rows, dtype=float)
        self.rows = []
        self.deliver({name: table[:, i] for i, name in enumerate(self.names)})

    def deliver(self, columns: Mapping[str, np.ndarray]) -> None:
        """Hand a block of columns (this stream's names, equal lengths) to every recorder; a loop
        that fills whole columns itself (the compiled lockstep core) calls this directly."""
        with uninterrupted():   # every recorder gets the block, or none does
            for recorder in self.recorders:
                recorder.record_block(self.stream, columns)
