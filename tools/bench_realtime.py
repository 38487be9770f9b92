#!/usr/bin/env python3
"""Benchmark: real-time factor of the default scenario in lockstep, and where the time goes.

Runs the whole scenario several times (median wall time, simulated seconds per wall second),
then times the parts on their own in the same process: the plant alone (the same inputs) and
the controller alone (the recorded sensor stream fed to a fresh firmware); bookkeeping
(sensors, frames, recording, verdict) is the rest. Machine noise: read the medians and ratios.

    .venv/bin/python tools/bench_realtime.py [--repeats 5] [--controller python]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from hilbench.assemble import run_scenario
from hilbench.config import load_config
from hilbench.design import design_from_config
from hilbench.mcu import Registers, make_firmware
from hilbench.mcu.peripherals import PeripheralModel
from hilbench.plants import make_plant


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--controller", default="python")
    args = parser.parse_args()
    config = load_config()
    design = design_from_config(config)
    walls, result = [], None
    for _ in range(args.repeats):
        result = run_scenario(config, controller=args.controller, design=design)
        walls.append(result.outcome.wall_seconds)
    assert result is not None and result.verdict.passed
    plant_cols = result.memory.columns("plant")
    sim = config.scenario.duration
    wall = statistics.median(walls)

    plant_times = []
    for _ in range(args.repeats):
        plant = make_plant(config)
        plant.reset()
        started = time.perf_counter()
        dt = config.plant.dt
        for i, u in enumerate(plant_cols["u_volts"][:-1].tolist()):
            plant.step(i * dt, dt, u)
        plant_times.append(time.perf_counter() - started)

    mcu_cols = result.memory.columns("mcu")
    ctrl_times = []
    # The sensor values each tick saw: the plant sample at the tick's time.
    rows = np.searchsorted(plant_cols["t"], mcu_cols["t"] - 1e-9)
    stream = list(zip(plant_cols["encoder_count"][rows].astype(int).tolist(), plant_cols["pot_volts"][rows].tolist()))
    periph = PeripheralModel(config.sensors)
    for _ in range(args.repeats):
        fw = make_firmware(args.controller, config, design)
        regs = Registers()
        fw.power_on(regs)
        fw.console("MPC start")
        started = time.perf_counter()
        for edges, volts in stream:
            periph.latch(regs, edges, volts, False)
            fw.tick()
        ctrl_times.append(time.perf_counter() - started)
        fw.close()

    plant_s, ctrl_s = statistics.median(plant_times), statistics.median(ctrl_times)
    other_s = max(wall - plant_s - ctrl_s, 0.0)
    print(f"default scenario, controller {args.controller}: {sim:.0f} s simulated, median of {args.repeats} runs")
    print(f"  wall {wall:.3f} s (runs: {', '.join(f'{w:.3f}' for w in walls)})")
    print(f"  real-time factor {sim / wall:.1f}x  (target >= 20x with the Python controller)")
    print(f"  plant       {plant_s:.3f} s  {100 * plant_s / wall:5.1f} %  ({1e6 * plant_s / (len(plant_cols['t']) - 1):.2f} us/step)")
    print(f"  controller  {ctrl_s:.3f} s  {100 * ctrl_s / wall:5.1f} %  ({1e6 * ctrl_s / len(stream):.1f} us/tick)")
    print(f"  bookkeeping {other_s:.3f} s  {100 * other_s / wall:5.1f} %  (sensors, frames, recording, verdict)")


if __name__ == "__main__":
    main()
