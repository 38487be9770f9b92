"""hilbench: a hardware-in-the-loop bench for the embedded MPC lab (cart-pendulum + DC motor).

The public API (docs/reference/python-api.md):

    import hilbench
    result = hilbench.run(set={"controller.horizon": 15})
    result.assert_passed()

- `load_config(path=None, set=None)`: a bench config (default: the packaged reference bench).
- `design(config)`: the observer and MPC design of a config.
- `run(config=None, *, set, controller, target, elf, rig, ports, duration, record)`: a `Result`
  (`.passed`, `.checks`, `.metrics`, `.signals`, `.design`, `.recording`, `.status`, `.reason`).
- `replay(path)`: a recording's `Result`, its verdict re-evaluated.
- `grade(elfs, battery=None, *, out, engine, workers, scheduler)`: a class's ELFs against a
  battery of scenarios on the emulated STM32F446 (`hilbench grade`); its rows and report.
- `chip_run(elf, *, seconds, board, presses, pins, trace_pins, vcd, ...)`: the emulated STM32F446
  on its own (`hilbench chip run`); a `ChipRunResult` (`.outcome`, `.console`, `.pins`, `.message`).
- `ConfigError` (bad input, found before anything runs; exit 2 in the CLI) and `RunFault`.

Importing hilbench is cheap (no numpy or scipy): the API's modules load on first use, so the
pytest plugin costs nothing in a test session that does not use it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

# The design package is imported first: importing a package sets its name on the parent once,
# when it is first loaded, so the `design` defined below is what `hilbench.control` stays.
import hilbench.control as _design_package  # noqa: F401
from hilbench.core.errors import ConfigError, HilbenchError, RunFault
from hilbench.core.version import __version__

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.front.api import CheckResult, DesignSummary, Result, Signals, grade, load_config, replay, run
    from hilbench.front.chip import chip_run
    from hilbench.control.design import Design

_LAZY = {"load_config", "run", "replay", "grade", "Result", "CheckResult", "DesignSummary", "Signals"}


def design(config: Any = None) -> "Design":
    """The observer and MPC designed from `config` (a path, a loaded config or None: the default)."""
    from hilbench.front import api

    return api.design(config)


def __getattr__(name: str) -> Any:
    if name == "chip_run":
        from hilbench.front.chip import chip_run

        return chip_run
    if name in _LAZY:
        from hilbench.front import api

        return getattr(api, name)
    raise AttributeError(f"module 'hilbench' has no attribute {name!r}")


__all__ = ["CheckResult", "ConfigError", "DesignSummary", "HilbenchError", "Result", "RunFault", "Signals",
           "__version__", "chip_run", "design", "grade", "load_config", "replay", "run"]
