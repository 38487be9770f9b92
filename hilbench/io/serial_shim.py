"""I/O layer: the serial shim transport, the bench side of docs/protocol.md over pyserial.

The shim is a small MCU board (firmware/shim/, a Nucleo-F446RE) wired to the board under test:
it turns each TICK request into quadrature edges, a potentiometer voltage and the PA12 level, and
answers with the board's DAC voltage it sampled. Any pyserial URL works: `/dev/ttyACM0`,
`socket://127.0.0.1:PORT` (the stand-in board), `loop://` (tests).

Faults never leave the port in a bad state and always name it: a port that cannot be opened,
no hello answer or another protocol major version, the port lost mid-run, a reply that never
comes (after `max_missed_replies` consecutive ticks). Corrupt frames and stale replies (a reply
whose seq is not the outstanding request's: late or out of order) are counted and dropped; a
tick whose reply is missing holds the previous actuator values, like a zero-order hold.
"""

from __future__ import annotations

import select
import socket
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

from hilbench.config.schema import BenchConfig, SensorsConfig
from hilbench.errors import TransportError
from hilbench.protocol import shim as sp
from hilbench.io.base import ActuatorFrame, SensorFrame, Transport
from hilbench.protocol.frame import FrameDecoder, encode_frame
from hilbench.mcu.firmware import Telemetry

if TYPE_CHECKING:
    from hilbench.rig.schema import SerialShimOptions

try:
    import serial
except ImportError as exc:   # the registry imports this module only when a rig asks for it
    raise TransportError("the serial_shim transport needs pyserial: pip install 'hilbench[serial]'") from exc


@dataclass(frozen=True)
class ShimStats:
    """What the transport counted over its life."""

    ticks: int
    corrupt_frames: int
    stale_replies: int
    missed_replies: int
    shim_errors: int            # OR of every reply's error bits
    round_trip_s: tuple[float, ...]


def open_port(url: str, baudrate: int) -> "serial.SerialBase":
    """Open a pyserial URL or device, non-blocking, with TCP_NODELAY on sockets; errors name the port."""
    try:
        port = serial.serial_for_url(url, baudrate=baudrate, timeout=0, write_timeout=1.0)
    except (serial.SerialException, OSError, ValueError) as exc:
        raise TransportError(f"{url}: cannot open serial port ({exc})") from exc
    sock = getattr(port, "_socket", None)
    if sock is not None:
        # Without it a 20-byte request waits for the peer's delayed ACK (~40 ms round trips).
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return port


class FramedPort:
    """A pyserial port carrying shim frames: write a payload, read payloads with a deadline."""

    def __init__(self, url: str, baudrate: int) -> None:
        self.url = url
        self.port = open_port(url, baudrate)
        try:
            self._fd: int | None = self.port.fileno()
        except Exception:   # loop:// and other in-memory handlers have no descriptor
            self._fd = None
            self.port.timeout = 0.0005
        self.decoder = FrameDecoder()
        self._ready: list[bytes] = []

    def write(self, payload: bytes) -> None:
        try:
            self.port.write(encode_frame(payload))
        except (serial.SerialException, OSError) as exc:
            raise TransportError(f"{self.url}: write failed, board unplugged or port closed ({exc})") from exc

    def read(self, deadline: float) -> bytes | None:
        """The next good payload before `deadline` (perf_counter seconds), or None."""
        while not self._ready:
            remaining = deadline - time.perf_counter()
            if remaining <= 0:
                return None
            try:
                if self._fd is not None:
                    ready, _, _ = select.select([self._fd], [], [], remaining)
                    if not ready:
                        return None
                data = self.port.read(4096)
            except (serial.SerialException, OSError) as exc:
                raise TransportError(f"{self.url}: read failed, board unplugged or port closed ({exc})") from exc
            if data:
                self._ready.extend(self.decoder.feed(data))
        return self._ready.pop(0)

    def drain(self) -> None:
        try:
            self.port.reset_input_buffer()
        except (serial.SerialException, OSError):
            pass
        self._ready.clear()
        self.decoder.reset()

    def close(self) -> None:
        try:
            self.port.close()
        except (serial.SerialException, OSError):
            pass


def hello(link: FramedPort, timeout_s: float, seq: int = 0) -> sp.HelloReply:
    """Send hello until a reply comes (every 0.1 s, the board may be booting); check the version."""
    deadline = time.perf_counter() + timeout_s
    while time.perf_counter() < deadline:
        link.write(sp.pack_hello(seq))
        resend = min(deadline, time.perf_counter() + 0.1)
        while (payload := link.read(resend)) is not None:
            try:
                kind, got_seq = sp.head(payload)
                if kind == sp.ERROR and got_seq == seq:
                    code, _ = sp.unpack_error(payload)
                    if code == sp.E_VERSION:
                        raise TransportError(f"{link.url}: the shim refused protocol {sp.PROTOCOL_MAJOR}."
                                             f"{sp.PROTOCOL_MINOR} (error reply {code}): update the shim firmware")
                if kind != sp.HELLO | sp.REPLY or got_seq != seq:
                    continue
                reply = sp.unpack_hello_reply(payload)
            except sp.ProtocolError:
                continue
            if reply.major != sp.PROTOCOL_MAJOR:
                raise TransportError(f"{link.url}: the shim speaks protocol {reply.major}.{reply.minor}, hilbench "
                                     f"speaks {sp.PROTOCOL_MAJOR}.{sp.PROTOCOL_MINOR}: update one of them")
            return reply
    raise TransportError(f"{link.url}: no answer to the shim hello within {timeout_s:g} s "
                         f"(not a hilbench shim, wrong baud rate, or the board is not running)")


class SerialShimTransport(Transport):
    """The loop's Transport over a serial shim; opened, greeted and checked in the constructor."""

    def __init__(self, url: str, sensors: SensorsConfig, baudrate: int = 921600, hello_timeout_s: float = 1.0,
                 reply_timeout_s: float = 0.005, max_missed_replies: int = 20, console_timeout_s: float = 1.0) -> None:
        super().__init__()
        self.name = f"serial shim {url}"
        self.url = url
        self.reply_timeout_s = reply_timeout_s
        self.max_missed_replies = max_missed_replies
        self.console_timeout_s = console_timeout_s
        self.link = FramedPort(url, baudrate)
        try:
            self.link.drain()
            self.info = hello(self.link, hello_timeout_s)
        except BaseException:
            self.link.close()
            raise
        self.reports_telemetry = bool(self.info.caps & sp.CAP_TELEMETRY)
        vref = self.info.vref_mv / 1000.0
        self._pot_scale = ((1 << self.info.dac_bits) - 1) / vref     # volts -> shim DAC code
        self._pot_max = (1 << self.info.dac_bits) - 1
        self._dac_scale = vref / ((1 << self.info.adc_bits) - 1)     # shim ADC code -> volts
        self._seq = 0
        self._sent_at = 0.0
        self._last = ActuatorFrame(dac_volts=sensors.vref_volts / 2, pa12_pulled_low=False)
        self._missed_run = 0
        self._telemetry: list[sp.TelemetryBlock] = []
        self.ticks = self.stale = self.missed = self.shim_errors = 0
        self.round_trips: list[float] = []

    def _next_seq(self) -> int:
        self._seq = (self._seq + 1) & 0xFFFF
        return self._seq

    def _send(self, frame: SensorFrame) -> None:
        code = round(frame.pot_volts * self._pot_scale)
        code = 0 if code < 0 else (self._pot_max if code > self._pot_max else code)
        count = ((frame.encoder_edges + 0x80000000) & 0xFFFFFFFF) - 0x80000000   # int32, wraps like a counter
        flags = 0
        if frame.bench_drives_pa12_low:
            if not self.info.caps & sp.CAP_TRIGGER_DRIVE:
                raise TransportError(f"{self.url}: this shim cannot drive PA12 (no TRIGGER_DRIVE capability): "
                                     f"set the rig's trigger.driver = \"board\"")
            flags = sp.DRIVE_PA12_LOW
        payload = sp.pack_tick(self._next_seq(), sp.TickRequest(round(frame.t_s * 1e6), count, code, flags))
        self._sent_at = time.perf_counter()
        self.link.write(payload)

    def _recv(self, timeout_s: float | None) -> ActuatorFrame:
        deadline = self._sent_at + (self.reply_timeout_s if timeout_s is None else timeout_s)
        self.ticks += 1
        while (payload := self.link.read(deadline)) is not None:
            try:
                kind, seq = sp.head(payload)
                if kind == sp.ERROR and seq == self._seq:
                    self._refused(payload)
                if kind != sp.TICK | sp.REPLY:
                    self.stale += 1
                    continue
                reply = sp.unpack_tick_reply(payload)
            except sp.ProtocolError:
                self.stale += 1
                continue
            if reply.telemetry is not None:
                # The board's task telemetry is genuine even on a late reply: keep it, one per frame.
                self._telemetry.append(reply.telemetry)
            if seq != self._seq:
                self.stale += 1   # a late reply to a tick we gave up on, a duplicate, or out of order
                continue
            self.round_trips.append(time.perf_counter() - self._sent_at)
            self._missed_run = 0
            self.shim_errors |= reply.errors
            self._last = ActuatorFrame(reply.dac_code * self._dac_scale, not (reply.flags & sp.PA12_HIGH), None)
            return self._with_telemetry(self._last)
        self.missed += 1
        self._missed_run += 1
        if self._missed_run >= self.max_missed_replies:
            raise TransportError(f"{self.url}: no reply from the shim to {self._missed_run} consecutive ticks "
                                 f"(reply timeout {1e3 * self.reply_timeout_s:g} ms): board unplugged or hung")
        # Zero-order hold: the board's outputs did not change as far as the bench can tell.
        return self._with_telemetry(self._last)

    def _refused(self, payload: bytes) -> None:
        code, kind = sp.unpack_error(payload)
        if code == sp.E_NO_HELLO:
            raise TransportError(f"{self.url}: the shim restarted mid-run (it asks for a hello again): "
                                 f"power or reset glitch on the shim board")
        raise TransportError(f"{self.url}: the shim refused a request of type 0x{kind:02x} (error {code})")

    def _with_telemetry(self, frame: ActuatorFrame) -> ActuatorFrame:
        if not self._telemetry:
            return frame
        tm = self._telemetry.pop(0)
        return ActuatorFrame(frame.dac_volts, frame.pa12_pulled_low, Telemetry(
            tick=tm.tick, compute_s=tm.compute_count * 1e-6, qp_iterations=tm.qp_iterations,
            qp_converged=tm.qp_converged, u_next_volts=tm.u_next_volts, phi_rad=tm.phi_rad,
            theta_rad=tm.theta_rad, mu=tm.mu))

    def _console(self, line: str) -> str:
        if not self.info.caps & sp.CAP_CONSOLE:
            return "(this shim has no console link: type the command on the board's own terminal)"
        seq = self._next_seq()
        self.link.write(sp.pack_console(seq, (line.rstrip("\r\n") + "\n").encode("ascii", "replace")))
        deadline = time.perf_counter() + self.console_timeout_s
        text = ""
        while time.perf_counter() < deadline:
            payload = self.link.read(min(deadline, time.perf_counter() + 0.02))
            if payload is None:
                seq = self._next_seq()
                self.link.write(sp.pack_console(seq, b""))   # poll for what the board printed since
                continue
            try:
                kind, got = sp.head(payload)
            except sp.ProtocolError:
                continue
            if kind != sp.CONSOLE | sp.REPLY or got != seq:
                continue
            text += payload[3:].decode("ascii", "replace")
            if "\n" in text:
                return text
            seq = self._next_seq()
            self.link.write(sp.pack_console(seq, b""))
        raise TransportError(f"{self.url}: the board did not answer {line.strip()!r} on its console within "
                             f"{self.console_timeout_s:g} s")

    def safe(self, timeout_s: float = 0.1) -> bool:
        """Ask the shim for its safe outputs (PA12 released, quadrature stopped); True if it confirmed."""
        seq = self._next_seq()
        self.link.write(sp.pack_empty(sp.SAFE, seq))
        deadline = time.perf_counter() + timeout_s
        while (payload := self.link.read(deadline)) is not None:
            try:
                if sp.head(payload) == (sp.SAFE | sp.REPLY, seq):
                    return True
            except sp.ProtocolError:
                continue
        return False

    @property
    def corrupt(self) -> int:
        return self.link.decoder.corrupt

    def stats(self) -> ShimStats:
        return ShimStats(self.ticks, self.corrupt, self.stale, self.missed, self.shim_errors, tuple(self.round_trips))

    def summary(self) -> str:
        rt = sorted(self.round_trips)
        med = f"{1e6 * rt[len(rt) // 2]:.0f} us" if rt else "n/a"
        p99 = f"{1e6 * rt[min(len(rt) - 1, int(0.99 * len(rt)))]:.0f} us" if rt else "n/a"
        return (f"{self.url}: {self.ticks} ticks, round trip median {med} p99 {p99}, {self.missed} missed replies, "
                f"{self.stale} stale, {self.corrupt} corrupt frames dropped, shim errors: "
                f"{sp.describe_errors(self.shim_errors)}")

    def _close(self) -> None:
        try:
            self.safe()
        except TransportError:
            pass   # the port is gone already; the shim's watchdog makes its outputs safe by itself
        finally:
            self.link.close()


def open_transport(options: "SerialShimOptions", config: BenchConfig, signals: frozenset[str] = frozenset(),
                   where: str = "") -> SerialShimTransport:
    """The registry's factory for kind = "serial_shim" (hilbench/rig/registry.py); the shim always
    sends every signal (a split rig's CompositeTransport takes from it only what it carries)."""
    return SerialShimTransport(options.port, config.sensors, baudrate=options.baudrate,
                               hello_timeout_s=options.hello_timeout_s, reply_timeout_s=options.reply_timeout_s,
                               max_missed_replies=options.max_missed_replies,
                               console_timeout_s=options.console_timeout_s)
