"""The run plan: everything a run needs, decided once before anything opens, then handed down.

`make_plan` checks the target and controller (or the rig and its ports), the live options
(--schedule, --pace, --panel), picks the loop, designs the controller once and lets the target
(or the rig's transports) prepare its firmware once: the ELF is found, loaded and checked here,
and its typed identity (`FirmwareImageId`) is what the verdict and the provenance name. Every
problem is a ConfigError (exit 2) raised before a port, a process or a file is opened.
`run_plan` (assemble.py) opens, runs and closes what the plan says; nothing below it designs,
finds an ELF or checks an option again.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from hilbench.config.schema import BenchConfig
from hilbench.control.design import Design, design_from_config
from hilbench.core.errors import ConfigError
from hilbench.core.firmware_id import FirmwareImageId
from hilbench.loop.compiled import LoopKind, choose_loop
from hilbench.scenario.schedule import Schedule, check_schedule
from hilbench.devices.targets import DEFAULT_TARGET, check_target, preflight_target

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.config.rig_schema import RigConfig

BOARD_CONTROLLER = "board"   # a rig's board runs its own firmware
RIG_TARGET = "rig"


@dataclass(frozen=True)
class RunPlan:
    """A run checked before anything runs: what `run_plan` opens, and what provenance says."""

    config: BenchConfig
    design: Design
    controller: str | None               # None on a rig (the board runs its own)
    target: str
    rig: "RigConfig | None" = None
    duration_s: float | None = None
    overrides: tuple[str, ...] = ()
    loop: LoopKind = LoopKind.PYTHON     # the loop chosen (compiled or python)
    requested_loop: LoopKind | None = None   # what was asked for (--loop), for the check once the transport is open
    schedule: Schedule = field(default_factory=lambda: Schedule(()))
    pace: float | None = None
    panel: bool = False
    # What the target's preflight (or the rig's transport kinds) prepared: handed to their factories.
    prepared: Any = None
    firmware: FirmwareImageId | None = None   # the identity of the ELF the run runs, if it runs one

    @property
    def elf(self) -> tuple[str, str] | None:
        """(path, sha256) of the firmware image, as the run's header prints it."""
        return None if self.firmware is None else (str(self.firmware.path), self.firmware.sha256)


def rig_in_software(rig: "RigConfig") -> bool:
    """The rig's transports all run in this process (`--port emulated`: the emulated wired rig)."""
    from hilbench.config.rig_schema import is_emulated_port

    return all(spec.kind == "serial_shim" and is_emulated_port(getattr(spec.options, "port", ""))
               for spec in rig.transports.values())


def check_live_run(config: BenchConfig, schedule: Schedule, pace: float | None, target: str,
                   controller: str | None, rig: "RigConfig | None", loop: LoopKind | None,
                   duration_s: float | None = None, panel: bool = False) -> LoopKind | None:
    """What --schedule, --pace and --panel need, checked before anything runs (ConfigError: exit 2);
    returns the loop to ask for: they run the Python loop (the compiled core runs whole blocks in C)."""
    if panel and rig is not None:
        raise ConfigError("--panel: not on a rig (the board runs its own firmware and the plant is real); "
                          "the panel drives the lockstep targets")
    check_schedule(schedule, config, target, controller, realtime_rig=rig is not None, duration_s=duration_s)
    if pace is not None and (isinstance(pace, bool) or not isinstance(pace, (int, float))
                             or not 0 < pace < float("inf")):
        raise ConfigError(f"--pace {pace!r}: expected a finite number > 0 (1.0: wall-clock pace, 0.25: slow motion)")
    if pace is not None and rig is not None and not rig_in_software(rig):
        raise ConfigError("--pace: a rig runs in real time already (only an emulated rig, --port emulated, is paced)")
    if schedule or pace is not None or panel:
        if loop is LoopKind.COMPILED:
            raise ConfigError("--loop compiled: not available with --schedule, --pace or --panel (they run the Python "
                              "loop; leave --loop out)")
        return LoopKind.PYTHON
    return loop


def make_plan(config: BenchConfig, *, controller: str | None = None, target: str | None = None,
              rig: "RigConfig | None" = None, duration_s: float | None = None, design: Design | None = None,
              loop: LoopKind | None = None, schedule: Schedule | None = None, pace: float | None = None,
              panel: bool = False, overrides: tuple[str, ...] = (), prepared: Any = None) -> RunPlan:
    """The run plan of one run, every check made and the firmware prepared (see the module's doc).

    prepared: what the target's preflight gave an earlier plan of the same firmware (a loaded
    ELF): not prepared again (`hilbench grade` loads each student's ELF once per worker)."""
    target = target or DEFAULT_TARGET
    if panel and pace is None:
        pace = 1.0   # a person works the panel: wall-clock pace
    if rig is None:
        controller = check_target(target, controller)
    schedule = schedule or Schedule(())
    requested = check_live_run(config, schedule, pace, target, controller, rig, loop, duration_s, panel=panel)
    chosen = choose_loop(requested, config, controller if rig is None else BOARD_CONTROLLER, rig, target)
    design = design or design_from_config(config)
    if rig is None:
        prepared = prepared if prepared is not None else preflight_target(target, config, design)
        firmware = getattr(prepared, "identity", None)
    else:
        from hilbench.devices.rig.registry import prepare_rig

        prepared = prepare_rig(rig, config, design)
        identities = [made.identity for made in prepared.values() if hasattr(made, "identity")]
        firmware = identities[0] if identities else None
    return RunPlan(config=config, design=design, controller=controller, target=target, rig=rig,
                   duration_s=duration_s, overrides=overrides, loop=chosen, requested_loop=requested,
                   schedule=schedule, pace=pace, panel=panel, prepared=prepared, firmware=firmware)


__all__ = ["BOARD_CONTROLLER", "RIG_TARGET", "RunPlan", "check_live_run", "make_plan", "rig_in_software"]
