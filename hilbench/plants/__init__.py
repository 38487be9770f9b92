"""Plants layer: the Plant interface and its backends, chosen by `[plant] kind`."""

from __future__ import annotations

import dataclasses

from hilbench.config.schema import BenchConfig
from hilbench.plants.base import Plant, PlantError, PlantOutputs


def make_plant(config: BenchConfig) -> Plant:
    """The plant named by `[plant] kind` (backends import lazily: an FMU costs nothing until chosen)."""
    from hilbench.plants.faults import DisturbedNativePlant, has_plant_forces, plant_robot

    robot = plant_robot(config)   # [robot] with the faults' parameter spread (the design keeps [robot])
    if config.plant.kind == "native":
        from hilbench.plants.native import NativeRobotPlant

        if has_plant_forces(config.faults):
            return DisturbedNativePlant(robot, config.scenario, config.faults)
        return NativeRobotPlant(robot, config.scenario)
    if config.plant.kind == "fmu":
        from hilbench.plants.fmu_isolated import IsolatedFmuPlant, should_isolate

        if should_isolate(config):
            return IsolatedFmuPlant(config)   # the FMU's binary in a worker process, behind a watchdog
        from hilbench.plants.fmu import FmuPlant   # imports fmpy only now

        return FmuPlant(dataclasses.replace(config, robot=robot) if robot is not config.robot else config)
    raise AssertionError(f"plant.kind {config.plant.kind!r} passed validation but has no backend")


__all__ = ["Plant", "PlantError", "PlantOutputs", "make_plant"]
