"""Configuration layer: read a bench TOML file once, apply `--set` overrides, validate every key.

Errors name the file and the key and say what was expected; nothing downstream ever sees an
untyped dict.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from importlib import resources
from pathlib import Path
from typing import Any, Iterable

from hilbench.config.schema import PLANT_SIGNALS, SECTIONS, BenchConfig, Matrix, Steps, StrMap, ValueMap, field_kind
from hilbench.errors import ConfigError

DEFAULT_CONFIG_NAME = "type1_dc.toml"


def default_config_path() -> Path:
    """The reference-robot config that ships inside the package (same as configs/type1_dc.toml)."""
    return Path(str(resources.files("hilbench.config") / "defaults" / DEFAULT_CONFIG_NAME))


def load_config(path: str | Path | None = None, overrides: Iterable[str] = ()) -> BenchConfig:
    """Parse `path` (default: the packaged reference config) with `section.key=value` overrides."""
    path = Path(path) if path is not None else default_config_path()
    where = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{where}: no such config file") from None
    except OSError as exc:
        raise ConfigError(f"{where}: cannot read config file ({exc.strerror})") from exc
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{where}: not valid TOML: {exc}") from exc
    for item in overrides:
        apply_override(raw, item, where)
    return parse_config(raw, where, default_name=path.stem)


def apply_override(raw: dict[str, Any], item: str, where: str) -> None:
    """Apply one `section.key=value` override; the value is read as TOML, else as a string."""
    key, sep, value_text = item.partition("=")
    section, dot, name = key.strip().partition(".")
    if not sep or not dot or not section or not name:
        raise ConfigError(f"--set {item!r}: expected section.key=value, e.g. controller.horizon=15")
    if section not in SECTIONS:
        raise ConfigError(f"--set {item!r}: unknown section [{section}]; known: {', '.join(SECTIONS)}")
    try:
        value = tomllib.loads(f"v = {value_text.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = value_text.strip()
    table = raw.setdefault(section, {})
    if not isinstance(table, dict):
        raise ConfigError(f"{where}: [{section}] must be a table")
    *tables, leaf = name.strip().split(".")   # plant.parameters.mc=1.2 sets a key of a sub-table
    for sub in tables:
        table = table.setdefault(sub, {})
        if not isinstance(table, dict):
            raise ConfigError(f"--set {item!r}: {section}.{sub} is not a table")
    table[leaf] = value


def parse_config(raw: dict[str, Any], where: str, default_name: str = "bench") -> BenchConfig:
    """Validate a raw TOML dict into a BenchConfig; `where` names the source in errors."""
    unknown = sorted(set(raw) - set(SECTIONS) - {"name"})
    if unknown:
        raise ConfigError(f"{where}: unknown section or key {unknown[0]!r}; known sections: {', '.join(SECTIONS)}")
    name = raw.get("name", default_name)
    if not isinstance(name, str) or not name:
        raise ConfigError(f"{where}: name: expected a non-empty string")
    sections = {sec: _parse_section(cls, raw.get(sec, {}), where, sec) for sec, cls in SECTIONS.items()}
    config = BenchConfig(name=name, source=where, **sections)
    _check_cross_fields(config, where)
    return config


def _parse_section(cls: type, table: Any, where: str, section: str) -> Any:
    if not isinstance(table, dict):
        raise ConfigError(f"{where}: [{section}] must be a table, got {type(table).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(table) - set(fields))
    if unknown:
        raise ConfigError(f"{where}: {section}.{unknown[0]}: unknown key; known keys: {', '.join(fields)}")
    values = {}
    for key, value in table.items():
        f = fields[key]
        at = f"{where}: {section}.{key}"
        kind, optional = field_kind(f)
        parsed = None if optional and value in ("", "none", "None") else _convert(value, kind, at)
        check = f.metadata["check"]
        if parsed is not None and check is not None and not check(parsed):
            raise ConfigError(f"{at}: expected {f.metadata['expect']}, got {value!r}")
        values[key] = parsed
    return cls(**values)


def _convert(value: Any, kind: Any, at: str) -> Any:
    """The TOML value as the field's kind (schema.py: float, int, bool, str, Matrix, Steps, StrMap, ValueMap)."""
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{at}: expected a number, got {value!r}")
        if not math.isfinite(value):
            raise ConfigError(f"{at}: expected a finite number, got {value!r}")
        return float(value)
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{at}: expected an integer, got {value!r}")
        return value
    if kind is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{at}: expected true or false, got {value!r}")
        return value
    if kind is str:
        if not isinstance(value, str):
            raise ConfigError(f"{at}: expected a string, got {value!r}")
        return value
    if kind is Steps:
        steps = _matrix(value, at, allow_diagonal=False)
        if any(len(row) != 2 for row in steps) or not steps:
            raise ConfigError(f"{at}: expected a list of [t_s, value] pairs, got {value!r}")
        times = [row[0] for row in steps]
        if times != sorted(times) or times[0] < 0:
            raise ConfigError(f"{at}: step times must be >= 0 and increasing, got {times}")
        return steps
    if kind == Matrix:
        return _matrix(value, at)
    if kind == StrMap or kind == ValueMap:
        return _mapping(value, kind == StrMap, at)
    raise AssertionError(f"config kind {kind!r} has no parser")


def _mapping(value: Any, strings: bool, at: str) -> tuple[tuple[str, Any], ...]:
    """A TOML table of names to strings (strmap) or to numbers and booleans (valuemap), in file order."""
    if not isinstance(value, dict):
        raise ConfigError(f"{at}: expected a table of name = value, got {value!r}")
    pairs = []
    for name, item in value.items():
        if strings and (not isinstance(item, str) or not item):
            raise ConfigError(f"{at}.{name}: expected a variable name (a string), got {item!r}")
        if not strings and (not isinstance(item, (bool, int, float))
                                   or (isinstance(item, float) and not math.isfinite(item))):
            raise ConfigError(f"{at}.{name}: expected a finite number or true/false, got {item!r}")
        pairs.append((name, item))
    return tuple(pairs)


def _matrix(value: Any, at: str, allow_diagonal: bool = True) -> Matrix:
    """A number (1x1), a list of numbers (a diagonal) or a list of equal rows, all finite."""

    def number(x: Any) -> float:
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise ConfigError(f"{at}: expected finite numbers, got {x!r}")
        return float(x)

    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return ((number(value),),)
    if isinstance(value, list) and value and all(not isinstance(v, list) for v in value):
        if not allow_diagonal:
            raise ConfigError(f"{at}: expected a list of rows, got {value!r}")
        diag = [number(v) for v in value]
        return tuple(tuple(d if i == j else 0.0 for j in range(len(diag))) for i, d in enumerate(diag))
    if isinstance(value, list) and value and all(isinstance(v, list) for v in value):
        rows = tuple(tuple(number(x) for x in row) for row in value)
        if len({len(row) for row in rows}) != 1:
            raise ConfigError(f"{at}: rows of different lengths")
        return rows
    raise ConfigError(f"{at}: expected a number, a list (diagonal) or a list of rows, got {value!r}")


def _check_cross_fields(config: BenchConfig, where: str) -> None:
    c, s, p = config.controller, config.sensors, config.plant
    if c.u_min >= c.u_max:
        raise ConfigError(f"{where}: controller.u_min: expected u_min < u_max, got {c.u_min} >= {c.u_max}")
    if s.motor_volts_min >= s.motor_volts_max:
        raise ConfigError(f"{where}: sensors.motor_volts_min: expected < motor_volts_max")
    ratio = c.T / p.dt
    if abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1:
        raise ConfigError(f"{where}: controller.T: expected a whole multiple of plant.dt={p.dt}, got {c.T}")
    if _shape(c.Qy) != (1, 1) or _shape(c.Ru) != (1, 1):
        raise ConfigError(f"{where}: controller.Qy and controller.Ru: expected 1x1 (one input, one output)")
    if _shape(config.observer.Qo) != (5, 5):
        raise ConfigError(f"{where}: observer.Qo: expected 5x5 or a diagonal of 5, got {_shape(config.observer.Qo)}")
    if config.observer.Ro is not None and _shape(config.observer.Ro) != (2, 2):
        raise ConfigError(f"{where}: observer.Ro: expected 2x2 or a diagonal of 2")
    for signal, _ in p.map:
        if signal not in PLANT_SIGNALS:
            raise ConfigError(f"{where}: plant.map.{signal}: unknown bench signal; expected one of "
                              f"{', '.join(PLANT_SIGNALS)}")
    if p.kind == "fmu" and p.path is None:
        raise ConfigError(f"{where}: plant.path: expected the .fmu file (relative to the config file) for kind = \"fmu\"")
    _check_faults(config, where)
    if config.scenario.v_ref[0][0] != 0.0:
        raise ConfigError(f"{where}: scenario.v_ref: the first step must start at t = 0")


def _check_faults(config: BenchConfig, where: str) -> None:
    """The spread maps name [robot] keys; the plant faults need a plant that takes them."""
    robot_keys = [f.name for f in dataclasses.fields(config.robot)]
    f = config.faults
    for key in ("robot_scale", "robot_offset", "robot_sigma_rel"):
        for name, value in getattr(f, key):
            if name not in robot_keys:
                raise ConfigError(f"{where}: faults.{key}.{name}: unknown robot parameter; expected one of "
                                  f"{', '.join(robot_keys)}")
            if isinstance(value, bool):
                raise ConfigError(f"{where}: faults.{key}.{name}: expected a number, got {value!r}")
            if key == "robot_sigma_rel" and value < 0:
                raise ConfigError(f"{where}: faults.{key}.{name}: expected a standard deviation >= 0, got {value!r}")
    plant_faults = [k for k in ("disturbance_torque_nm", "push_impulse_nms", "coulomb_friction_n") if getattr(f, k)]
    if plant_faults and config.plant.kind != "native":
        raise ConfigError(f"{where}: faults.{plant_faults[0]}: acts inside the native plant's dynamics; "
                          f"plant.kind is {config.plant.kind!r} (set plant.kind = \"native\")")


def _shape(m: Matrix) -> tuple[int, int]:
    return (len(m), len(m[0]) if m else 0)
