#!/usr/bin/env python3
"""Benchmark: the board's ELF on the emulated STM32F446 (`--target f446`) beside the host build.

Runs the default scenario (30 s simulated) R times on each target, taking turns so machine
noise hits both alike, and prints for each the median wall time, its real-time factor
(simulated seconds / wall seconds; the issue's aim for f446 is >= 10x) and the process CPU time
of the run (what the run cost on a loaded machine), then the firmware's own DWT cycles per
control step (p50, max; instruction-count time, deterministic) and the rule-check warnings.

    .venv/bin/python tools/bench_f446.py [--rounds 3] [--duration 30]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hilbench.assemble import run_scenario  # noqa: E402
from hilbench.config import load_config  # noqa: E402
from hilbench.design import design_from_config  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--duration", type=float, default=None, help="simulated seconds (default: the scenario's)")
    args = parser.parse_args()
    config = load_config(None)
    design = design_from_config(config)
    duration = args.duration or config.scenario.duration
    run_scenario(config, design=design, target="f446", duration_s=0.1)   # build the ELF and the C hook first
    wall: dict[str, list[float]] = {"c": [], "f446": []}
    cpu: dict[str, list[float]] = {"c": [], "f446": []}
    last = {}
    for _ in range(args.rounds):
        for target in ("c", "f446"):
            kwargs = {"controller": "c"} if target == "c" else {"target": "f446"}
            w0, c0 = time.perf_counter(), time.process_time()
            result = run_scenario(config, design=design, duration_s=duration, **kwargs)
            wall[target].append(time.perf_counter() - w0)
            cpu[target].append(time.process_time() - c0)
            assert result.verdict.passed, result.verdict.report()
            last[target] = result
    print(f"default scenario, {duration:g} s simulated, {args.rounds} rounds (median):")
    for target, label in (("c", "host build (--target emulated)"), ("f446", "board ELF (--target f446)")):
        w, c = statistics.median(wall[target]), statistics.median(cpu[target])
        print(f"  {label:32s} wall {w:6.2f} s = {duration / w:5.1f}x real time; CPU {c:6.2f} s = "
              f"{duration / c:5.1f}x real time per CPU second")
    print(f"  f446 / host wall ratio: {statistics.median(wall['f446']) / statistics.median(wall['c']):.1f}")
    mcu = last["f446"].memory.columns("mcu")
    cycles = mcu["compute_instructions"]
    print(f"  MPC task, firmware's DWT cycles per step at N = {design.N}: p50 {np.median(cycles):.0f}, "
          f"max {cycles.max():.0f} (instruction-count time: 1 cycle per instruction)")
    du = np.abs(last["f446"].memory.columns("plant")["u_volts"] - last["c"].memory.columns("plant")["u_volts"])
    print(f"  largest |u| difference f446 vs host over {du.size} plant steps: {du.max():g} V")
    warnings = [e.message for e in last["f446"].memory.events if e.kind == "warning"]
    print(f"  rule-check warnings of the board ELF: {len(warnings)}")
    for message in warnings:
        print(f"    {message}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
