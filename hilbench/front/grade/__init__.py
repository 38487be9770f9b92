"""Grade layer: `hilbench grade ELF_DIR|ELF...`, a class's ELFs against a battery of scenarios.

battery.py reads the battery file (its scenarios, the checks that count, the budget of a run);
students.py finds the ELFs and reads what each is (sha256s, flash and RAM used); runner.py runs
one student's ELF in one scenario in a sweep worker, within the budget; run.py makes the grading a
sweep campaign (student x scenario) on the sweep's engines and writes the report (report.py:
report.html, grades.csv, junit/STUDENT.xml); command.py is the command line.
"""

from __future__ import annotations

from typing import Any

__all__ = ["Battery", "GradeResult", "load_battery", "grade"]


def __getattr__(name: str) -> Any:
    """The public names, imported on first use (the CLI builds its parser without pyarrow)."""
    if name in ("Battery", "load_battery"):
        from hilbench.front.grade import battery

        return getattr(battery, name)
    if name in ("GradeResult", "grade"):
        from hilbench.front.grade import run

        return getattr(run, name)
    raise AttributeError(f"module 'hilbench.front.grade' has no attribute {name!r}")
