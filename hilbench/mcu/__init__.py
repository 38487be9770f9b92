"""MCU layer: the device under test in software: peripherals, task timer and firmware backends.

Backends: `python` (the lab's MPC task in Python, the oracle). The C firmware's host build
plugs in behind the same `Firmware` interface.
"""

from __future__ import annotations

from hilbench.config.schema import BenchConfig
from hilbench.design.design import Design
from hilbench.errors import ConfigError
from hilbench.mcu.emulated import EmulatedMcu, McuOutputs
from hilbench.mcu.firmware import Firmware, PythonFirmware, Telemetry
from hilbench.mcu.peripherals import Registers

CONTROLLERS = ("python",)


def make_firmware(name: str, config: BenchConfig, design: Design) -> Firmware:
    """The firmware backend called `name`."""
    if name == "python":
        return PythonFirmware(config, design)
    raise ConfigError(f"--controller {name!r}: unknown controller; known: {', '.join(CONTROLLERS)}")


__all__ = ["CONTROLLERS", "EmulatedMcu", "Firmware", "McuOutputs", "PythonFirmware", "Registers", "Telemetry",
           "make_firmware"]
