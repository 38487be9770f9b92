"""Grade layer: the `hilbench grade` command's arguments and its run (cli.py dispatches here)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


EXIT_DONE, EXIT_ERRORS = 0, 1


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    grade = sub.add_parser(
        "grade", help="grade a class: every student's ELF against a battery of scenarios on the emulated STM32F446",
        description="Run every ELF (ELF_DIR: every *.elf under it; or the files named) against every scenario of "
        "a battery file (default: the packaged battery of the handout's part 3, docs/reference/battery-file.md) on "
        "the emulated STM32F446 (`hilbench run --target f446 --elf`), each run within the battery's budget, and "
        "write OUT/report.html (the class summary and each student's verdicts), OUT/grades.csv, OUT/runs.parquet, "
        "OUT/summary.csv and OUT/junit/STUDENT.xml. A re-run with the same --out runs only what has no verdict "
        "yet. Exit 0: every run has a verdict (pass or fail); 1: some runs are errors (a refused ELF, a run over "
        "its budget, a worker that died); 2: a bad battery, path or option.")
    grade.add_argument("elfs", nargs="+", metavar="ELF_DIR|ELF", help="a folder of students' ELFs, or ELF files")
    grade.add_argument("--battery", metavar="BATTERY.toml",
                       help="the scenarios, the checks that count and the budget (default: the packaged "
                       "lab6_part3.toml)")
    grade.add_argument("--out", metavar="DIR", help="output folder (default: grades/<battery name>)")
    grade.add_argument("--engine", choices=("local", "dask"), default="local",
                       help="local: worker processes on this machine (default); dask: a Dask distributed scheduler")
    grade.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="--engine dask: the scheduler's address")
    grade.add_argument("--workers", type=int, metavar="N", help="--engine local: worker processes (default: all cores)")
    grade.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def cmd_grade(args: argparse.Namespace) -> int:
    from hilbench.front.grade.battery import load_battery
    from hilbench.front.grade.report import summarize
    from hilbench.front.grade.run import grade
    from hilbench.front.sweep.command import engine_from_args

    battery = load_battery(args.battery)
    out = Path(args.out) if args.out else Path("grades") / battery.name
    engine = engine_from_args(args, out)
    print(f"hilbench grade: battery {battery.name} ({battery.source}), {len(battery.scenarios)} scenarios "
          f"({', '.join(s.name for s in battery.scenarios)}), {engine.describe()}, into {out}", flush=True)
    result = grade(args.elfs, battery, out, engine, progress=not args.no_progress)
    sweep = result.sweep
    print(f"{len(result.students)} students x {len(battery.scenarios)} scenarios: {sweep.ran} runs in "
          f"{sweep.wall_seconds:.1f} s" + (f", {sweep.skipped} done before" if sweep.skipped else ""))
    summaries = sorted((summarize(st, result.rows_of(st.name), len(battery.scenarios)) for st in result.students),
                       key=lambda s: s.rank)
    width = max(len(s.student.name) for s in summaries)
    for s in summaries:
        reason = f"  {s.reason}" if s.reason else ""
        print(f"  {s.student.name:<{width}}  {s.result.upper():<5} {s.passed}/{len(battery.scenarios)}{reason}"[:200])
    print(f"report written to {result.report_path} (rows in {sweep.store.parquet_path}, grades in "
          f"{out / 'grades.csv'}, JUnit in {out / 'junit'})")
    if sweep.errors:
        print(f"hilbench grade: {sweep.errors} runs ended in an error (the report says why)", file=sys.stderr)
    return EXIT_ERRORS if sweep.errors else EXIT_DONE
