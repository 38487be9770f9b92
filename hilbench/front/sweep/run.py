"""Sweep layer: run a campaign on an engine into its output folder."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Protocol, Sequence, TextIO

from hilbench.front.sweep.campaign import Campaign, Job, JobQueue
from hilbench.front.sweep.report import ProgressBar
from hilbench.front.sweep.store import ResultStore
from hilbench.front.sweep.worker import Row, RunContext

FLUSH_EVERY_S = 2.0      # runs.parquet is rewritten at most this often while the campaign runs,
FLUSH_COST_FACTOR = 20   # and at least this many times its last rewrite's duration apart


class FlushPacer:
    """When to rewrite runs.parquet while the campaign runs. Each rewrite writes every row (0.02 s
    for 1000 rows, ~1 s for 50 000), so the pause after one is FLUSH_COST_FACTOR times its
    duration, never under FLUSH_EVERY_S: the campaign's process spends at most ~5 % of a core
    on it, whatever the campaign's size (the engine's workers share the machine's cores)."""

    def __init__(self, now_s: float) -> None:
        self.next_s = now_s + FLUSH_EVERY_S

    def due(self, now_s: float) -> bool:
        return now_s >= self.next_s

    def flushed(self, started_s: float, ended_s: float) -> None:
        self.next_s = ended_s + max(FLUSH_EVERY_S, FLUSH_COST_FACTOR * (ended_s - started_s))


class Engine(Protocol):
    def describe(self) -> str: ...

    def run(self, context: RunContext, jobs: Sequence[Job] | JobQueue) -> Iterator[Row]: ...


@dataclass(frozen=True)
class SweepResult:
    total: int
    ran: int         # runs this invocation ran
    skipped: int     # runs whose earlier row had a verdict
    passed: int
    failed: int
    errors: int      # rows without a verdict (the run could not run, or its worker died)
    wall_seconds: float
    rows: tuple[Row, ...]   # every row of the campaign, by run_id
    store: ResultStore


def run_campaign(campaign: Campaign, out_dir: str | Path, engine: Engine, progress: bool = True,
                 stream: TextIO | None = None) -> SweepResult:
    """Every job whose row is not done yet, on `engine`; rows flushed as they come and at the end
    (whatever ends the campaign: a Ctrl-C keeps what finished)."""
    store = ResultStore(out_dir, campaign)
    total = campaign.size
    done = store.done_ids()
    skipped = sum(1 for run_id in done if 0 <= run_id < total)
    todo = JobQueue((job for job in campaign.iter_jobs() if job.run_id not in done), total - skipped)   # drawn lazily
    context = RunContext(campaign.config_text, campaign.config_source, campaign.fixed,
                         campaign.loop.value if campaign.loop else None, campaign.schedule_text,
                         campaign.schedule_source, campaign.runner, campaign.payload)
    bar = ProgressBar(total, skipped, stream=stream, enabled=progress)
    started = time.monotonic()
    pacer = FlushPacer(started)
    ran = 0
    try:
        if todo:
            for row in engine.run(context, todo):
                store.add(row)
                bar.add(row)
                ran += 1
                now = time.monotonic()
                if pacer.due(now):
                    store.flush()
                    pacer.flushed(now, time.monotonic())
    finally:
        if store.write_failure is None:   # a save that failed already said so: the rows it kept stay
            store.flush()
        bar.close()
    rows = tuple(store.rows[i] for i in range(total) if i in store.rows)
    outcomes = [r.get("outcome") for r in rows]
    return SweepResult(total=total, ran=ran, skipped=skipped, passed=outcomes.count("pass"),
                       failed=outcomes.count("fail"), errors=total - outcomes.count("pass") - outcomes.count("fail"),
                       wall_seconds=time.monotonic() - started, rows=rows, store=store)
