"""MCU layer: the device under test in software: peripherals, task timer and firmware backends.

Controllers (`--controller`) of the emulated MCU: `c` (the C firmware of firmware/, built for the
host and loaded with ctypes: the default) and `python` (the lab's MPC task in Python, the
oracle), behind one `Firmware` interface. The C backend is imported only when chosen. Where a
firmware runs (`--target`: this emulated MCU, or its ARM build in qemu-system-arm) is the
target registry's business (hilbench/targets/).
"""

from __future__ import annotations

from hilbench.config.schema import BenchConfig
from hilbench.design.design import Design
from hilbench.errors import ConfigError
from hilbench.mcu.emulated import EmulatedMcu, McuOutputs
from hilbench.mcu.firmware import Firmware, PythonFirmware, Telemetry
from hilbench.mcu.peripherals import Registers

CONTROLLERS = ("c", "python")


def make_firmware(name: str, config: BenchConfig, design: Design) -> Firmware:
    """The firmware backend called `name`."""
    if name == "python":
        return PythonFirmware(config, design)
    if name == "c":
        from hilbench.mcu.c_firmware import CFirmware
        return CFirmware(config, design)
    raise ConfigError(f"--controller {name!r}: unknown controller; known: {', '.join(CONTROLLERS)}")


__all__ = ["CONTROLLERS", "EmulatedMcu", "Firmware", "McuOutputs", "PythonFirmware", "Registers", "Telemetry",
           "make_firmware"]
