"""Design layer: observer (kalmd), delta-u MPC (eqs. 10-17), constraints, C header generation.

`hilbench.design(config)` is part of the public API (hilbench/api.py) and this package shares
its name: once the package is imported, Python's import system makes `hilbench.design` this
module. So the module itself is callable, as `hilbench.design(config)`: the same function.
"""

import sys
import types
from pathlib import Path
from typing import Any

from hilbench.design.design import NPZ_NAMES, Design, design_from_config, design_hash


def design(config: Any = None) -> Design:
    """The observer and MPC designed from `config`: a path, a loaded config or None (the default)."""
    from hilbench.config import BenchConfig, load_config

    if not isinstance(config, BenchConfig):
        config = load_config(Path(config) if config is not None else None)
    return design_from_config(config)


class _CallableModule(types.ModuleType):
    def __call__(self, config: Any = None) -> Design:
        return design(config)


sys.modules[__name__].__class__ = _CallableModule

__all__ = ["NPZ_NAMES", "Design", "design", "design_from_config", "design_hash"]
