"""The one way through: config -> design -> plant + sensors + transport + recorders -> loop -> verdict.

The CLI and the tests both call `run_scenario`; nothing here knows about argparse or printing.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping, Sequence

import numpy as np

from hilbench.config.schema import BenchConfig
from hilbench.design.design import Design, design_from_config
from hilbench.io.base import Transport
from hilbench.io.emulated import EmulatedTransport
from hilbench.loop.clock import Clock, VirtualClock
from hilbench.loop.bench import Bench, Progress, RunOutcome
from hilbench.loop.compiled import CompiledBench, LoopKind, choose_loop, loop_for_transport
from hilbench.mcu import EmulatedMcu, make_firmware
from hilbench.plants import make_plant
from hilbench.record.base import MemoryRecorder, Recorder, RunInfo
from hilbench.scenario.verdict import Verdict, evaluate

if TYPE_CHECKING:
    from hilbench.rig.schema import RigConfig

DEFAULT_CONTROLLER = "c"   # the C firmware (parity with the Python oracle: tests/test_firmware_parity.py)


@dataclass(frozen=True)
class RunResult:
    verdict: Verdict
    outcome: RunOutcome
    memory: MemoryRecorder
    design: Design


def run_info(config: BenchConfig, design: Design, controller: str, transport: str) -> RunInfo:
    sections = {f.name: dataclasses.asdict(getattr(config, f.name)) for f in dataclasses.fields(config)
                if f.name not in ("name", "source")}
    return RunInfo(config_name=config.name, config_source=config.source, design_hash=design.design_hash,
                   controller=controller, transport=transport, seed=config.plant.seed, config=sections)


class _CloseAfterVerdict(Recorder):
    """Passes a recorder everything but holds its `close` back until the verdict is recorded.

    The loop closes its recorders when it ends, but the verdict is evaluated after the loop;
    `run_scenario` records it and then closes the real recorder with the loop's status.
    """

    def __init__(self, inner: Recorder) -> None:
        self.inner = inner
        self.status: str | None = None

    def open(self, info: RunInfo) -> None:
        self.inner.open(info)

    def record_block(self, stream: str, columns: Mapping[str, np.ndarray]) -> None:
        self.inner.record_block(stream, columns)

    def event(self, t_s: float, kind: str, message: str) -> None:
        self.inner.event(t_s, kind, message)

    def close(self, status: str) -> None:
        if self.status is None:
            self.status = status

    def _record_block(self, stream: str, columns: Mapping[str, np.ndarray]) -> None:   # pragma: no cover
        self.inner.record_block(stream, columns)


def run_scenario(config: BenchConfig, controller: str = DEFAULT_CONTROLLER, duration_s: float | None = None,
                 recorders: Sequence[Recorder] = (), progress: Progress | None = None,
                 design: Design | None = None, rig: "RigConfig | None" = None,
                 loop: LoopKind | None = None) -> RunResult:
    """Run the scenario in lockstep against the emulated MCU running `controller`, or, given a
    rig, in real time against the board behind the rig's transport (the board runs its own
    controller then).

    `recorders` see the whole run, then the verdict, and are closed last, whatever ends the run.
    """
    held = [_CloseAfterVerdict(r) for r in recorders]
    failure: BaseException | None = None
    try:
        loop_kind = choose_loop(loop, config, controller, rig)
        design = design or design_from_config(config)
        if rig is None:
            firmware = make_firmware(controller, config, design)
            try:
                mcu = EmulatedMcu(firmware, config.sensors, config.controller.T)
                transport: Transport = EmulatedTransport(mcu)   # powers the MCU on
            except BaseException:
                firmware.close()   # a firmware in a process (QEMU) must not outlive a failed power-on
                raise
            try:
                loop_kind = loop_for_transport(loop_kind, loop, transport)
            except BaseException:
                transport.close()
                raise
            clock: Clock = VirtualClock()
            trigger = {}
        else:
            from hilbench.loop.realtime import WallClock
            from hilbench.rig import open_rig_transport

            transport = open_rig_transport(rig, config)
            rt = rig.realtime
            clock = WallClock(config.plant.dt, spin_s=rt.spin_s, policy=rt.overrun_policy, cpu=rt.cpu,
                              fifo_priority=rt.fifo_priority or None)
            trigger = {"trigger_by_bench": rig.trigger.driver == "bench", "trigger_timeout_s": rig.trigger.timeout_s}
            controller = f"the board's ({rig.name} rig)"
        try:
            plant = make_plant(config)
        except BaseException:
            transport.close()   # opened first; nothing else would release the port
            raise
        memory = MemoryRecorder()
        bench_type = CompiledBench if loop_kind is LoopKind.COMPILED else Bench
        bench = bench_type(config, plant, transport, [memory, *held],
                      run_info(config, design, controller, transport.name), clock=clock, progress=progress, **trigger)
        outcome = bench.run(duration_s)
        verdict = evaluate(config, memory.columns("plant"), memory.columns("mcu"), outcome.wall_seconds,
                           outcome.status, outcome.reason, mcu_observable=transport.reports_telemetry)
        for h in held:
            h.inner.verdict(outcome.end_t_s, verdict.to_dict())
    except BaseException as exc:
        failure = exc
        raise
    finally:
        # Whatever escaped the loop (a bug, a Ctrl-C after it) must not leave a recording that says
        # "completed": the bench closed with the status it had when the exception went through.
        for h in held:
            status = h.status or "fault"
            if failure is not None:
                status = "aborted" if isinstance(failure, KeyboardInterrupt) else "fault"
                h.inner.event(0.0, status, f"{type(failure).__name__}: {failure}")
            h.inner.close(status)
    return RunResult(verdict=verdict, outcome=outcome, memory=memory, design=design)
