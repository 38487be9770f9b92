"""Configuration layer: TOML bench files parsed once into typed, validated objects."""

from hilbench.config.load import apply_override, check_duration, default_config_path, load_config, parse_config
from hilbench.config.schema import (
    BenchConfig,
    ControllerConfig,
    ObserverConfig,
    PlantConfig,
    RobotConfig,
    ScenarioConfig,
    SensorsConfig,
    VerdictConfig,
)

__all__ = [
    "BenchConfig", "ControllerConfig", "ObserverConfig", "PlantConfig", "RobotConfig",
    "ScenarioConfig", "SensorsConfig", "VerdictConfig",
    "apply_override", "check_duration", "default_config_path", "load_config", "parse_config",
]
