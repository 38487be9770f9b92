#!/usr/bin/env python3
"""Benchmark: `hilbench grade` on this machine: a class of ELFS hand-ins (default 20: board ELFs of
different horizons and weights, and a HardFault, a firmware that never starts and one that misses
its deadline, tools/grade_class.py) x SCENARIOS scenarios (default 5, the packaged battery's
first, each cut to --duration seconds) on the local engine.

It grades the class with 1 worker and with 2 workers (fresh output folders, one after the other)
and prints, for each, the wall time, the CPU time of the workers and of this process, and runs per
second; then the speed-up of 2 workers against 1 (wall and CPU ratio: a CPU ratio near 1.0 with a
wall ratio under 1.8 means the machine's other jobs took the second core). Then the per-run cost
against a lone `hilbench run --target f446 --elf ELF` of the same ELF in each scenario (a process
each): the grade's CPU per run over the lone process's CPU (the lone run pays its imports, its
design and its ELF load every time; the grading once per worker), and the grade row's wall time
over the lone run's own loop time (metrics.wall_seconds): what the grade runner adds to a run
(its plan, the budget's watchdog, the hand-in figure of the figure scenario).

    .venv/bin/python tools/bench_grade.py [--elfs 20] [--scenarios 5] [--duration 10]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))   # this checkout's hilbench, first
sys.path.insert(0, str(ROOT / "tools"))

import grade_class  # noqa: E402

from hilbench.front.grade.battery import load_battery  # noqa: E402
from hilbench.front.grade.run import grade  # noqa: E402
from hilbench.front.sweep.engines import LocalEngine  # noqa: E402


def _cpu() -> tuple[float, float]:
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime, kids.ru_utime + kids.ru_stime


def _battery(folder: Path, scenarios: int, duration: float) -> Path:
    """The packaged battery's first `scenarios` scenarios, each `duration` s long (the push at a third)."""
    packaged = load_battery()
    lines = [f'name = "bench-grade"', f'checks = {json.dumps(list(packaged.checks or []))}',
             f'figure = "{packaged.figure}"', "[budget]", "wall_s = 600"]
    for s in packaged.scenarios[:scenarios]:
        items = [i for i in s.set if not i.startswith("scenario.duration=")] + [f"scenario.duration={duration:g}"]
        lines += ["[[scenario]]", f'name = "{s.name}"', f"set = {json.dumps(items)}"]
        if s.schedule_text:
            lines.append(f'schedule = ["at {duration / 3:g} s push 0.2 N s"]')
    path = folder / "battery.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def _grade(elfs: Path, battery: Path, out: Path, workers: int) -> dict[str, float]:
    self0, kids0 = _cpu()
    started = time.perf_counter()
    result = grade(elfs, battery, out, LocalEngine(workers, log_dir=out / "workers"))
    wall = time.perf_counter() - started
    self1, kids1 = _cpu()
    runs = len(result.rows)
    return {"wall": wall, "workers_cpu": kids1 - kids0, "self_cpu": self1 - self0, "runs": runs,
            "rows": result.rows}   # type: ignore[dict-item]


def _lone(elf: Path, battery_path: Path, scenario: str, tmp: Path) -> tuple[float, float]:
    """(process CPU [s], the run's own loop wall time [s]) of `hilbench run --target f446 --elf ELF`."""
    battery = load_battery(battery_path)
    s = battery.scenario(scenario)
    cmd = [sys.executable, "-m", "hilbench", "run", "--target", "f446", "--elf", str(elf), "--no-log",
           "--json", str(tmp / "v.json")]
    for item in (*battery.fixed, *s.set):
        cmd += ["--set", item]
    if s.schedule_text:
        (tmp / "schedule.txt").write_text(s.schedule_text)
        cmd += ["--schedule", str(tmp / "schedule.txt")]
    _, kids0 = _cpu()
    subprocess.run(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    _, kids1 = _cpu()
    loop = json.loads((tmp / "v.json").read_text())["metrics"]["wall_seconds"]
    return kids1 - kids0, loop


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elfs", type=int, default=20, help="hand-ins (default 20; the last 3 are the broken ones)")
    parser.add_argument("--scenarios", type=int, default=5, help="scenarios of the packaged battery (default 5)")
    parser.add_argument("--duration", type=float, default=10.0, help="each scenario's duration [s] (default 10)")
    args = parser.parse_args()
    if not grade_class.have_arm_gcc():
        print("arm-none-eabi-gcc and binutils are needed (tools/install-system-deps.sh)", file=sys.stderr)
        return 2
    broken = grade_class.BROKEN[:min(3, args.elfs)]
    with tempfile.TemporaryDirectory(prefix="bench-grade-") as name:
        tmp = Path(name)
        t0 = time.perf_counter()
        grade_class.build_class(tmp / "elfs", good=args.elfs - len(broken), broken=broken)
        print(f"class of {args.elfs} ELFs ({len(broken)} broken) built in {time.perf_counter() - t0:.1f} s")
        battery = _battery(tmp, args.scenarios, args.duration)
        print(f"battery: {args.scenarios} scenarios of {args.duration:g} s; load average {os.getloadavg()[0]:.1f}")
        results = {}
        for workers in (1, 2):
            r = results[workers] = _grade(tmp / "elfs", battery, tmp / f"out-{workers}", workers)
            print(f"  {workers} worker{'s' if workers > 1 else ' '}: {r['runs']} runs in {r['wall']:.1f} s wall "
                  f"({r['runs'] / r['wall']:.2f} runs/s), workers' CPU {r['workers_cpu']:.1f} s, this process "
                  f"{r['self_cpu']:.1f} s; load average {os.getloadavg()[0]:.1f}")
        one, two = results[1], results[2]
        print(f"speed-up, 2 workers against 1: wall {one['wall'] / two['wall']:.2f}x, CPU ratio "
              f"{(two['workers_cpu'] + two['self_cpu']) / (one['workers_cpu'] + one['self_cpu']):.2f} (2 over 1)")
        first = next(p for p in sorted((tmp / "elfs").glob("student_*.elf")))
        lone_cpu, lone_loop, grade_wall = [], [], []
        rows = {(r["student"], r["scenario"]): r for r in one["rows"]}   # type: ignore[union-attr]
        for s in load_battery(battery).scenarios:
            cpu, loop = _lone(first, battery, s.name, tmp)
            lone_cpu.append(cpu)
            lone_loop.append(loop)
            grade_wall.append(float(rows[(first.stem, s.name)]["run_wall_seconds"]))
        grade_cpu_per_run = (one["workers_cpu"] + one["self_cpu"]) / one["runs"]
        print(f"per run, {first.name} in each scenario: a lone `hilbench run --target f446` process takes "
              f"{statistics.mean(lone_cpu):.2f} s CPU (its loop {statistics.median(lone_loop):.2f} s wall, median); "
              f"the grading {grade_cpu_per_run:.2f} s CPU per run (1 worker, all {one['runs']} runs): "
              f"{grade_cpu_per_run / statistics.mean(lone_cpu):.2f}x the lone process")
        ratios = [g / loop for g, loop in zip(grade_wall, lone_loop)]
        print(f"the grade row's wall time over the lone run's loop, same ELF and scenario: median "
              f"{statistics.median(ratios):.2f}x (per scenario: {', '.join(f'{x:.2f}' for x in ratios)}; the first "
              "run of a worker pays its imports and design)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
