"""Sweep layer: one campaign run in a worker process, and the local engine's worker main.

A worker parses the bench config's TOML once and caches designs by their hash (design/design.py
design_hash), so a campaign that sweeps only plant, sensor, fault or scenario keys designs the
controller once per worker, not once per run. Whatever goes wrong in a run (a bad value, a design
that does not stabilise, a plant fault) comes back as the run's row, never as an exception.

`python -m hilbench.front.sweep.worker FD` is the local engine's worker (engines.py): it reads the
campaign context and then one job per line (JSON) on stdin and writes one row per line (JSON)
to the pipe FD; its stdout and stderr go to its log.
"""

from __future__ import annotations

import copy
import json
import os
import socket
import sys
import time
import tomllib
from dataclasses import dataclass
from typing import Any

from hilbench.loop.compiled import LoopKind
from hilbench.front.sweep.campaign import SCHEDULE_PREFIX, fill_schedule, schedule_line, toml_value

Row = dict[str, Any]
DESIGN_CACHE_SIZE = 64


@dataclass(frozen=True)
class RunContext:
    """What every run of a campaign shares (sent to each worker once, or with each Dask task)."""

    config_text: str
    config_source: str
    fixed: tuple[str, ...]
    loop: str | None   # LoopKind value, or None: as `hilbench run` picks
    schedule_text: str = ""     # every run's schedule, {NAME} filled from its schedule.NAME values; "" none
    schedule_source: str = ""   # for the schedule's messages
    # Who runs a job: "" the campaign's run_job; else "package.module:function", a function of
    # (context, run_id, values) -> Row of its own (`hilbench grade`: hilbench/front/grade/runner.py),
    # with `payload` (JSON text) for what it needs beyond the config.
    runner: str = ""
    payload: str = ""

    def to_json(self) -> str:
        return json.dumps({"config_text": self.config_text, "config_source": self.config_source,
                           "fixed": list(self.fixed), "loop": self.loop, "schedule_text": self.schedule_text,
                           "schedule_source": self.schedule_source, "runner": self.runner,
                           "payload": self.payload})

    @classmethod
    def from_json(cls, text: str) -> "RunContext":
        d = json.loads(text)
        return cls(d["config_text"], d["config_source"], tuple(d["fixed"]), d["loop"], d["schedule_text"],
                   d["schedule_source"], d.get("runner", ""), d.get("payload", ""))


_bases: dict[RunContext, dict[str, Any]] = {}
_designs: dict[str, Any] = {}
design_builds = 0   # designs this process computed (the cache's misses): tests read it


def base_config(context: RunContext) -> dict[str, Any]:
    """The campaign's bench config as raw TOML with its fixed overrides applied (parsed once per
    context in a worker); a copy, for the run to change."""
    return copy.deepcopy(_base(context))


def design_of(config: Any) -> Any:
    """The design of `config`, cached by its hash in this worker."""
    return _design(config)


def _base(context: RunContext) -> dict[str, Any]:
    base = _bases.get(context)
    if base is None:
        from hilbench.config.load import apply_override

        base = tomllib.loads(context.config_text)
        for item in context.fixed:
            apply_override(base, item, context.config_source)
        _bases.clear()
        _bases[context] = base
    return base


def _design(config: Any) -> Any:
    global design_builds
    from hilbench.control.design import design_from_config, design_hash

    key = design_hash(config)
    design = _designs.get(key)
    if design is None:
        design = design_from_config(config)
        design_builds += 1
        if len(_designs) >= DESIGN_CACHE_SIZE:
            _designs.pop(next(iter(_designs)))
        _designs[key] = design
    return design


def worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def error_row(run_id: int, values: Any, error: str, schedule: str | None = None) -> Row:
    row: Row = {"run_id": run_id, **dict(values), "outcome": "error", "status": "", "reason": "", "error": error,
                "worker": worker_name()}
    if schedule is not None:
        row["schedule"] = schedule
    return row


def run_schedule_text(context: RunContext, values: Any) -> str | None:
    """The schedule a run of these values runs, on one line (its row's `schedule`); None without one."""
    if not context.schedule_text:
        return None
    return schedule_line(fill_schedule(context.schedule_text, values))


def run_job(context: RunContext, run_id: int, values: list[tuple[str, Any]] | tuple[tuple[str, Any], ...]) -> Row:
    """Run one job and return its row: the swept values, outcome (pass, fail or error), the run's
    status and reason, every metric (metric.NAME), every check (check.NAME), the faults, the
    schedule it ran (if the campaign has one) and the verdict JSON."""
    from hilbench.front.assemble import run_scenario
    from hilbench.config.load import apply_override, parse_config
    from hilbench.scenario.schedule import Schedule, parse_schedule

    started = time.perf_counter()
    schedule_text: str | None = None
    try:
        raw = copy.deepcopy(_base(context))
        for item in (f"{key}={toml_value(value)}" for key, value in values if not key.startswith(SCHEDULE_PREFIX)):
            apply_override(raw, item, context.config_source)
        config = parse_config(raw, context.config_source)
        schedule = Schedule(())
        if context.schedule_text:
            schedule_text = run_schedule_text(context, values)
            schedule = parse_schedule(fill_schedule(context.schedule_text, values), context.schedule_source)
        result = run_scenario(config, design=_design(config), schedule=schedule,
                              loop=LoopKind(context.loop) if context.loop else None)
        verdict = result.verdict.to_dict()
    except Exception as exc:   # the run's own error: its row says why, the campaign goes on
        row = error_row(run_id, values, f"{type(exc).__name__}: {exc}", schedule_text)
        row["run_wall_seconds"] = time.perf_counter() - started
        return row
    return verdict_row(run_id, values, verdict, result.design.design_hash, started, schedule_text)


def verdict_row(run_id: int, values: Any, verdict: dict[str, Any], design_hash: str, started: float,
                schedule_text: str | None = None) -> Row:
    """The row of a run that has a verdict (`verdict`: Verdict.to_dict()); `started` its perf_counter."""
    row: Row = {"run_id": run_id, **dict(values), "outcome": verdict["verdict"], "status": verdict["status"],
                "reason": verdict["reason"], "error": ""}
    if schedule_text is not None:
        row["schedule"] = schedule_text
    for name, value in verdict["metrics"].items():   # type: ignore[union-attr]
        row[f"metric.{name}"] = float(value)
    for check in verdict["checks"]:   # type: ignore[union-attr]
        row[f"check.{check['name']}"] = bool(check["passed"])
    row["faults"] = json.dumps(verdict.get("faults", {}), sort_keys=True)
    row["design_hash"] = design_hash
    row["worker"] = worker_name()
    row["run_wall_seconds"] = time.perf_counter() - started
    row["verdict_json"] = json.dumps(verdict, default=float)
    return row


def job_runner(context: RunContext) -> Any:
    """The function that runs a job of this context: run_job, or the context's own runner."""
    if not context.runner:
        return run_job
    import importlib

    module, _, name = context.runner.partition(":")
    return getattr(importlib.import_module(module), name)


def run_jobs(context: RunContext, jobs: list[tuple[int, Any]]) -> list[Row]:
    """A batch of jobs (a Dask task): their rows, in order."""
    runner = job_runner(context)
    return [runner(context, run_id, values) for run_id, values in jobs]


in_local_worker = False   # True in the local engine's worker process (a process of its own per worker)


def main(argv: list[str]) -> int:
    """The local engine's worker: context line, then job lines on stdin; rows to the pipe argv[0]."""
    out = os.fdopen(int(argv[0]), "w", encoding="utf-8")
    os.dup2(2, 1)   # anything a run prints goes to the log, never into the rows
    global in_local_worker
    in_local_worker = True
    context = RunContext.from_json(sys.stdin.readline())
    runner = job_runner(context)
    for line in sys.stdin:
        job = json.loads(line)
        row = runner(context, job["run_id"], [tuple(v) for v in job["values"]])
        out.write(json.dumps(row) + "\n")
        out.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
