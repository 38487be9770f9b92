"""The pytest plugin (entry point `pytest11: hilbench`): a lab's own tests of its controller.

    def test_lab_scenario(hil):
        hil.run().assert_passed()

    @pytest.mark.hil(set={"controller.horizon": 15})
    def test_longer_horizon(hil):
        assert hil.run(duration=5)

The same test file runs on the software MCU (default), on another target (`--hil-target c |
python | qemu | f446`, or any registered target) or against the attached board
(`--hil-rig FILE --hil-port NAME=URL`), labgrid's pattern: the command line says where, the
test says what. `--hil-config FILE` replaces the packaged bench config, `--hil-record DIR`
keeps each test's recording (a failure report names it). Metrics go to `record_property`, so
`--junitxml` carries them.

This module imports only pytest and the standard library: hilbench's numpy/scipy/rerun
modules load when a test first asks for a hil fixture, so the plugin costs nothing elsewhere.
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Iterator

import pytest

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.front.api import Result
    from hilbench.config.schema import BenchConfig

CONTROLLER_NAMES = ("c", "python")   # --hil-target c|python: that controller on the emulated MCU
RECORDINGS_KEY = pytest.StashKey[list[Path]]()


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("hilbench", "hilbench: run the lab's tests on the software MCU or on the board")
    group.addoption("--hil-config", metavar="FILE", default=None,
                    help="bench TOML for the hil_config fixture (default: hilbench's packaged type1_dc.toml)")
    group.addoption("--hil-target", metavar="NAME", default=None,
                    help="where hil.run() runs the firmware: c (the C firmware on the emulated MCU, default), "
                    "python (its oracle), qemu, f446, or any registered `hilbench run --target`")
    group.addoption("--hil-rig", metavar="FILE", default=None,
                    help="run against the board on this rig (configs/rigs/*.toml) in real time instead")
    group.addoption("--hil-port", metavar="NAME=URL", action="append", default=[],
                    help="the rig transport's port (NAME=URL, or URL for a rig of one transport; repeatable)")
    group.addoption("--hil-elf", metavar="ELF", default=None,
                    help="with --hil-target f446: the STM32F446 ELF hil.run() runs (sets f446.elf), and the ELF "
                    "--hil-battery grades")
    group.addoption("--hil-battery", metavar="FILE", default=None,
                    help="run a grader's battery (a `hilbench grade --battery` file, or `default` for the packaged "
                    "one) against --hil-elf: one test per scenario, its checks as the grader counts them")
    group.addoption("--hil-record", metavar="DIR", default=None,
                    help="keep each test's rerun recording in DIR (a failure report shows its path)")
    parser.addini("hil_config", "bench TOML for hil_config, relative to the ini file (--hil-config wins)",
                  type="paths", default=[])


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "hil(set=None, config=None): hilbench overrides ({'controller.horizon': 15} "
                            "or ['section.key=value']) and bench config for this test's hil_config and hil.run()")
    # The metrics are testcase properties: pytest writes them with any junit_family, but warns
    # under its default xunit2 (whose schema has no per-testcase properties). They are wanted.
    config.addinivalue_line("filterwarnings", "ignore:record_property is incompatible with junit_family")
    if config.getoption("--hil-rig") and config.getoption("--hil-target"):
        raise pytest.UsageError("--hil-rig: the board runs its own firmware; leave out --hil-target")
    if config.getoption("--hil-port") and not config.getoption("--hil-rig"):
        raise pytest.UsageError("--hil-port: only with --hil-rig")
    elf = config.getoption("--hil-elf")
    if elf is not None:
        if config.getoption("--hil-target") != "f446":
            raise pytest.UsageError("--hil-elf: only with --hil-target f446 (the emulated STM32F446 runs the ELF)")
        if not Path(elf).is_file():
            raise pytest.UsageError(f"--hil-elf {elf}: no such file")
    if config.getoption("--hil-battery") and elf is None:
        raise pytest.UsageError("--hil-battery: name the ELF it grades with --hil-target f446 --hil-elf ELF")
    record_dir = config.getoption("--hil-record")
    if record_dir:
        _check_record_dir(Path(record_dir))
    target = config.getoption("--hil-target")
    if target is not None and target not in CONTROLLER_NAMES:
        from hilbench.devices.targets import TARGETS   # the registry only: no numpy

        if target not in TARGETS:
            known = ", ".join([*CONTROLLER_NAMES, *TARGETS])
            raise pytest.UsageError(f"--hil-target {target!r}: unknown; known: {known}")


def _check_record_dir(folder: Path) -> None:
    """--hil-record DIR: a folder recordings can be written into (created now), else a usage error."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        if not folder.is_dir():
            raise NotADirectoryError(20, "not a folder")
        probe = folder / f".hilbench-probe-{os.getpid()}"
        probe.touch()
        probe.unlink()
    except OSError as exc:
        raise pytest.UsageError(f"--hil-record {folder}: cannot write recordings there "
                                f"({exc.strerror or exc}); give a folder you can write") from None


def _marker(request: pytest.FixtureRequest) -> tuple[Any, Any]:
    """The closest hil marker's (set, config)."""
    marker = request.node.get_closest_marker("hil")
    if marker is None:
        return None, None
    if marker.args:
        raise pytest.UsageError(f"{request.node.nodeid}: @pytest.mark.hil takes keywords only (set=..., config=...)")
    unknown = set(marker.kwargs) - {"set", "config"}
    if unknown:
        raise pytest.UsageError(f"{request.node.nodeid}: @pytest.mark.hil: unknown keyword {sorted(unknown)[0]!r}; "
                                f"known: set, config")
    return marker.kwargs.get("set"), marker.kwargs.get("config")


@pytest.fixture
def hil_config(request: pytest.FixtureRequest) -> "BenchConfig":
    """The bench config of this test: the marker's config, else --hil-config, else the ini's
    hil_config, else the packaged default; then the hil marker's overrides."""
    from hilbench.front.api import load_config

    marker_set, marker_config = _marker(request)
    path = marker_config if marker_config is not None else request.config.getoption("--hil-config")
    if path is None and request.config.getini("hil_config"):
        path = request.config.getini("hil_config")[0]
    return load_config(path, marker_set)


class Hil:
    """The `hil` fixture: `hil.run(**keywords of hilbench.run)` on the command line's target or rig."""

    def __init__(self, request: pytest.FixtureRequest, config: "BenchConfig",
                 record_property: Callable[[str, object], None]) -> None:
        self._request = request
        self.config = config
        self._record_property = record_property
        self._runs = 0
        opts = request.config
        target = opts.getoption("--hil-target")
        self.controller = target if target in CONTROLLER_NAMES else None
        self.target = target if target not in CONTROLLER_NAMES else None
        self.elf = opts.getoption("--hil-elf")
        self.rig = opts.getoption("--hil-rig")
        self.ports = list(opts.getoption("--hil-port")) or None
        record_dir = opts.getoption("--hil-record")
        self.record_dir = Path(record_dir) if record_dir else None

    def _recording_path(self) -> Path | None:
        if self.record_dir is None:
            return None
        name = re.sub(r"[^A-Za-z0-9_.-]+", "_", self._request.node.nodeid).strip("_")
        path = self.record_dir / (f"{name}.rrd" if self._runs == 1 else f"{name}-{self._runs}.rrd")
        path.parent.mkdir(parents=True, exist_ok=True)
        path.unlink(missing_ok=True)   # this test's recording of an earlier session
        return path

    def run(self, config: Any = None, *, set: Any = None, **keywords: Any) -> "Result":
        """hilbench.run with this test's config (hil_config) and the command line's target or rig;
        a keyword given here wins over the command line. Records the metrics as properties."""
        from hilbench.front.api import run

        if self.rig is not None:
            keywords.setdefault("rig", self.rig)
            keywords.setdefault("ports", self.ports)
        else:
            if self.target is not None:
                keywords.setdefault("target", self.target)
            if self.controller is not None:
                keywords.setdefault("controller", self.controller)
            if self.elf is not None and keywords.get("target") == "f446":
                keywords.setdefault("elf", self.elf)
        self._runs += 1
        if "record" not in keywords:
            keywords["record"] = self._recording_path()
        recordings = self._request.node.stash.setdefault(RECORDINGS_KEY, [])
        if keywords["record"] and keywords["record"] is not True:
            recordings.append(Path(keywords["record"]))   # named even if the run raises
        result = run(self.config if config is None else config, set=set, **keywords)
        if result.recording is not None and result.recording not in recordings:
            recordings.append(result.recording)
        self._properties(result)
        return result

    def _properties(self, result: "Result") -> None:
        prefix = "hil_" if self._runs <= 1 else f"hil{self._runs}_"
        self._record_property(f"{prefix}verdict", "pass" if result.passed else "fail")
        self._record_property(f"{prefix}status", str(result.status))
        for key in ("controller", "target", "rig"):
            if result.provenance.get(key):
                self._record_property(f"{prefix}{key}", result.provenance[key])
        if result.design is not None:
            self._record_property(f"{prefix}design_hash", result.design.hash)
            self._record_property(f"{prefix}N", result.design.N)
        for name, check in result.checks.items():
            self._record_property(f"{prefix}check_{name}",
                                  f"{'PASS' if check.passed else 'FAIL'} {check.value:g} (limit {check.limit:g})")
        for name, value in result.metrics.items():
            self._record_property(f"{prefix}{name}", value)


@pytest.fixture
def hil(request: pytest.FixtureRequest, hil_config: "BenchConfig",
        record_property: Callable[[str, object], None]) -> Hil:
    """A factory of runs: `hil.run(...)` takes hilbench.run's keywords and returns its Result."""
    return Hil(request, hil_config, record_property)


class BatteryScenario(pytest.Item):
    """One scenario of a grader's battery against --hil-elf: the grade runner's row, as `hilbench
    grade` makes it (the same checks counted, the same budget); fails with its one-line reason."""

    def __init__(self, *, context: Any, job: Any, battery: str, scenario: str, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.context, self.job, self.battery, self.scenario = context, job, battery, scenario
        self.row: dict[str, Any] = {}

    def runtest(self) -> None:
        from hilbench.front.grade.runner import run_grade_job

        self.row = run_grade_job(self.context, self.job.run_id, self.job.values)
        for key in ("outcome", "status", "grade_reason", "metric.compute_s_max", "compute_margin"):
            if key in self.row:
                self.user_properties.append((f"hil_{key.replace('metric.', '')}", self.row[key]))
        if self.row.get("outcome") != "pass":
            raise BatteryScenarioFailed(self.row)

    def repr_failure(self, excinfo: Any, style: Any = None) -> str:
        if isinstance(excinfo.value, BatteryScenarioFailed):
            row = excinfo.value.row
            return (f"scenario {self.scenario} of {self.battery}: {row.get('outcome')}: "
                    f"{row.get('grade_reason') or row.get('error')}")
        return str(super().repr_failure(excinfo))

    def reportinfo(self) -> tuple[str, int, str]:
        return self.battery, 0, f"battery scenario {self.scenario}"


class BatteryScenarioFailed(Exception):
    def __init__(self, row: dict[str, Any]) -> None:
        super().__init__(row.get("grade_reason") or row.get("error"))
        self.row = row


def pytest_collection_modifyitems(session: pytest.Session, config: pytest.Config, items: list[pytest.Item]) -> None:
    """--hil-battery: a test per scenario of the battery, run against --hil-elf."""
    battery_path = config.getoption("--hil-battery")
    if not battery_path:
        return
    from hilbench.core.errors import ConfigError
    from hilbench.front.grade.battery import load_battery
    from hilbench.front.grade.run import context_for_one
    from hilbench.front.grade.students import describe

    try:
        battery = load_battery(None if battery_path == "default" else battery_path)
    except ConfigError as exc:
        raise pytest.UsageError(f"--hil-battery: {exc}") from None
    elf = Path(config.getoption("--hil-elf"))
    context, jobs = context_for_one(battery, describe(elf.stem, elf))
    for job in jobs:
        scenario = dict(job.values)["scenario"]
        items.append(BatteryScenario.from_parent(session, name=f"battery[{scenario}]", context=context, job=job,
                                                 battery=battery.source, scenario=scenario))


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Iterator[None]:
    outcome = yield
    report = outcome.get_result()
    recordings = item.stash.get(RECORDINGS_KEY, None)
    if report.failed and recordings:
        report.sections.append(("hilbench recording", "\n".join(
            f"{path} (check it with `hilbench replay {path}`)" for path in recordings)))
