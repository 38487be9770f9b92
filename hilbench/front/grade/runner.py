"""Grade layer: one run of a student's ELF against one scenario, in a sweep worker.

The sweep's engines (hilbench/front/sweep/engines.py) hand the jobs of a grading to this runner
(`RunContext.runner`): a job's values name the student and the scenario; the context's payload
holds the battery's scenarios, the checks that count, the budget and each student's ELF. Each
worker loads a student's ELF once (the run plan's ELF image, by its path, size and mtime) and
designs the controller once per design hash (worker.py), so a student's scenarios after the first
pay for the run alone.

The ELF is untrusted: whatever it does costs its own row. A run over its budget (wall time, the
console's lines, rule warnings, the process's resident memory) is stopped by the loop's watchdog
(and, in a local worker, by an alarm past the wall time), a local worker's address space is
bounded (RLIMIT_AS, a backstop), and anything a run raises is the row's error; a worker that dies
is the sweep engine's WorkerCrashed row.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import signal
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator

from hilbench.core.errors import HilbenchError
from hilbench.core.status import EventKind, RunStatus
from hilbench.record.base import Recorder
from hilbench.front.sweep import worker
from hilbench.front.sweep.worker import Row, RunContext

RUNNER = "hilbench.front.grade.runner:run_grade_job"
ALARM_GRACE_S = 10.0   # the alarm's backstop fires this long after the watchdog's wall-time budget
STUDENT_KEY, SCENARIO_KEY = "student", "scenario"


class BudgetExceeded(HilbenchError):
    """A run took more than the battery's budget allows (wall time, console lines, warnings)."""


@dataclass(frozen=True)
class GradeSpec:
    """The payload of a grading's RunContext, parsed."""

    scenarios: dict[str, dict[str, Any]]
    checks: tuple[str, ...] | None
    figure: str
    budget: dict[str, float]
    students: dict[str, str]        # student -> ELF path
    figures_dir: str                # where the figure scenario's hand-in figures go ("" none)

    @classmethod
    def from_json(cls, text: str) -> "GradeSpec":
        d = json.loads(text)
        return cls(scenarios={s["name"]: s for s in d["scenarios"]},
                   checks=tuple(d["checks"]) if d["checks"] is not None else None, figure=d["figure"],
                   budget=d["budget"], students=d["students"], figures_dir=d["figures_dir"])


_specs: dict[str, GradeSpec] = {}
_images: dict[tuple[str, int, int], Any] = {}   # (path, size, mtime_ns) -> FirmwareImage or the ConfigError
_memory_limited = False
images_loaded = 0   # ELF images this process loaded (the cache's misses): tests read it


def _spec(context: RunContext) -> GradeSpec:
    spec = _specs.get(context.payload)
    if spec is None:
        _specs.clear()
        spec = _specs[context.payload] = GradeSpec.from_json(context.payload)
    return spec


def _image(path: str) -> Any:
    """The loaded ELF (devices/f446 prepare: the target's checks), once per file version."""
    global images_loaded
    from hilbench.devices.f446.elf import load_elf
    from hilbench.devices.f446.target import require_unicorn

    stat = Path(path).stat()
    key = (path, stat.st_size, stat.st_mtime_ns)
    image = _images.get(key)
    if image is None:
        require_unicorn()
        images_loaded += 1
        try:
            image = load_elf(path)
        except HilbenchError as exc:   # bad input of this student: every scenario's row says it
            image = exc
        if len(_images) >= 64:
            _images.pop(next(iter(_images)))
        _images[key] = image
    if isinstance(image, Exception):
        raise image
    return image


ADDRESS_SPACE_FACTOR = 4   # a local worker's RLIMIT_AS, in memory budgets: the backstop of the RSS watchdog


def resident_mb() -> float:
    """This process's resident memory [MiB] (/proc/self/statm; elsewhere its peak, ru_maxrss)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):
        import resource

        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _limit_memory(memory_mb: float) -> None:
    """A local worker is a process of its own: its address space is bounded (ADDRESS_SPACE_FACTOR
    times the budget: numpy's and the BLAS's thread pools reserve far more address space than they
    use), so a run that allocates faster than the watchdog looks gets a MemoryError (its row), not
    the machine's memory. The budget itself is the watchdog's, on the resident memory."""
    global _memory_limited
    if _memory_limited or not worker.in_local_worker:
        return
    import resource

    limit = int(ADDRESS_SPACE_FACTOR * memory_mb * 2**20)
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    _memory_limited = True


class BudgetWatch(Recorder):
    """Counts the run's console lines and rule warnings; its `progress` (the loop calls it as the
    run goes) stops a run over its budget by raising BudgetExceeded, which ends the run as a fault."""

    def __init__(self, budget: dict[str, float]) -> None:
        self.budget = budget
        self.started = time.monotonic()
        self.console_lines = 0
        self.warnings = 0
        self.exceeded = ""

    def _record_block(self, stream: str, columns: Any) -> None:
        pass

    def _event(self, event: Any) -> None:
        if event.kind == EventKind.CONSOLE and not event.message.startswith("> "):
            self.console_lines += 1
        elif event.kind == EventKind.WARNING:
            self.warnings += 1

    def over(self) -> str:
        """What the run has exceeded so far, or ""."""
        wall = time.monotonic() - self.started
        if wall > self.budget["wall_s"]:
            return f"the run took more than its wall-time budget of {self.budget['wall_s']:g} s"
        if self.console_lines > self.budget["console_lines"]:
            return (f"the firmware printed more than its budget of {int(self.budget['console_lines'])} console "
                    "lines in one run")
        if self.warnings > self.budget["warnings"]:
            return f"more than {int(self.budget['warnings'])} rule-check warnings in one run (its budget)"
        rss = resident_mb()
        if rss > self.budget["memory_mb"]:
            return (f"the run's process held {rss:.0f} MiB, over its memory budget of "
                    f"{self.budget['memory_mb']:g} MiB")
        return ""

    def progress(self, t_s: float, duration_s: float) -> None:
        if not self.exceeded:
            self.exceeded = self.over()
        if self.exceeded:
            raise BudgetExceeded(f"budget: {self.exceeded}")


@contextlib.contextmanager
def _alarm(seconds: float, watch: BudgetWatch) -> Iterator[None]:
    """A backstop in the main thread of a local worker: SIGALRM past the wall-time budget raises
    BudgetExceeded wherever the run is (booting, a long stretch of emulation between two calls of
    the watchdog). Elsewhere (a Dask worker's thread) the watchdog alone."""
    if threading.current_thread() is not threading.main_thread() or not worker.in_local_worker:
        yield
        return

    def fire(signum: int, frame: Any) -> None:
        watch.exceeded = watch.exceeded or f"the run took more than its wall-time budget of {watch.budget['wall_s']:g} s"
        raise BudgetExceeded(f"budget: {watch.exceeded}")

    previous = signal.signal(signal.SIGALRM, fire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def one_line(text: str, limit: int = 400) -> str:
    line = " ".join(str(text).split())
    return line if len(line) <= limit else line[:limit - 3] + "..."


def grade_outcome(verdict: dict[str, Any], checks: tuple[str, ...] | None) -> tuple[str, str]:
    """(pass or fail, the one-line reason of a failure): pass when the run completed and every
    check that counts passed."""
    if verdict["status"] != RunStatus.COMPLETED:
        return "fail", one_line(f"run {verdict['status']}: {verdict['reason']}")
    failed = [c for c in verdict["checks"] if (checks is None or c["name"] in checks) and not c["passed"]]
    if not failed:
        return "pass", ""
    return "fail", one_line("; ".join(f"{c['name']} {c['value']:.4g} (limit {c['limit']:g})" for c in failed))


def run_grade_job(context: RunContext, run_id: int, values: Any) -> Row:
    """One student's ELF in one scenario: the sweep row (worker.verdict_row) with the grade's
    outcome (the counted checks), its one-line reason, and the task's compute time."""
    from hilbench.config.load import apply_override, parse_config
    from hilbench.front.assemble import run_plan
    from hilbench.front.plan import make_plan
    from hilbench.scenario.schedule import Schedule, parse_schedule

    started = time.perf_counter()
    spec = _spec(context)
    labels = dict(values)
    student, scenario_name = str(labels.get(STUDENT_KEY)), str(labels.get(SCENARIO_KEY))
    watch = BudgetWatch(spec.budget)
    try:
        _limit_memory(spec.budget["memory_mb"])
        elf = spec.students[student]
        scenario = spec.scenarios[scenario_name]
        image = _image(elf)
        raw = worker.base_config(context)
        for item in [*scenario["set"], f"f446.elf={json.dumps(elf)}"]:
            apply_override(raw, item, f"{context.config_source} (scenario {scenario_name})")
        config = parse_config(raw, context.config_source)
        schedule = (parse_schedule(scenario["schedule_text"], scenario["schedule_source"])
                    if scenario["schedule_text"] else Schedule(()))
        recorders: list[Recorder] = [watch]
        figure = ""
        if scenario_name == spec.figure and spec.figures_dir:
            from hilbench.record.figure import figure_export
            from hilbench.record.measurement import ExportRecorder

            figure_path = Path(spec.figures_dir) / f"{student.replace('/', '__')}.png"
            figure_path.parent.mkdir(parents=True, exist_ok=True)
            recorders.append(ExportRecorder([figure_export(figure_path)]))
            figure = str(figure_path)
        plan = make_plan(config, target="f446", design=worker.design_of(config), schedule=schedule, prepared=image)
        with _alarm(spec.budget["wall_s"] + ALARM_GRACE_S, watch):
            result = run_plan(plan, recorders=recorders, progress=watch.progress)
        verdict = result.verdict.to_dict()
    except Exception as exc:   # the student's run, not the grader: its row says why
        row = worker.error_row(run_id, values, one_line(f"{type(exc).__name__}: {exc}", 2000))
        row["grade_reason"] = one_line(watch.exceeded and f"budget: {watch.exceeded}" or f"{type(exc).__name__}: {exc}")
        row["run_wall_seconds"] = time.perf_counter() - started
        return row
    row = worker.verdict_row(run_id, values, verdict, result.design.design_hash, started)
    exceeded = watch.exceeded or watch.over()
    if result.outcome.signum is not None:   # Ctrl-C or SIGTERM, the grader's, not the student's: run it again
        row.update(outcome="error", error=f"Interrupted: {verdict['reason']}", grade_reason=one_line(verdict["reason"]))
    elif exceeded:
        row.update(outcome="error", error=f"BudgetExceeded: {exceeded}", grade_reason=f"budget: {exceeded}")
    else:
        row["outcome"], row["grade_reason"] = grade_outcome(verdict, spec.checks)
    metrics = verdict["metrics"]
    period = float(config.controller.T)
    ticked = float(metrics.get("control_steps", 0)) > 0   # a firmware that never ticked has no compute time
    compute_max = float(metrics.get("compute_s_max", math.nan)) if ticked else math.nan
    row["compute_margin"] = 1.0 - compute_max / period if compute_max == compute_max else math.nan
    row["elf_image_sha256"] = image.image_sha256
    row["console_lines"] = watch.console_lines
    row["warnings"] = watch.warnings
    if figure and Path(figure).is_file():
        row["figure"] = figure
    return row
