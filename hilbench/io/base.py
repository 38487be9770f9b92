"""I/O layer: the Transport interface between the bench loop and whatever carries the signals.

The loop sends one SensorFrame per plant tick and receives one ActuatorFrame. A transport may be
the emulated MCU in lockstep, a serial shim, a Modbus DAQ or a CAN node; the loop does not know
which. The base class owns the public methods; a backend overrides the `_` hooks (python-can's
BusABC.recv -> _recv_internal).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

from hilbench.errors import TransportError
from hilbench.mcu.firmware import Telemetry


@dataclass(frozen=True, slots=True)
class SensorFrame:
    """Bench -> MCU at one plant tick."""

    t_s: float
    encoder_edges: int      # quadrature edges since the position origin (the MCU's counter wraps it)
    pot_volts: float        # potentiometer voltage, 0..vref
    pa12_high: bool         # PA12 level on the wire (the bench's pull-up, or pulled low by either side)
    bench_drives_pa12_low: bool = False   # the bench itself pulls PA12 low (a rig's trigger driver = "bench")


@dataclass(frozen=True, slots=True)
class ActuatorFrame:
    """MCU -> bench at one plant tick."""

    dac_volts: float            # the motor command on the DAC pin, 0..vref
    pa12_pulled_low: bool       # the MCU drives PA12 low (it runs the MPC task)
    telemetry: Telemetry | None = None


class Transport(ABC):
    """send(frame), recv(timeout) -> frame, console(line) for the board's serial commands, close()."""

    name = "transport"
    reports_telemetry = True   # False: the MCU's task telemetry never comes (a real board behind a shim)

    def __init__(self) -> None:
        self._closed = False
        self._pending = False

    def send(self, frame: SensorFrame) -> None:
        if self._closed:
            raise TransportError(f"{self.name}: send on a closed transport")
        self._send(frame)
        self._pending = True

    def recv(self, timeout_s: float | None = None) -> ActuatorFrame:
        if not self._pending:
            raise TransportError(f"{self.name}: recv without a frame sent")
        frame = self._recv(timeout_s)
        self._pending = False
        return frame

    def exchange(self, frame: SensorFrame, timeout_s: float | None = None) -> ActuatorFrame:
        """send + recv of one tick; a backend with nothing in flight between them overrides `_exchange`."""
        if self._closed:
            raise TransportError(f"{self.name}: exchange on a closed transport")
        return self._exchange(frame, timeout_s)

    def _exchange(self, frame: SensorFrame, timeout_s: float | None) -> ActuatorFrame:
        self.send(frame)
        return self.recv(timeout_s)

    def console(self, line: str) -> str:
        """Type one line on the board's serial console (the lab's `MPC start`), return its answer."""
        if self._closed:
            raise TransportError(f"{self.name}: console on a closed transport")
        return self._console(line)

    def close(self) -> None:
        """Release the port or device; safe to call twice."""
        if not self._closed:
            self._closed = True
            self._close()

    def __enter__(self) -> "Transport":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @abstractmethod
    def _send(self, frame: SensorFrame) -> None: ...

    @abstractmethod
    def _recv(self, timeout_s: float | None) -> ActuatorFrame: ...

    @abstractmethod
    def _console(self, line: str) -> str: ...

    def _close(self) -> None:
        pass
