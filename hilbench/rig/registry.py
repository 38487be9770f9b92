"""Rig layer: the transport registry. Kinds register by name; their module is imported on use.

A kind says which options dataclass its `[transports.NAME]` table parses into, which signals it
can carry, and where its factory lives ("module:function", called with the parsed options and
the bench config). The Modbus and CAN transports register here the same way, so an optional
dependency (pyserial, pymodbus, python-can) costs nothing until a rig chooses it.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from hilbench.config.schema import BenchConfig
from hilbench.errors import ConfigError
from hilbench.io.base import Transport
from hilbench.rig.schema import SIGNALS, RigConfig, SerialShimOptions


@dataclass(frozen=True)
class TransportKind:
    options: type                 # dataclass of the [transports.NAME] keys (besides `kind`)
    factory: str                  # "module:function"(options, config) -> Transport
    signals: frozenset[str]       # which of SIGNALS it can carry
    extra: str = ""               # pip extra that brings its dependency


TRANSPORT_KINDS: dict[str, TransportKind] = {}


def register_transport(name: str, kind: TransportKind) -> None:
    TRANSPORT_KINDS[name] = kind


register_transport("serial_shim", TransportKind(SerialShimOptions, "hilbench.io.serial_shim:open_transport",
                                                frozenset(SIGNALS), extra="serial"))


def open_rig_transport(rig: RigConfig, config: BenchConfig) -> Transport:
    """The one Transport that carries all of the rig's signals, opened and greeted."""
    names = {getattr(rig.signals, s) for s in SIGNALS}
    if len(names) != 1:
        # A composite transport (encoder on one device, DAC on another) will route partial
        # frames; until it exists, say so instead of silently dropping signals.
        raise ConfigError(f"{rig.source}: [signals]: carrying signals on several transports "
                          f"({', '.join(sorted(names))}) is not supported yet; map all four to one")
    spec = rig.transports[names.pop()]
    kind = TRANSPORT_KINDS[spec.kind]
    module_name, _, function = kind.factory.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        hint = f" (pip install 'hilbench[{kind.extra}]')" if kind.extra else ""
        raise ConfigError(f"{rig.source}: transports.{spec.name}: kind {spec.kind!r} cannot be loaded: "
                          f"{exc}{hint}") from exc
    return getattr(module, function)(spec.options, config)
