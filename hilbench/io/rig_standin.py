"""I/O layer (test support): a whole rig's stand-in, one emulated board behind every front a rig names.

For a rig file, `RigStandIn` builds one `StandInBoard` (the MCU running `controller`, its task
timer in wall time) and wires to it a stand-in for each transport, on the signals the rig gives
that transport: the serial shim on a TCP socket (shim_standin.py), a Modbus DAQ as a pymodbus
server (modbus_standin.py), a CAN node on the rig's python-can channel (can_standin.py). `rig` is
the rig with its ports pointed at them. As a process (everything but CAN: python-can's virtual
bus does not leave the process):

  python -m hilbench.io.rig_standin --rig configs/rigs/modbus_tcp_daq.toml [--controller c]

prints `READY NAME=PORT ...` and serves until stdin closes or it is terminated.
"""

from __future__ import annotations

import argparse
import dataclasses
import signal
import sys
from typing import Any, Mapping

from hilbench.config.schema import BenchConfig
from hilbench.design.design import Design
from hilbench.io.board import StandInBoard
from hilbench.rig.registry import carried_by
from hilbench.rig.schema import RigConfig


class RigStandIn:
    """`with RigStandIn(rig, config, controller) as stand_in: run_scenario(config, rig=stand_in.rig)`.

    `faults` maps a transport name to its stand-in's faults (StandInFaults, ModbusFaults, CanFaults)."""

    def __init__(self, rig: RigConfig, config: BenchConfig, controller: str, design: Design | None = None,
                 faults: Mapping[str, Any] | None = None) -> None:
        faults = dict(faults or {})
        self.board = StandInBoard(config, controller, design)
        self.fronts: dict[str, Any] = {}
        transports = dict(rig.transports)
        try:
            for name, signals in carried_by(rig).items():
                spec = rig.transports[name]
                kw = {"faults": faults[name]} if name in faults else {}
                if spec.kind == "serial_shim":
                    from hilbench.io.shim_standin import ShimStandIn, StandInThread

                    front = StandInThread.tcp(ShimStandIn(config, controller, design, board=self.board,
                                                          wired=signals, **kw))
                    port = front.url
                elif spec.kind == "modbus":
                    from hilbench.io.modbus_standin import ModbusStandIn

                    front = ModbusStandIn(self.board, spec.options, signals, **kw)
                    port = front.url
                elif spec.kind == "can":
                    from hilbench.io.can_standin import CanStandIn

                    front = CanStandIn(self.board, spec.options, signals, **kw)
                    port = None
                else:
                    raise ValueError(f"no stand-in for transport kind {spec.kind!r}")
                self.fronts[name] = front
                if port is not None:
                    transports[name] = dataclasses.replace(spec, options=dataclasses.replace(spec.options, port=port))
            self.board.start()
        except BaseException:
            self.close()
            raise
        self.rig = dataclasses.replace(rig, transports=transports)

    def close(self) -> None:
        for front in self.fronts.values():
            front.close()
        self.fronts.clear()
        self.board.close()

    def __enter__(self) -> "RigStandIn":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def main(argv: list[str] | None = None) -> int:
    from hilbench.config import load_config
    from hilbench.rig import load_rig

    parser = argparse.ArgumentParser(prog="python -m hilbench.io.rig_standin",
                                     description="A rig's stand-in: the emulated board behind its transports.")
    parser.add_argument("--rig", required=True, help="rig TOML (its CAN transports need the in-process stand-in)")
    parser.add_argument("--config", help="bench TOML (default: the packaged type1_dc.toml)")
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    parser.add_argument("--controller", default="python", help="firmware the emulated MCU runs")
    args = parser.parse_args(argv)
    sys.setswitchinterval(2e-4)   # the fronts must not wait 5 ms for the task thread's GIL
    rig = load_rig(args.rig)
    if any(spec.kind == "can" for spec in rig.transports.values()):
        parser.error("--rig: a CAN transport's virtual bus does not leave the process; use RigStandIn in-process")
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    with RigStandIn(rig, load_config(args.config, args.overrides), args.controller) as stand_in:
        ports = " ".join(f"{name}={stand_in.rig.transports[name].options.port}" for name in stand_in.fronts)
        print(f"READY {ports}", flush=True)
        try:
            sys.stdin.read()   # until the parent closes our stdin
        except KeyboardInterrupt:
            pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
