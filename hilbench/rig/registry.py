"""Rig layer: the transport registry. Kinds register by name; their module is imported on use.

A kind says which options dataclass its `[transports.NAME]` table parses into, which signals it
can carry, and where its factory lives ("module:function", called with the parsed options and
the bench config, plus `signals=` (which rig signals it carries) and `where=` (the rig key, for
messages)). The Modbus and CAN kinds register here the same way, so an optional dependency
(pyserial, pymodbus, python-can, cantools) costs nothing until a rig chooses it. A rig that
splits its signals across transports gets one CompositeTransport over them (io/composite.py).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any, Callable

from hilbench.config.schema import BenchConfig
from hilbench.errors import ConfigError
from hilbench.io.base import Transport
from hilbench.rig.fieldbus import (CanOptions, ModbusOptions, check_can, check_modbus, parse_can, parse_modbus,
                                   pins_for)
from hilbench.rig.schema import SIGNALS, RigConfig, SerialShimOptions, is_emulated_port


@dataclass(frozen=True)
class TransportKind:
    options: type                 # dataclass of the [transports.NAME] keys (besides `kind`)
    factory: str                  # "module:function"(options, config) -> Transport
    signals: frozenset[str]       # which of SIGNALS it can carry
    extra: str = ""               # pip extra that brings its dependency
    # Kinds with nested tables (a register map) parse their table themselves: (table, where, at) -> options;
    # `check(options, signals, where, at)` then sees which signals the rig gives the transport.
    parse: Callable[[dict[str, Any], str, str], Any] | None = None
    check: Callable[[Any, frozenset[str], str, str], None] | None = None


TRANSPORT_KINDS: dict[str, TransportKind] = {}


def register_transport(name: str, kind: TransportKind) -> None:
    TRANSPORT_KINDS[name] = kind


def _check_serial_shim(options: SerialShimOptions, signals: frozenset[str], where: str, at: str) -> None:
    """Port `emulated` is the whole rig in software (io/emulated_shim.py): it carries every signal."""
    if is_emulated_port(options.port) and signals != frozenset(SIGNALS):
        raise ConfigError(f"{where}: {at}.port = {options.port!r} is the whole rig in software (the shim and the "
                          f"board on two emulated STM32F446s): it carries every signal, not only "
                          f"{', '.join(sorted(signals))}; give the rig one serial_shim transport")


register_transport("serial_shim", TransportKind(SerialShimOptions, "hilbench.io.emulated_shim:open_serial_shim",
                                                frozenset(SIGNALS), extra="serial", check=_check_serial_shim))
register_transport("modbus", TransportKind(ModbusOptions, "hilbench.io.modbus:open_transport", frozenset(SIGNALS),
                                           extra="modbus", parse=parse_modbus, check=check_modbus))
def _check_can_frames(options: CanOptions, signals: frozenset[str], where: str, at: str) -> None:
    """Every pin has a signal (rig/fieldbus.py), then the frames themselves: the DBC's messages and
    signals exist, inline signals do not overlap (io/can_frames.py, which needs cantools)."""
    check_can(options, signals, where, at)
    from hilbench.io.can_frames import build_layout

    build_layout(options, pins_for(signals), where=f"{where}: {at}")


register_transport("can", TransportKind(CanOptions, "hilbench.io.can_bus:open_transport", frozenset(SIGNALS),
                                        extra="can", parse=parse_can, check=_check_can_frames))


def carried_by(rig: RigConfig) -> dict[str, frozenset[str]]:
    """Transport name -> the signals it carries, in the rig's transport order (unused ones left out)."""
    out = {name: frozenset(s for s in SIGNALS if getattr(rig.signals, s) == name) for name in rig.transports}
    return {name: signals for name, signals in out.items() if signals or name == rig.signals.console}


def _open_one(rig: RigConfig, name: str, signals: frozenset[str], config: BenchConfig) -> Transport:
    spec = rig.transports[name]
    kind = TRANSPORT_KINDS[spec.kind]
    module_name, _, function = kind.factory.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        hint = f" (pip install 'hilbench[{kind.extra}]')" if kind.extra else ""
        raise ConfigError(f"{rig.source}: transports.{spec.name}: kind {spec.kind!r} cannot be loaded: "
                          f"{exc}{hint}") from exc
    return getattr(module, function)(spec.options, config, signals=signals,
                                     where=f"{rig.source}: transports.{spec.name}")


def open_rig_transport(rig: RigConfig, config: BenchConfig) -> Transport:
    """The one Transport that carries all of the rig's signals, opened and greeted: the rig's one
    transport, or a CompositeTransport over the several it splits the signals across; with a
    [console] (a port, or `via` a shim's console relay), wrapped in a BoardConsoleTransport that
    reads the board's task lines."""
    carried = carried_by(rig)
    opened: dict[Transport, frozenset[str]] = {}
    console = None
    try:
        for name, signals in carried.items():
            transport = _open_one(rig, name, signals, config)
            opened[transport] = signals
            if name == rig.signals.console:
                console = transport
    except BaseException:
        for transport in opened:
            transport.close()
        raise
    if len(opened) == 1:
        transport = next(iter(opened))
    else:
        from hilbench.io.composite import CompositeTransport

        transport = CompositeTransport(opened, console=console)
    if not rig.console.enabled:
        return transport
    try:
        from hilbench.io.board_console import BoardConsoleTransport, RelayLines

        source = None
        if rig.console.relayed:   # parse_rig made signals.console the relay's transport
            source = RelayLines(_relay_of(console, rig), rig.console.via)
        return BoardConsoleTransport(transport, rig.console, config, where=f"{rig.source}: console", source=source)
    except BaseException:
        transport.close()
        raise


def _relay_of(transport: Transport | None, rig: RigConfig) -> Any:
    """The serial shim whose console relay `[console] via` names, checked to have one (its hello's
    CONSOLE capability): a shim without it is found before the run starts (exit 2)."""
    from hilbench.io.serial_shim import SerialShimTransport

    if not isinstance(transport, SerialShimTransport):   # parse_rig checked the kind: a registry mix-up
        raise ConfigError(f"{rig.source}: console.via = {rig.console.via!r}: not a serial shim transport")
    if not transport.has_console:
        raise ConfigError(f"{rig.source}: console.via = {rig.console.via!r}: the shim at {transport.url} has no "
                          f"console link (no CONSOLE capability in its hello): it cannot relay the board's console")
    return transport
