#!/usr/bin/env python3
"""Benchmark: `hilbench sweep` throughput on this machine, local engine and Dask.

Part 1: RUNS runs (default 1000) of the default 30 s scenario, the example campaign's keys (cart
mass +-20 % x theta0 0..0.25 rad x potentiometer noise) with enough Monte Carlo samples, on the
local engine over all cores, into a fresh folder. Target: 1000 runs in <= 60 s on the 2-core machine.

Part 2: the same DASK_RUNS runs on a Dask LocalCluster (worker processes on 127.0.0.1) of one
worker and on one of two workers, both clusters up, alternated for ROUNDS rounds; the ratio
of the medians is the speed-up of two workers against one. Target: >= 1.8x.

The machine's load average is printed beside the figures: the machine is shared, and a
loaded machine gives lower figures (both parts measure wall time).

    .venv/bin/python tools/bench_sweep.py [--runs 1000] [--dask-runs 200] [--rounds 4] [--no-dask] [--no-local]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from hilbench.sweep import load_campaign, run_campaign
from hilbench.sweep.engines import DaskEngine, LocalEngine

CAMPAIGN = """
name = "bench-sweep"
seed = 11
samples = {samples}
[grid]
"faults.robot_scale.mc" = {{ linspace = [0.8, 1.2, 5] }}
"scenario.theta0" = {{ linspace = [0.0, 0.25, 5] }}
[random]
"faults.pot_noise_volts" = {{ uniform = [0.0, 0.01] }}
"""


def _campaign(folder: Path, runs: int, tag: str) -> Path:
    path = folder / f"{tag}.toml"
    path.write_text(CAMPAIGN.format(samples=max(1, runs // 25)), encoding="utf-8")
    return path


def _load() -> str:
    one, five, _ = os.getloadavg()
    return f"load average {one:.2f} (1 min), {five:.2f} (5 min) on {os.cpu_count()} cores"


def local_part(folder: Path, runs: int) -> None:
    campaign = load_campaign(_campaign(folder, runs, "local"))
    started = time.perf_counter()
    result = run_campaign(campaign, folder / "local-out", LocalEngine(None, folder / "local-out" / "workers"),
                          progress=False)
    wall = time.perf_counter() - started
    print(f"local engine: {result.ran} runs of the 30 s scenario in {wall:.1f} s "
          f"({result.ran / wall:.1f} runs/s, {wall / result.ran * 1e3:.1f} ms a run over {os.cpu_count()} workers); "
          f"target <= 60 s for 1000 runs: {'met' if wall * 1000 / result.ran <= 60 else 'NOT met'}")
    print(f"  {result.passed} pass, {result.failed} fail, {result.errors} errors; {_load()}")


def dask_part(folder: Path, runs: int, rounds: int) -> None:
    import statistics

    from distributed import LocalCluster

    campaign_path = _campaign(folder, runs, "dask")
    walls: dict[int, list[float]] = {1: [], 2: []}
    clusters = {n: LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                                dashboard_address=None, silence_logs=40) for n in (1, 2)}
    try:
        engines = {n: DaskEngine(c.scheduler_address) for n, c in clusters.items()}
        for n, engine in engines.items():   # each worker imports hilbench and builds the design first
            run_campaign(load_campaign(campaign_path), folder / f"warm-{n}", engine, progress=False)
        for r in range(rounds):
            order = (1, 2) if r % 2 == 0 else (2, 1)   # alternate, so a load change hits both alike
            for n in order:
                started = time.perf_counter()
                # A new output folder: every run runs again (the campaign identity is the same).
                result = run_campaign(load_campaign(campaign_path), folder / f"dask-{r}-{n}", engines[n], progress=False)
                wall = time.perf_counter() - started
                walls[n].append(wall)
                print(f"  round {r + 1}: dask, {n} worker{'s' if n > 1 else ''}: {result.ran} runs in {wall:.2f} s "
                      f"({result.ran / wall:.1f} runs/s)", flush=True)
    finally:
        for cluster in clusters.values():
            cluster.close()
    one, two = statistics.median(walls[1]), statistics.median(walls[2])
    ratio = one / two
    pairs = ", ".join(f"{a / b:.2f}" for a, b in zip(walls[1], walls[2]))
    print(f"dask LocalCluster: 2 workers against 1: {ratio:.2f}x (medians {one:.2f} s and {two:.2f} s over {rounds} "
          f"rounds; per round {pairs}); target >= 1.8x: {'met' if ratio >= 1.8 else 'NOT met'}; {_load()}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--dask-runs", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=4, help="Dask rounds of 1 and 2 workers, alternated")
    parser.add_argument("--no-dask", action="store_true")
    parser.add_argument("--no-local", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        if not args.no_local:
            local_part(folder, args.runs)
        if not args.no_dask:
            dask_part(folder, args.dask_runs, args.rounds)


if __name__ == "__main__":
    main()
