"""I/O layer: a stand-in board for tests: the emulated MCU behind the serial shim protocol.

What a real rig is (a shim board wired to the board under test), in one piece of software: it
answers the shim protocol (docs/protocol.md) on a pty (Debian socat) or a TCP socket on
127.0.0.1, drives each TICK's signals onto the emulated board's pins and answers with its DAC,
while the MCU's task timer runs in wall time in its own thread (the board itself, shared with
the Modbus and CAN stand-ins, is hilbench/io/board.py). Its console is reached through CONSOLE frames, and its
task telemetry rides on TICK replies (capability TELEMETRY, which a real shim does not offer).

It can misbehave on purpose (`StandInFaults`) so the tests can check the bench's fault paths.
Run it in a thread (`StandInThread`) or as a process:
`python -m hilbench.io.shim_standin --tcp 127.0.0.1:0 | --device PATH [--controller NAME]`.
"""

from __future__ import annotations

import argparse
import os
import select
import socket
import sys
import threading
import time
from dataclasses import dataclass
from typing import Callable

from hilbench.config.schema import BenchConfig
from hilbench.design.design import Design
from hilbench.protocol import shim as sp
from hilbench.io.board import StandInBoard
from hilbench.protocol.frame import FrameDecoder, encode_frame

SHIM_DAC_BITS = SHIM_ADC_BITS = 12
MAX_EDGE_RATE_HZ = 100_000


@dataclass(frozen=True)
class StandInFaults:
    """Misbehaviour on purpose; the default is a well-behaved board."""

    corrupt_every: int = 0             # flip a byte in every Nth TICK reply
    stale_every: int = 0               # before every Nth TICK reply, send the previous reply again
    silent_after: int | None = None    # stop answering TICKs after this many (a reply that never comes)
    unplug_after: int | None = None    # close the link after this many TICKs (board unplugged)
    no_hello: bool = False             # never answer the hello
    reset_after: int | None = None     # forget the hello after this many TICKs (a shim reset mid-run)
    stop_after: int | None = None      # the board's MPC stops itself after this many TICKs (PA12 released)
    caps: int = sp.CAP_CONSOLE | sp.CAP_TRIGGER_DRIVE | sp.CAP_TELEMETRY
    version: tuple[int, int] = (sp.PROTOCOL_MAJOR, sp.PROTOCOL_MINOR)

    @classmethod
    def parse(cls, items: list[str]) -> "StandInFaults":
        values: dict[str, object] = {}
        for item in items:
            key, _, text = item.partition("=")
            if key == "version":
                major, _, minor = text.partition(".")
                values[key] = (int(major), int(minor or 0))
            elif key == "no_hello":
                values[key] = text.lower() in ("1", "true", "yes", "")
            else:
                values[key] = int(text)
        return cls(**values)   # type: ignore[arg-type]


class _Unplugged(Exception):
    pass


@dataclass
class _Link:
    """A byte stream with a descriptor: a pty end or an accepted TCP connection."""

    fd: int
    recv: Callable[[int], bytes]
    send: Callable[[bytes], None]
    close: Callable[[], None]


def _pty_link(path: str) -> _Link:
    import termios
    import tty

    fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
    tty.setraw(fd, termios.TCSANOW)

    def send(data: bytes) -> None:
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view):]

    return _Link(fd, lambda n: os.read(fd, n), send, lambda: os.close(fd))


def _socket_link(conn: socket.socket) -> _Link:
    conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return _Link(conn.fileno(), conn.recv, conn.sendall, conn.close)


class ShimStandIn:
    """The emulated MCU running `controller` behind the shim protocol.

    It owns a `StandInBoard` unless it is given one (`board=`): a rig whose other signals ride on
    a Modbus DAQ or a CAN node wires the same board to those fronts too (hilbench/io/board.py).
    """

    def __init__(self, config: BenchConfig, controller: str, design: Design | None = None,
                 faults: StandInFaults = StandInFaults(), board: StandInBoard | None = None,
                 wired: frozenset[str] = frozenset(("encoder", "potentiometer", "dac", "trigger"))) -> None:
        self.owns_board = board is None
        self.wired = wired                    # the rig signals this shim is wired to (it drives only those)
        self.board = board or StandInBoard(config, controller, design)
        self.config = config
        self.faults = faults
        self.firmware = self.board.firmware
        self.vref_volts = config.sensors.vref_volts
        self._console_out = b""
        self._console_in = b""
        self._hello_done = False
        self._last_seq: int | None = None
        self._last_reply: bytes | None = None
        self.ticks = 0
        self.t0 = time.perf_counter()

    @property
    def _bench_drives(self) -> bool:
        return self.board.bench_drives

    # -- the protocol ------------------------------------------------------------------------------
    def _now_us(self) -> int:
        return int((time.perf_counter() - self.t0) * 1e6) & 0xFFFFFFFF

    def handle(self, payload: bytes, t_rx_us: int) -> list[bytes]:
        """One request payload -> the reply payloads to send (normally one)."""
        try:
            kind, seq = sp.head(payload)
        except sp.ProtocolError:
            return []
        major, minor = self.faults.version
        try:
            if kind == sp.HELLO:
                if self.faults.no_hello:
                    return []
                bench_major, _ = sp.unpack_hello(payload)
                # Answer with our own version always; take ticks only from a bench of our major.
                self._hello_done = bench_major == major
                self._last_seq = None
                caps = self.faults.caps
                return [sp.pack_hello_reply(seq, sp.HelloReply(major, minor, caps, SHIM_DAC_BITS, SHIM_ADC_BITS,
                                                               round(self.vref_volts * 1000), MAX_EDGE_RATE_HZ,
                                                               "hilbench stand-in"))]
            if not self._hello_done:
                return [sp.pack_error(seq, sp.E_NO_HELLO, kind)]
            if kind == sp.TICK:
                return self._tick(seq, sp.unpack_tick(payload), t_rx_us)
            if kind == sp.CONSOLE:
                return [self._console(seq, payload[3:])]
            if kind == sp.SAFE:
                self.board.drive(bench_drives=False)
                return [sp.pack_empty(sp.SAFE | sp.REPLY, seq)]
        except sp.ProtocolError:
            return [sp.pack_error(seq, sp.E_BAD_LENGTH, kind)]
        return [sp.pack_error(seq, sp.E_UNKNOWN_TYPE, kind)]

    def _tick(self, seq: int, req: sp.TickRequest, t_rx_us: int) -> list[bytes]:
        self.ticks += 1
        f = self.faults
        if f.unplug_after is not None and self.ticks > f.unplug_after:
            raise _Unplugged
        if f.silent_after is not None and self.ticks > f.silent_after:
            return []
        if f.reset_after is not None and self.ticks > f.reset_after:
            self._hello_done = False
            return [sp.pack_error(seq, sp.E_NO_HELLO, sp.TICK)]
        board = self.board
        if f.stop_after is not None and self.ticks == f.stop_after:
            board.console("MPC stop")
        errors = sp.ERR_SEQ_GAP if self._last_seq is not None and seq != (self._last_seq + 1) & 0xFFFF else 0
        self._last_seq = seq
        pot_volts = req.pot_code / ((1 << SHIM_DAC_BITS) - 1) * self.vref_volts
        bench_drives = bool(req.flags & sp.DRIVE_PA12_LOW)
        with board.lock:
            w = self.wired
            board.drive(req.encoder_count if "encoder" in w else None, pot_volts if "potentiometer" in w else None,
                        bench_drives if "trigger" in w else None)
            high = board.pa12_high
            dac_volts = board.dac_volts
        dac_code = round(dac_volts / self.vref_volts * ((1 << SHIM_ADC_BITS) - 1))
        flags = (sp.PA12_HIGH if high else 0) | (sp.PA12_DRIVEN if bench_drives else 0)
        block = None
        if board.telemetry and f.caps & sp.CAP_TELEMETRY:
            tm = board.telemetry.popleft()
            block = sp.TelemetryBlock(tm.tick, min(int(tm.compute_s * 1e6), 0xFFFFFFFF), tm.qp_iterations,
                                      tm.qp_converged, tm.u_next_volts, tm.phi_rad, tm.theta_rad, tuple(tm.mu))
        reply = sp.pack_tick_reply(seq, sp.TickReply(dac_code, flags, errors, t_rx_us, self._now_us(),
                                                     req.encoder_count, block))
        out = []
        if f.stale_every and self.ticks % f.stale_every == 0 and self._last_reply is not None:
            out.append(self._last_reply)
        self._last_reply = reply
        if f.corrupt_every and self.ticks % f.corrupt_every == 0:
            out.append(b"CORRUPT:" + reply)   # marked; corrupted after framing in serve()
        else:
            out.append(reply)
        return out

    def _console(self, seq: int, text: bytes) -> bytes:
        self._console_in += text
        while b"\n" in self._console_in:
            line, _, self._console_in = self._console_in.partition(b"\n")
            answer = self.board.console(line.decode("ascii", "replace"))
            self._console_out += answer.encode("ascii", "replace")
        out, self._console_out = self._console_out[:200], self._console_out[200:]
        return sp.pack_console(seq, out, reply=True)

    # -- serving a link ----------------------------------------------------------------------------
    def serve(self, link: _Link, stop: threading.Event) -> None:
        """Answer requests on `link` until `stop` is set or the link closes; then power the MCU off
        (if this front owns the board; a shared board is closed by whoever wired it)."""
        if self.owns_board:
            self.board.start()
        decoder = FrameDecoder()
        try:
            while not stop.is_set():
                ready, _, _ = select.select([link.fd], [], [], 0.05)
                if not ready:
                    continue
                try:
                    data = link.recv(4096)
                except OSError:
                    break
                if not data:
                    break   # the bench closed the link
                t_rx = self._now_us()
                for payload in decoder.feed(data):
                    try:
                        replies = self.handle(payload, t_rx)
                    except _Unplugged:
                        return
                    for reply in replies:
                        if reply.startswith(b"CORRUPT:"):
                            wire = bytearray(encode_frame(reply[8:]))
                            wire[len(wire) // 2] ^= 0x55 if wire[len(wire) // 2] != 0x55 else 0x33
                            link.send(bytes(wire))
                        else:
                            link.send(encode_frame(reply))
        finally:
            stop.set()
            link.close()
            if self.owns_board:
                self.board.close()


class StandInThread:
    """A stand-in board serving one link from a thread: `with StandInThread.tcp(...) as board:`."""

    def __init__(self, standin: ShimStandIn, open_link: Callable[[threading.Event], _Link | None],
                 url: str) -> None:
        self.standin = standin
        self.url = url
        self._stop = threading.Event()
        self._open_link = open_link
        self._thread = threading.Thread(target=self._run, name="standin-serve", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        link = self._open_link(self._stop)
        if link is not None:
            self.standin.serve(link, self._stop)

    @classmethod
    def tcp(cls, standin: ShimStandIn) -> "StandInThread":
        server = socket.create_server(("127.0.0.1", 0))
        port = server.getsockname()[1]

        def accept(stop: threading.Event) -> _Link | None:
            try:
                server.settimeout(0.05)
                while not stop.is_set():
                    try:
                        conn, _ = server.accept()
                    except socket.timeout:
                        continue
                    conn.settimeout(None)
                    return _socket_link(conn)
                return None
            finally:
                server.close()

        return cls(standin, accept, f"socket://127.0.0.1:{port}")

    @classmethod
    def device(cls, standin: ShimStandIn, board_end: str, bench_end: str) -> "StandInThread":
        link = _pty_link(board_end)
        return cls(standin, lambda stop: link, bench_end)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)

    def __enter__(self) -> "StandInThread":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def main(argv: list[str] | None = None) -> int:
    from hilbench.config import load_config

    parser = argparse.ArgumentParser(prog="python -m hilbench.io.shim_standin",
                                     description="A stand-in board: the emulated MCU behind the shim protocol.")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--tcp", metavar="127.0.0.1:PORT", help="listen on 127.0.0.1 (port 0: any free port)")
    where.add_argument("--device", metavar="PATH", help="serve on this pty or serial device")
    parser.add_argument("--config", help="bench TOML (default: the packaged type1_dc.toml)")
    parser.add_argument("--set", dest="overrides", action="append", default=[])
    parser.add_argument("--controller", default="python", help="firmware the emulated MCU runs")
    parser.add_argument("--fault", action="append", default=[], metavar="KEY=VALUE",
                        help="misbehave on purpose: " + ", ".join(StandInFaults.__dataclass_fields__))
    args = parser.parse_args(argv)
    sys.setswitchinterval(2e-4)   # the protocol thread must not wait 5 ms for the task thread's GIL
    standin = ShimStandIn(load_config(args.config, args.overrides), args.controller,
                          faults=StandInFaults.parse(args.fault))
    stop = threading.Event()
    if args.tcp:
        host, _, port = args.tcp.rpartition(":")
        if host != "127.0.0.1":
            parser.error("--tcp: the stand-in binds 127.0.0.1 only")
        server = socket.create_server((host, int(port)))
        print(f"LISTENING socket://127.0.0.1:{server.getsockname()[1]}", flush=True)
        conn, _ = server.accept()
        server.close()
        link = _socket_link(conn)
    else:
        link = _pty_link(args.device)
        print(f"READY {args.device}", flush=True)
    try:
        standin.serve(link, stop)
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
