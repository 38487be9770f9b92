"""Grade layer: a class's ELFs against a battery, as a sweep campaign, into its report.

The grading is a campaign (hilbench/front/sweep/) over two keys, student x scenario, whose jobs
the grade runner (runner.py) runs: the same engines (local worker processes or Dask, with its
batching), the same rows in OUT/runs.parquet and OUT/summary.csv, the same resuming (a re-run with
the same --out runs only what has no verdict yet). The campaign's identity holds the battery and
every ELF's sha256, so a folder of another grading (a changed ELF, another battery) is refused.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence, TextIO

from hilbench.front.grade.battery import Battery, load_battery
from hilbench.front.grade.runner import RUNNER, SCENARIO_KEY, STUDENT_KEY
from hilbench.front.grade.students import Student, find_students
from hilbench.front.sweep.campaign import Campaign
from hilbench.front.sweep.run import Engine, SweepResult, run_campaign
from hilbench.front.sweep.worker import Row

FIGURES_DIR = "figures"
JUNIT_DIR = "junit"


@dataclass(frozen=True)
class GradeResult:
    battery: Battery
    students: tuple[Student, ...]
    rows: tuple[Row, ...]          # one per student x scenario, by run_id (student-major)
    sweep: SweepResult
    out_dir: Path
    report_path: Path

    def rows_of(self, student: str) -> list[Row]:
        return [row for row in self.rows if row.get(STUDENT_KEY) == student]

    def passed(self, student: str) -> bool:
        rows = self.rows_of(student)
        return bool(rows) and all(row.get("outcome") == "pass" for row in rows)


def grading_campaign(battery: Battery, students: Sequence[Student], out_dir: Path) -> Campaign:
    """The campaign of a grading: grid student x scenario (student slowest), run by the grade runner."""
    payload = {"scenarios": [s.to_dict() for s in battery.scenarios],
               "checks": list(battery.checks) if battery.checks is not None else None, "figure": battery.figure,
               "budget": battery.budget.to_dict(), "students": {s.name: str(s.elf) for s in students},
               "figures_dir": str((out_dir / FIGURES_DIR).resolve())}
    # What makes the rows of a folder this grading's: the battery, and the bytes of every ELF
    # (paths and the output folder may move).
    identity = {"scenarios": payload["scenarios"], "checks": payload["checks"], "figure": battery.figure,
                "budget": payload["budget"], "elfs": {s.name: s.sha256 for s in students}}
    return _GradingCampaign(
        name=battery.name, source=battery.source, config_text=battery.config_text, config_source=battery.config_source,
        fixed=battery.fixed, seed=0, samples=1, loop=None,
        grid=((STUDENT_KEY, tuple(s.name for s in students)), (SCENARIO_KEY, tuple(s.name for s in battery.scenarios))),
        random=(), seed_runs=False, plot_x=STUDENT_KEY, plot_y=SCENARIO_KEY, plot_metric="pass", runner=RUNNER,
        payload=json.dumps(payload), identity_text=json.dumps(identity, sort_keys=True))


@dataclass(frozen=True)
class _GradingCampaign(Campaign):
    identity_text: str = ""

    def identity(self) -> str:
        import hashlib

        held = [self.config_text, list(self.fixed), [[k, list(v)] for k, v in self.grid], self.runner,
                self.identity_text]
        return hashlib.sha256(json.dumps(held).encode()).hexdigest()[:16]


def grade(elfs: Sequence[str | Path] | str | Path, battery: str | Path | Battery | None = None,
          out: str | Path | None = None, engine: Engine | None = None, progress: bool = False,
          stream: TextIO | None = None) -> GradeResult:
    """Every ELF (a folder of them, or files) against every scenario of `battery` (default: the
    packaged lab6_part3.toml) on the emulated STM32F446; writes OUT (default grades/<battery
    name>): report.html, runs.parquet, summary.csv, grades.csv, junit/STUDENT.xml, figures/.
    `engine`: the sweep's LocalEngine (default, one worker per core) or DaskEngine."""
    from hilbench.front.grade.report import write_reports
    from hilbench.front.sweep.engines import LocalEngine

    paths = [elfs] if isinstance(elfs, (str, Path)) else list(elfs)
    loaded = battery if isinstance(battery, Battery) else load_battery(battery)
    students = find_students(paths)
    out_dir = Path(out) if out is not None else Path("grades") / loaded.name
    campaign = grading_campaign(loaded, students, out_dir)
    engine = engine or LocalEngine(log_dir=out_dir / "workers")
    result = run_campaign(campaign, out_dir, engine, progress=progress, stream=stream)
    report = write_reports(out_dir, loaded, students, result.rows)
    return GradeResult(battery=loaded, students=tuple(students), rows=result.rows, sweep=result, out_dir=out_dir,
                       report_path=report)


def context_for_one(battery: Battery, student: Student, figures_dir: Path | None = None) -> tuple[Any, list[Any]]:
    """The RunContext and the jobs of one student's grading, to run in this process (the pytest
    plugin: a student runs the grader's battery on their own machine)."""
    from hilbench.front.sweep.worker import RunContext

    campaign = grading_campaign(battery, [student], figures_dir or Path("."))
    payload = json.loads(campaign.payload)
    if figures_dir is None:
        payload["figures_dir"] = ""
    context = RunContext(campaign.config_text, campaign.config_source, campaign.fixed, None, runner=RUNNER,
                         payload=json.dumps(payload))
    return context, list(campaign.iter_jobs())
