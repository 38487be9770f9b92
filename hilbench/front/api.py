"""The public Python API behind `import hilbench`: load a config, design, run, replay.

The CLI and the pytest plugin go through the same calls: `plan_run` checks everything a run
needs before anything runs (config, overrides, target, controller, rig and its ports; each
problem a ConfigError, exit 2 in the CLI), `run_scenario` (hilbench/front/assemble.py) runs it, and
`Result` is what a user's test looks at.

    import hilbench
    result = hilbench.run(set={"controller.horizon": 15}, duration=5)
    result.assert_passed()            # AssertionError with the checks table if the verdict failed
    print(result.design.N, result.metrics["theta_max_abs_rad"])
"""

from __future__ import annotations

import hashlib
import json
import time
import weakref
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterator, Mapping, Sequence, Union

from hilbench.core.errors import ConfigError, DesignError, HilbenchError, OutputError, RecordingError, RunFault
from hilbench.core.status import RunStatus

if TYPE_CHECKING:   # pragma: no cover
    import numpy as np
    import pandas

    from hilbench.front.assemble import RunResult
    from hilbench.config.schema import BenchConfig
    from hilbench.control.design import Design
    from hilbench.loop.compiled import LoopKind
    from hilbench.front.plan import RunPlan
    from hilbench.record.base import Recorder
    from hilbench.scenario.schedule import ScheduleLike
    from hilbench.scenario.verdict import Verdict

PathLike = Union[str, Path]
Overrides = Union[Mapping[str, Any], Sequence[str], None]
ConfigLike = Union["BenchConfig", PathLike, None]


# The overrides a config was loaded with, so `run(config, set=...)` can add to them.
_LOADED_WITH: "weakref.WeakKeyDictionary[BenchConfig, tuple[str, ...]]" = weakref.WeakKeyDictionary()


def override_strings(overrides: Overrides, where: str = "set") -> list[str]:
    """`{"controller.horizon": 15}` or `["controller.horizon=15"]` as `section.key=value` strings.

    A dict's values are written as TOML (strings quoted, lists as arrays, booleans lower case)."""
    if overrides is None:
        return []
    if isinstance(overrides, str):
        return [overrides]
    if isinstance(overrides, Mapping):
        items = []
        for key, value in overrides.items():
            if not isinstance(key, str):
                raise ConfigError(f"{where}: keys are 'section.key' strings, got {key!r}")
            items.append(f"{key}={_toml_value(value, f'{where} {key}')}")
        return items
    items = list(overrides)
    for item in items:
        if not isinstance(item, str):
            raise ConfigError(f"{where}: expected 'section.key=value' strings or a dict, got {item!r}")
    return items


def _toml_value(value: Any, where: str) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, str)):
        return json.dumps(value)   # a JSON number or string is a TOML one too
    if isinstance(value, Path):
        return json.dumps(str(value))
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v, where) for v in value) + "]"
    if value is None:
        return '""'   # an optional key's "not set"
    raise ConfigError(f"{where}: cannot write {type(value).__name__} {value!r} as a config value")


def load_config(path: PathLike | None = None, set: Overrides = None) -> "BenchConfig":
    """The bench config at `path` (default: the packaged reference bench, type1_dc.toml).

    `set`: overrides, as a dict `{"controller.horizon": 15}` or a list of `"section.key=value"`
    strings (`hilbench run --set`). Raises ConfigError naming the file or the `--set` item."""
    from hilbench.config import load_config as _load

    overrides = override_strings(set)
    config = _load(path, overrides)
    _LOADED_WITH[config] = tuple(overrides)
    return config


def overrides_of(config: "BenchConfig") -> tuple[str, ...]:
    """The overrides `config` was loaded with (empty if it was built another way)."""
    try:
        return _LOADED_WITH.get(config, ())
    except TypeError:   # pragma: no cover - an unhashable value in a hand-built config
        return ()


def _config(config: ConfigLike, set: Overrides = None) -> "BenchConfig":
    from hilbench.config.schema import BenchConfig

    if isinstance(config, BenchConfig):
        if not set:
            return config
        # Overrides on a loaded config: the same file with its overrides and then these.
        return load_config(config.source, [*overrides_of(config), *override_strings(set)])
    if config is not None and not isinstance(config, (str, Path)):
        raise ConfigError(f"config: expected a path, a loaded config or None, got {type(config).__name__}")
    return load_config(config, set)


@dataclass(frozen=True)
class DesignSummary:
    """What a run's controller was designed with: horizon N, period T [s], weights Qy, Ru, hash."""

    N: int
    T: float
    Qy: tuple[tuple[float, ...], ...]
    Ru: tuple[tuple[float, ...], ...]
    hash: str
    full: "Design" = field(repr=False, compare=False)   # every matrix (hilbench/control/design.py)

    @classmethod
    def of(cls, design: "Design") -> "DesignSummary":
        def rows(m: Any) -> tuple[tuple[float, ...], ...]:
            import numpy as np

            return tuple(tuple(float(x) for x in row) for row in np.atleast_2d(m))

        return cls(N=int(design.N), T=float(design.T), Qy=rows(design.Qy), Ru=rows(design.Ru),
                   hash=design.design_hash, full=design)

    def header(self) -> str:
        """One line for a run's header: the user sees their change took effect."""
        return f"design {self.hash}: N = {self.N}, T = {self.T * 1e3:g} ms, Qy = {_short(self.Qy)}, Ru = {_short(self.Ru)}"


def _short(m: tuple[tuple[float, ...], ...]) -> str:
    """A weight matrix as its diagonal when it is diagonal, else its rows."""
    n = len(m)
    if all(len(r) == n for r in m) and all(m[i][j] == 0 for i in range(n) for j in range(n) if i != j):
        return "diag(" + ", ".join(f"{m[i][i]:g}" for i in range(n)) + ")"
    return "[" + "; ".join(" ".join(f"{x:g}" for x in r) for r in m) + "]"


def design(config: ConfigLike = None) -> "Design":
    """The observer and MPC designed from `config` (a path, a loaded config or None: the default)."""
    from hilbench.control.design import design_from_config

    return design_from_config(_config(config))


@dataclass(frozen=True)
class CheckResult:
    """One acceptance check of the verdict: its measured value against its limit.

    Unpacks as `value, limit, passed = result.checks["theta_bounded"]`."""

    value: float
    limit: float
    passed: bool
    description: str = ""
    judged: bool = True   # False: the run was too short to tell (then passed is True)

    def __iter__(self) -> Iterator[Any]:
        return iter((self.value, self.limit, self.passed))


class Stream(Mapping[str, "np.ndarray"]):
    """One recorded stream (plant or MCU): column name -> numpy array, one entry per sample."""

    def __init__(self, columns: Mapping[str, "np.ndarray"]) -> None:
        self._columns = dict(columns)

    def __getitem__(self, name: str) -> "np.ndarray":
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"{name!r}: no such column; columns: {', '.join(self._columns)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    def to_pandas(self) -> "pandas.DataFrame":
        """The stream as a DataFrame (needs pandas), one column per signal."""
        try:
            import pandas
        except ImportError:
            raise ImportError("to_pandas() needs pandas (pip install pandas)") from None
        return pandas.DataFrame(self._columns)


class Signals(Stream):
    """The run's signals by column name: the plant's (t, theta, v, u_volts, ...) as they are,
    the MCU's as "mcu.<name>" (mcu.t, mcu.compute_s, ...); `.plant` and `.mcu` give each stream."""

    def __init__(self, plant: Mapping[str, "np.ndarray"], mcu: Mapping[str, "np.ndarray"]) -> None:
        self.plant = Stream(plant)
        self.mcu = Stream(mcu)
        super().__init__({**plant, **{f"mcu.{k}": v for k, v in mcu.items()}})

    def to_pandas(self) -> "pandas.DataFrame":
        """The plant stream as a DataFrame (the MCU's: `signals.mcu.to_pandas()`)."""
        return self.plant.to_pandas()


@dataclass(frozen=True)
class Result:
    """A run's (or a replayed recording's) outcome. `bool(result)` is `result.passed`; its repr
    names the failed checks (so `assert result` reads well in pytest), str() is the checks table."""

    passed: bool
    checks: dict[str, CheckResult]
    metrics: dict[str, float]
    signals: Signals = field(repr=False)
    design: DesignSummary | None
    recording: Path | None
    status: "RunStatus"
    reason: str
    provenance: dict[str, Any] = field(default_factory=dict, repr=False)
    verdict: "Verdict | None" = field(default=None, repr=False, compare=False)

    def __bool__(self) -> bool:
        return self.passed

    def table(self) -> str:
        """The checks as the CLI prints them: one line per check, PASS/FAIL/SKIP, value and limit."""
        head = "PASS" if self.passed else "FAIL"
        if self.status != RunStatus.COMPLETED:
            head += f" (run {self.status}: {self.reason})"
        lines = [f"verdict: {head}"]
        for name, c in self.checks.items():
            mark = "SKIP" if not c.judged else "PASS" if c.passed else "FAIL"
            lines.append(f"  [{mark}] {name:<22} {c.value:>12.6g}  (limit {c.limit:g})  {c.description}")
        if self.recording is not None:
            lines.append(f"  recording: {self.recording}")
        return "\n".join(lines)

    def __repr__(self) -> str:
        """One line, failing checks first: pytest shows it for a failed `assert result`."""
        if self.passed:
            return f"<hilbench.Result PASS, {len(self.checks)} checks>"
        failed = [f"{name} {c.value:.4g} (limit {c.limit:g})" for name, c in self.checks.items() if not c.passed]
        run = "" if self.status == RunStatus.COMPLETED else f"run {self.status}: {self.reason}; "
        return f"<hilbench.Result FAIL: {run}{'; '.join(failed) or 'no failed check'}>"

    def __str__(self) -> str:
        return self.table()

    def assert_passed(self) -> "Result":
        """Raise AssertionError with the checks table unless the verdict passed; returns self."""
        __tracebackhide__ = True   # pytest shows the test's line, not this one
        if not self.passed:
            raise AssertionError("hilbench verdict failed\n" + self.table())
        return self

    def to_dict(self) -> dict[str, Any]:
        """The verdict JSON `hilbench run --json` writes (verdict, checks, metrics, provenance)."""
        data = dict(self.verdict.to_dict()) if self.verdict is not None else {}
        data["provenance"] = self.provenance
        return data


def _checks(verdict: "Verdict") -> dict[str, CheckResult]:
    return {c.name: CheckResult(float(c.value), float(c.limit), bool(c.passed), c.description, c.judged)
            for c in verdict.checks}


def file_sha256(path: PathLike) -> str | None:
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError:
        return None


def provenance(plan: "RunPlan", started_unix_s: float) -> dict[str, Any]:
    """What the verdict JSON says of a run's origin: config, overrides, design, target, ELF, seed."""
    from hilbench.core.version import __version__

    summary = DesignSummary.of(plan.design)
    return {
        "hilbench_version": __version__,
        "config_path": plan.config.source,
        "config_sha256": file_sha256(plan.config.source),
        "overrides": list(plan.overrides),
        "design_hash": summary.hash,
        "N": summary.N,
        "T": summary.T,
        "Qy": [list(r) for r in summary.Qy],
        "Ru": [list(r) for r in summary.Ru],
        "controller": plan.controller if plan.rig is None else "board",
        "target": plan.target if plan.rig is None else "rig",
        "rig": plan.rig.name if plan.rig is not None else None,
        "elf_sha256": plan.firmware.sha256 if plan.firmware is not None else None,
        "elf_image_sha256": plan.firmware.image_sha256 if plan.firmware is not None else None,
        "seed": plan.config.plant.seed,
        "duration_s": plan.duration_s,
        "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(started_unix_s)),
    }


def port_strings(ports: Mapping[str, str] | Sequence[str] | str | None) -> list[str] | None:
    """`{"shim": "/dev/ttyACM0"}`, `["shim=/dev/ttyACM0"]` or `"/dev/ttyACM0"` as `--port` values."""
    if ports is None:
        return None
    if isinstance(ports, str):
        return [ports]
    if isinstance(ports, Mapping):
        return [f"{name}={url}" for name, url in ports.items()]
    return list(ports)


def plan_run(config: ConfigLike = None, *, set: Overrides = None, controller: str | None = None,
             target: str | None = None, elf: PathLike | None = None, rig: PathLike | None = None,
             ports: Mapping[str, str] | Sequence[str] | str | None = None,
             duration: float | None = None, console_port: str | None = None, loop: "LoopKind | None" = None,
             schedule: "ScheduleLike" = None, pace: float | None = None, panel: bool = False) -> "RunPlan":
    """The run plan (hilbench/front/plan.py), every check made before anything runs; every problem is a
    ConfigError (exit 2 in the CLI).

    `elf` sets `<target>.elf` (a target that runs a prebuilt ELF has that config key)."""
    from hilbench.config import check_duration
    from hilbench.front.plan import make_plan
    from hilbench.scenario.schedule import as_schedule
    from hilbench.devices.targets import DEFAULT_TARGET

    overrides = override_strings(set)
    if elf is not None:
        if target is None or rig is not None:
            raise ConfigError("elf: only with a target that runs an ELF (target=...)")
        overrides.append(f"{target}.elf={json.dumps(str(Path(elf).resolve()))}")
    loaded = _config(config, overrides)
    all_overrides = overrides_of(loaded)
    if duration is not None:
        check_duration(loaded, duration, "--duration")
    rig_config = None
    target_name = target or DEFAULT_TARGET
    if rig is not None:
        if target is not None or controller is not None:
            raise ConfigError("--rig: the board runs its own firmware in real time; leave out --target and --controller")
        from hilbench.devices.rig import load_rig

        rig_config = load_rig(rig, port=port_strings(ports), console_port=console_port)
    elif ports:
        raise ConfigError("--port: only with --rig (the emulated MCU has no port)")
    elif console_port is not None:
        raise ConfigError("--console-port: only with --rig (the emulated MCU's console is in the emulator)")
    return make_plan(loaded, controller=controller, target=target_name, rig=rig_config, duration_s=duration,
                     loop=loop, schedule=as_schedule(schedule), pace=pace, panel=panel,
                     overrides=tuple(all_overrides))


def result_of(plan: RunPlan, run: "RunResult", recording: Path | None, started_unix_s: float) -> Result:
    """The public Result of a finished run_scenario."""
    verdict = run.verdict
    origin = provenance(plan, started_unix_s)
    if verdict.firmware is not None:   # the image the transport ran (the plan's, on every built-in target)
        origin["elf_sha256"] = verdict.firmware.sha256
        origin["elf_image_sha256"] = verdict.firmware.image_sha256
    signals = Signals(run.memory.columns("plant"), run.memory.columns("mcu"))
    return Result(passed=verdict.passed, checks=_checks(verdict), metrics=dict(verdict.metrics), signals=signals,
                  design=DesignSummary.of(run.design), recording=recording, status=verdict.status,
                  reason=verdict.reason, provenance=origin, verdict=verdict)


def run(config: ConfigLike = None, *, set: Overrides = None, controller: str | None = None,
        target: str | None = None, elf: PathLike | None = None, rig: PathLike | None = None,
        ports: Mapping[str, str] | Sequence[str] | str | None = None, duration: float | None = None,
        record: bool | PathLike | None = None, schedule: "ScheduleLike" = None,
        pace: float | None = None, console_port: str | None = None) -> Result:
    """Run the scenario and judge it, as `hilbench run` does.

    config: a bench TOML path, a config from `load_config`, or None (the packaged default).
    set: overrides, `{"controller.horizon": 15}` or `["controller.horizon=15"]`.
    controller: "c" (the C firmware, default) or "python" (its oracle).
    target: where the firmware runs in lockstep ("emulated" default, "qemu", or any registered
    target); elf: a prebuilt ELF for a target that runs one.
    rig, ports: a real-time rig TOML and its ports (`{"shim": "/dev/ttyACM0"}`) instead of a target;
    console_port: the board's own console port (the rig's [console] port, e.g. "/dev/ttyACM1").
    duration: simulated seconds (default scenario.duration).
    record: None/False no recording, True a new file under runs/ ($HILBENCH_RUNS_DIR), or a path.
    schedule: timed changes during the run (`hilbench run --schedule`): a schedule file's path, a
    list of its lines (`["at 12 s set controller.Ru = 0.05", "at 15 s push 0.2 N s"]`) or a Schedule.
    pace: run at this multiple of wall-clock time (`--pace`; None: as fast as possible).

    Raises ConfigError for anything wrong before the run starts, RunFault if the run could not
    be carried out; a failed verdict is a Result with passed False. A Ctrl-C (or SIGTERM, where
    the caller turns it into KeyboardInterrupt) during the run stops it as `hilbench run` does
    (MPC stop, the recording closed as aborted) and is then raised again as KeyboardInterrupt:
    the program or the pytest session that called `run` stops too, instead of going on.
    """
    from hilbench.front.assemble import run_plan

    plan = plan_run(config, set=set, controller=controller, target=target, elf=elf, rig=rig, ports=ports,
                    duration=duration, console_port=console_port, schedule=schedule, pace=pace)
    recorders: list[Recorder] = []
    recording: Path | None = None
    if record:
        from hilbench.core.outputs import check_writable
        from hilbench.record.rerun_recorder import RerunRecorder, default_log_path

        recording = default_log_path(plan.config.name) if record is True else Path(record)
        check_writable(recording, "recording", create_parents=True)
        recorders.append(RerunRecorder(recording))
    started = time.time()
    try:
        done = run_plan(plan, recorders=recorders)
    except (ConfigError, DesignError, OutputError, RecordingError):
        raise   # bad input or an output that cannot be written: exit 2 in the CLI, as they are
    except HilbenchError as exc:
        raise RunFault(str(exc)) from exc
    if done.outcome.signum is not None:
        from hilbench.record.interrupts import Interrupted

        raise Interrupted(done.outcome.signum)   # the run is closed and its recording safe: now stop the caller
    return result_of(plan, done, recording, started)


def replay(path: PathLike) -> Result:
    """A recording read back and its verdict re-evaluated from the recorded signals
    (`hilbench replay LOG`); `Result.recording` is its path, `.provenance` what it recorded."""

    from hilbench.control.design import design_from_config
    from hilbench.record import rejudge
    from hilbench.record import replay as _replay

    recording = _replay.read_recording(path)
    if recording.config is None:
        raise ConfigError(f"{path}: cannot re-evaluate the verdict ({recording.config_error})")
    verdict = rejudge.reevaluate(recording)
    empty: dict[str, np.ndarray] = {}
    summary = DesignSummary.of(design_from_config(recording.config))
    return Result(passed=verdict.passed, checks=_checks(verdict), metrics=dict(verdict.metrics),
                  signals=Signals(recording.streams.get("plant", empty), recording.streams.get("mcu", empty)),
                  design=summary, recording=recording.path, status=recording.status,
                  reason=verdict.reason, provenance=dict(recording.info), verdict=verdict)


def grade(elfs: PathLike | Sequence[PathLike], battery: PathLike | None = None, *, out: PathLike | None = None,
          engine: str = "local", workers: int | None = None, scheduler: str | None = None,
          progress: bool = False) -> Any:
    """`hilbench grade`: every ELF (a folder of them, or files) against every scenario of the
    battery (default: the packaged lab6_part3.toml) on the emulated STM32F446, into `out`
    (default grades/<battery name>). Returns a GradeResult: `.rows` (the rows of runs.parquet,
    one per student x scenario), `.students` (each ELF's sha256s, flash and RAM used),
    `.passed(student)`, `.report_path`. engine "local" (`workers` processes, default one per
    core) or "dask" (`scheduler` tcp://HOST:PORT)."""
    from hilbench.front.grade.run import grade as _grade
    from hilbench.front.sweep.engines import DaskEngine, LocalEngine

    if engine == "dask":
        if workers is not None:
            raise ConfigError("workers: the Dask scheduler's workers run the jobs")
        chosen: Any = DaskEngine(scheduler or "")
    elif engine == "local":
        if scheduler:
            raise ConfigError("scheduler: only with engine=\"dask\"")
        if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
            raise ConfigError(f"workers {workers!r}: expected an integer >= 1")
        chosen = None if workers is None else LocalEngine(workers, log_dir=Path(out) / "workers" if out else None)
    else:
        raise ConfigError(f"engine {engine!r}: expected \"local\" or \"dask\"")
    return _grade(elfs if isinstance(elfs, (str, Path)) else list(elfs), battery, out, chosen, progress=progress)


__all__ = ["CheckResult", "DesignSummary", "Result", "RunFault", "Signals", "Stream", "design", "grade",
           "load_config", "replay", "run"]
