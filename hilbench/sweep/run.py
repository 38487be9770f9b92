"""Sweep layer: run a campaign on an engine into its output folder."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Protocol, Sequence, TextIO

from hilbench.sweep.campaign import Campaign, Job
from hilbench.sweep.report import ProgressBar
from hilbench.sweep.store import ResultStore
from hilbench.sweep.worker import Row, RunContext

FLUSH_EVERY_S = 2.0   # runs.parquet is rewritten at most this often while the campaign runs


class Engine(Protocol):
    def describe(self) -> str: ...

    def run(self, context: RunContext, jobs: Sequence[Job]) -> Iterator[Row]: ...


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
    jobs = campaign.jobs()
    done = store.done_ids()
    todo = [job for job in jobs if job.run_id not in done]
    context = RunContext(campaign.config_text, campaign.config_source, campaign.fixed,
                         campaign.loop.value if campaign.loop else None, campaign.schedule_text,
                         campaign.schedule_source)
    bar = ProgressBar(len(jobs), len(jobs) - len(todo), stream=stream, enabled=progress)
    started = time.monotonic()
    last_flush = started
    ran = 0
    try:
        if todo:
            for row in engine.run(context, todo):
                store.add(row)
                bar.add(row)
                ran += 1
                now = time.monotonic()
                if now - last_flush >= FLUSH_EVERY_S:
                    store.flush()
                    last_flush = now
    finally:
        store.flush()
        bar.close()
    ids = {job.run_id for job in jobs}
    rows = tuple(store.rows[i] for i in sorted(ids) if i in store.rows)
    outcomes = [r.get("outcome") for r in rows]
    return SweepResult(total=len(jobs), ran=ran, skipped=len(jobs) - len(todo), passed=outcomes.count("pass"),
                       failed=outcomes.count("fail"), errors=len(jobs) - outcomes.count("pass") - outcomes.count("fail"),
                       wall_seconds=time.monotonic() - started, rows=rows, store=store)
