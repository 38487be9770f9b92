"""Design layer: observer (kalmd), delta-u MPC (eqs. 10-17), constraints, C header generation."""

from hilbench.design.design import NPZ_NAMES, Design, design_from_config, design_hash

__all__ = ["NPZ_NAMES", "Design", "design_from_config", "design_hash"]
