"""Grade layer: a battery file (TOML) read into the scenarios every student's ELF runs.

    name = "lab6-part3"
    config = "../type1_dc.toml"   # the bench, relative to this file (default: the packaged one)
    set = []                      # --set overrides of every scenario
    checks = ["controller_ran", "theta_bounded"]   # the checks that count (default: every check)
    figure = "lab"                # the scenario whose hand-in figure the report shows (default: the first)

    [budget]                      # what one run of an untrusted ELF may take
    wall_s = 300
    memory_mb = 2048
    console_lines = 20000
    warnings = 200

    [[scenario]]
    name = "push"
    description = "a 0.2 N s push at 5 s"
    set = ["scenario.duration=10"]
    schedule = ["at 5 s push 0.2 N s"]   # or a schedule file, relative to this file

Every error names the battery file and the key (exit 2 before anything runs).
"""

from __future__ import annotations

import copy
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hilbench.config.load import apply_override, default_config_path, parse_config, read_toml
from hilbench.core.errors import ConfigError
from hilbench.core.inputs import read_input_text

BATTERY_KEYS = ("name", "config", "set", "checks", "figure", "budget", "scenario")
SCENARIO_KEYS = ("name", "description", "set", "schedule")
MAX_SCENARIOS = 100
MAX_NAME_CHARS = 60
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
DEFAULT_BATTERY = Path(__file__).resolve().parent / "lab6_part3.toml"
# The verdict's checks (scenario/verdict.py evaluate), in its order; tests/front/test_grade.py holds
# this list to a run's verdict.
CHECK_NAMES = ("controller_ran", "theta_bounded", "theta_settled", "v_tracking", "u_within_bounds",
               "compute_in_period", "qp_converged", "rt_overruns", "missed_ticks", "missed_replies")


@dataclass(frozen=True)
class Budget:
    """What one run of a student's ELF may take before it is that student's error row."""

    wall_s: float = 300.0         # wall-clock seconds of one run (the loop's watchdog, and an alarm in a local worker)
    memory_mb: float = 2048.0     # resident memory of the run's process [MiB] (a local worker's RLIMIT_AS: 4 x this)
    console_lines: int = 20_000   # lines on the ELF's console in one run
    warnings: int = 200           # rule-check warnings (RM0390, the datasheet) in one run

    def to_dict(self) -> dict[str, float]:
        return {"wall_s": self.wall_s, "memory_mb": self.memory_mb, "console_lines": self.console_lines,
                "warnings": self.warnings}


BUDGET_LIMITS = {"wall_s": (1.0, 86_400.0), "memory_mb": (256.0, 1_048_576.0), "console_lines": (1, 10_000_000),
                 "warnings": (0, 10_000_000)}


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    set: tuple[str, ...]          # --set overrides on the battery's
    schedule_text: str            # timed changes (`hilbench run --schedule`), "" none
    schedule_source: str

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "description": self.description, "set": list(self.set),
                "schedule_text": self.schedule_text, "schedule_source": self.schedule_source}


@dataclass(frozen=True)
class Battery:
    name: str
    source: str
    config_text: str
    config_source: str
    fixed: tuple[str, ...]
    scenarios: tuple[Scenario, ...]
    checks: tuple[str, ...] | None   # the checks that count; None: every check of the verdict
    figure: str                       # the scenario whose hand-in figure the report shows
    budget: Budget

    def scenario(self, name: str) -> Scenario:
        for scenario in self.scenarios:
            if scenario.name == name:
                return scenario
        raise KeyError(name)


def _plain_name(where: str, key: str, value: Any) -> str:
    if not isinstance(value, str) or len(value) > MAX_NAME_CHARS or not _NAME.match(value):
        raise ConfigError(f"{where}: {key}: expected a plain name of at most {MAX_NAME_CHARS} letters, digits, "
                          f"'_', '-' or '.' (it names files of the report), got {value!r}")
    return value


def _strings(where: str, key: str, value: Any) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(item, str) for item in value):
        raise ConfigError(f"{where}: {key}: expected a list of strings, got {value!r}")
    return tuple(value)


def _schedule(where: str, base: Path, value: Any) -> tuple[str, str]:
    if value is None:
        return "", ""
    if isinstance(value, list):
        return "\n".join(_strings(where, "schedule", value)) + "\n", f"{where}: schedule"
    if isinstance(value, str):
        path = Path(value) if Path(value).is_absolute() else base / value
        return read_input_text(path, "schedule file", name=f"{where}: schedule: {value!r}"), str(path)
    raise ConfigError(f"{where}: schedule: expected a schedule file's path or a list of lines, got {value!r}")


def _budget(where: str, value: Any) -> Budget:
    if not isinstance(value, dict):
        raise ConfigError(f"{where}: budget: expected a table")
    unknown = sorted(set(value) - set(BUDGET_LIMITS))
    if unknown:
        raise ConfigError(f"{where}: budget.{unknown[0]}: unknown key; known keys: {', '.join(BUDGET_LIMITS)}")
    out: dict[str, Any] = {}
    for key, raw in value.items():
        lo, hi = BUDGET_LIMITS[key]
        whole = isinstance(lo, int)
        if isinstance(raw, bool) or not isinstance(raw, int if whole else (int, float)) or not lo <= raw <= hi:
            raise ConfigError(f"{where}: budget.{key}: expected {'an integer' if whole else 'a number'} in "
                              f"{lo:g}..{hi:g}, got {raw!r}")
        out[key] = raw if whole else float(raw)
    return Budget(**out)


def load_battery(path: str | Path | None = None) -> Battery:
    """Read and check a battery file (default: the packaged lab6_part3.toml): every scenario's
    config and schedule are checked before any run (ConfigError: exit 2)."""
    from hilbench.scenario.schedule import check_schedule, parse_schedule
    path = Path(path) if path is not None else DEFAULT_BATTERY
    where = str(path)
    raw = read_toml(read_input_text(path, "battery file"), where)
    unknown = sorted(set(raw) - set(BATTERY_KEYS))
    if unknown:
        raise ConfigError(f"{where}: {unknown[0]}: unknown key; known keys: {', '.join(BATTERY_KEYS)}")
    name = _plain_name(where, "name", raw.get("name", path.stem))
    config_path = default_config_path()
    if "config" in raw:
        if not isinstance(raw["config"], str):
            raise ConfigError(f"{where}: config: expected a bench TOML file's path, got {raw['config']!r}")
        config_path = Path(raw["config"]) if Path(raw["config"]).is_absolute() else path.parent / raw["config"]
    config_text = read_input_text(config_path, "bench config", name=f"{where}: config: {str(config_path)!r}")
    fixed = _strings(where, "set", raw.get("set", []))
    checks = None
    if "checks" in raw:
        checks = _strings(where, "checks", raw["checks"])
        for check in checks:
            if check not in CHECK_NAMES:
                raise ConfigError(f"{where}: checks: {check!r}: not a check of the verdict; known: "
                                  f"{', '.join(CHECK_NAMES)}")
        if not checks:
            raise ConfigError(f"{where}: checks: expected at least one check (leave the key out for all)")
    budget = _budget(where, raw.get("budget", {}))
    tables = raw.get("scenario")
    if not isinstance(tables, list) or not tables or not all(isinstance(t, dict) for t in tables):
        raise ConfigError(f"{where}: scenario: expected one or more [[scenario]] tables")
    if len(tables) > MAX_SCENARIOS:
        raise ConfigError(f"{where}: {len(tables)} scenarios; a battery has at most {MAX_SCENARIOS}")
    try:
        base = tomllib.loads(config_text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{config_path}: not valid TOML: {exc}") from exc
    for item in fixed:
        apply_override(base, item, where)
    scenarios: list[Scenario] = []
    for i, table in enumerate(tables):
        at = f"{where}: scenario {i + 1}"
        unknown = sorted(set(table) - set(SCENARIO_KEYS))
        if unknown:
            raise ConfigError(f"{at}: {unknown[0]}: unknown key; known keys: {', '.join(SCENARIO_KEYS)}")
        if "name" not in table:
            raise ConfigError(f"{at}: name: missing (each scenario names a column of the report)")
        sname = _plain_name(at, "name", table["name"])
        at = f"{where}: scenario {sname!r}"
        if any(s.name == sname for s in scenarios):
            raise ConfigError(f"{at}: a second scenario of that name")
        description = table.get("description", "")
        if not isinstance(description, str):
            raise ConfigError(f"{at}: description: expected a string")
        items = _strings(at, "set", table.get("set", []))
        schedule_text, schedule_source = _schedule(at, path.parent, table.get("schedule"))
        trial = copy.deepcopy(base)
        for item in items:
            apply_override(trial, item, at)
        config = parse_config(trial, at)
        if schedule_text:
            check_schedule(parse_schedule(schedule_text, schedule_source), config, "f446", None, realtime_rig=False)
        scenarios.append(Scenario(sname, description, items, schedule_text, schedule_source))
    figure = raw.get("figure", scenarios[0].name)
    if not isinstance(figure, str) or figure not in [s.name for s in scenarios]:
        raise ConfigError(f"{where}: figure: expected the name of one of the scenarios "
                          f"({', '.join(s.name for s in scenarios)}), got {figure!r}")
    return Battery(name=name, source=where, config_text=config_text, config_source=str(config_path), fixed=fixed,
                   scenarios=tuple(scenarios), checks=checks, figure=figure, budget=budget)
