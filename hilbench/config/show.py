"""`hilbench config show`: the effective config (file, then --set) with each key's doc and unit.

The output is TOML: it can be saved as a bench file and loaded back. A key left unset (an
optional key whose default is computed, such as robot.J) is shown commented out.
"""

from __future__ import annotations

import dataclasses
import json
from typing import Any

from hilbench.config.schema import SECTIONS, BenchConfig, MAP_KINDS, field_kind


def toml_value(value: Any, kind: Any = None) -> str:
    """A config value as TOML: numbers and strings as JSON writes them, tuples as arrays, maps as inline tables."""
    if kind in MAP_KINDS:
        return "{ " + ", ".join(f"{k} = {toml_value(v)}" for k, v in value) + " }"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and value == int(value) and abs(value) < 1e16:
        return f"{value:.1f}"
    if isinstance(value, (int, float, str)):
        return json.dumps(value)
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    return json.dumps(str(value))


def describe(config: BenchConfig, overrides: tuple[str, ...] = ()) -> str:
    lines = [f"# hilbench config show: {config.name} from {config.source}"]
    if overrides:
        lines.append(f"# with --set {' --set '.join(overrides)}")
    lines.append(f"name = {json.dumps(config.name)}")
    set_keys = {item.partition("=")[0].strip() for item in overrides}
    for section in SECTIONS:
        lines.append("")
        lines.append(f"[{section}]")
        table = getattr(config, section)
        for f in dataclasses.fields(table):
            kind, _ = field_kind(f)
            value = getattr(table, f.name)
            doc = f.metadata.get("doc", "")
            mark = "  (--set)" if f"{section}.{f.name}" in set_keys else ""
            if value is None:
                lines.append(f"# {f.name} = (unset)  # {doc}{mark}")
            else:
                lines.append(f"{f.name} = {toml_value(value, kind)}  # {doc}{mark}")
    return "\n".join(lines)
