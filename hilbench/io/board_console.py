"""I/O layer: a rig's transport plus the board's own console port, whose task lines become telemetry.

On the lab's rig the board's USART2 console reaches the PC through the ST-LINK's virtual COM
port, a serial port of its own beside the shim's. With a `[console]` section in the rig file (or
`--console-port`), `BoardConsoleTransport` wraps the rig's transport: a reader thread (owned by
the transport, stopped and joined when it closes) reads the console's lines; the task lines
(`console.pattern`, the lab's `MPC 12: 18981 cycles, 112 us, qp 0` by default, parsed by
hilbench/io/console_lines.py, the parser `--target f446` uses) ride on the next reply as the mcu
stream's telemetry, so the verdict's `controller_ran` and `compute_in_period` are judged for a
real board too. A line's time is its task tick's, not its arrival's (a line is on the wire for
a few ms): tick n ran at n controller.T after the trigger's falling edge (t = 0; the board
starts its task timer as it pulls PA12 on `MPC start`), as the emulated targets' task ticks
do; a pattern without a `tick` group, the last task tick at or before the line arrived. Task
lines that came before a console command (an earlier run's) are dropped. The other lines are
the board's answers: `console(line)` types the line there and returns the next one.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from collections import deque

from hilbench.config.schema import BenchConfig
from hilbench.errors import TransportError
from hilbench.frames import ActuatorFrame, SensorFrame, Telemetry
from hilbench.io.base import Transport, TransportEvent
from hilbench.io.serial_shim import open_port, serial
from hilbench.model import STATE_NAMES
from hilbench.io.console_lines import LineBuffer, TelemetryParser
from hilbench.rig.schema import ConsoleOptions

READ_POLL_S = 0.02          # the reader thread's read timeout: how soon it sees the stop
QUEUE_LINES = 4096          # lines kept when nobody takes them (a run that stopped exchanging)
TICK_EPS = 1e-9             # a line stamped exactly on a task tick belongs to it despite float rounding
FINISH_WAIT_PERIODS = 10    # after the run: how long the line of its last task tick may still take
LINE_SLACK_S = 0.005        # a task line's time on the wire (40 characters at 115200 baud: 3.5 ms)


class BoardConsoleTransport(Transport):
    """`inner` carries the signals; the board's console port carries its words."""

    def __init__(self, inner: Transport, options: ConsoleOptions, config: BenchConfig, where: str = "console") -> None:
        super().__init__()
        self.inner = inner
        self.options = options
        self.where = where
        self.task_period_s = config.controller.T
        self.name = f"{inner.name} + board console {options.port}"
        self.realtime_link = inner.realtime_link
        self.counters = inner.counters
        self.trigger = inner.trigger
        self.parser = TelemetryParser(options.pattern, len(STATE_NAMES))
        self.port = open_port(options.port, options.baudrate)
        self.port.timeout = READ_POLL_S
        self._lines = LineBuffer()
        self._lock = threading.Condition()
        self._telemetry: deque[tuple[float, Telemetry]] = deque(maxlen=QUEUE_LINES)   # (arrival, parsed)
        self._answers: deque[str] = deque(maxlen=QUEUE_LINES)
        self._lost: str | None = None
        self._anchor = (0.0, time.monotonic())     # (run time, monotonic) of the last frame sent
        self.task_lines = 0
        self.other_lines = 0
        self.dropped_lines = 0
        self._stop = threading.Event()
        self._reader = threading.Thread(target=self._read_loop, name="board-console", daemon=True)
        self._reader.start()

    # -- the reader thread --

    def _read_loop(self) -> None:
        while not self._stop.is_set():
            try:
                data = self.port.read(256)
            except (serial.SerialException, OSError, TypeError) as exc:   # TypeError: pyserial on a closed fd
                with self._lock:
                    self._lost = f"{self.where}: {self.options.port}: console port lost ({exc})"
                    self._lock.notify_all()
                return
            if not data:
                continue
            arrived = time.monotonic()
            for byte in data:
                line = self._lines.feed(byte)
                if line is not None:
                    self._take(line.strip(), arrived)

    def _take(self, line: str, arrived: float) -> None:
        tm = self.parser.parse(line, self.options.cpu_hz)
        with self._lock:
            if tm is not None:
                self._telemetry.append((arrived, tm))
                self.task_lines += 1
                self._lock.notify_all()
            elif line:
                self._answers.append(line)
                self.other_lines += 1
                self._lock.notify_all()

    # -- the ticks --

    def _mark(self, frame: SensorFrame) -> None:
        self._anchor = (frame.t_s, time.monotonic())

    def _stamped(self, arrived: float, tm: Telemetry) -> Telemetry:
        """The telemetry with the time of its task tick: tick n ran at n T after the trigger (the board
        starts its task timer as PA12 falls); a line without a tick number, the last task tick at or
        before its arrival."""
        if tm.tick >= 1:
            return dataclasses.replace(tm, t_s=tm.tick * self.task_period_s)
        t_frame, at = self._anchor
        t_arrived = max(t_frame + (arrived - at), 0.0)
        return dataclasses.replace(tm, t_s=int(t_arrived / self.task_period_s + TICK_EPS) * self.task_period_s)

    def _next_telemetry(self) -> Telemetry | None:
        with self._lock:
            if self._lost is not None:
                raise TransportError(self._lost)
            if self._telemetry:
                return self._stamped(*self._telemetry.popleft())
        return None

    def _with_telemetry(self, reply: ActuatorFrame) -> ActuatorFrame:
        # The console is the board's telemetry here, whatever the transport reports itself. Lines
        # wait for the run's ticks after t = 0: the frames at t = 0 wait for the trigger, and the
        # loop reads only PA12 from their replies.
        return dataclasses.replace(reply, telemetry=self._next_telemetry() if self._anchor[0] > 0.0 else None)

    def _exchange(self, frame: SensorFrame, timeout_s: float | None) -> ActuatorFrame:
        self._mark(frame)
        return self._with_telemetry(self.inner.exchange(frame, timeout_s))

    def _send(self, frame: SensorFrame) -> None:
        self._mark(frame)
        self.inner.send(frame)

    def _recv(self, timeout_s: float | None) -> ActuatorFrame:
        return self._with_telemetry(self.inner.recv(timeout_s))

    def finish_telemetry(self) -> list[Telemetry]:
        """The lines of the last ticks still on the wire: wait for the line of the run's last task tick
        (at most FINISH_WAIT_PERIODS task periods; without tick numbers, one period). Ticks after the
        run's end are not the run's."""
        end_s = self._anchor[0]
        last_tick = int(end_s / self.task_period_s + TICK_EPS)
        periods = FINISH_WAIT_PERIODS if self.parser.pattern.groupindex.get("tick") else 1
        deadline = time.monotonic() + periods * self.task_period_s + LINE_SLACK_S
        with self._lock:
            while (left := deadline - time.monotonic()) > 0 and periods > 1 and self._lost is None \
                    and not any(tm.tick >= last_tick for _, tm in self._telemetry):
                self._lock.wait(left)
        if periods == 1:
            time.sleep(max(deadline - time.monotonic(), 0.0))
        out = []
        while (tm := self._next_telemetry()) is not None:
            if tm.t_s is not None and tm.t_s <= end_s + TICK_EPS:
                out.append(tm)
        return out

    # -- the console --

    def _console(self, line: str) -> str:
        """Type `line` on the board's console; its answer is the next line that is not a task line."""
        with self._lock:
            self._answers.clear()
            # Task lines from before a command are an earlier run's (MPC start numbers the ticks anew).
            self.dropped_lines += len(self._telemetry)
            self._telemetry.clear()
        try:
            self.port.write((line.rstrip("\r\n") + "\n").encode("ascii", "replace"))
            self.port.flush()
        except (serial.SerialException, OSError) as exc:
            raise TransportError(f"{self.where}: {self.options.port}: cannot write to the console port ({exc})") from exc
        deadline = time.monotonic() + self.options.answer_timeout_s
        with self._lock:
            while not self._answers:
                if self._lost is not None:
                    raise TransportError(self._lost)
                left = deadline - time.monotonic()
                if left <= 0:
                    raise TransportError(f"{self.where}: {self.options.port}: the board did not answer "
                                         f"{line.strip()!r} on its console within {self.options.answer_timeout_s:g} s")
                self._lock.wait(left)
            return self._answers.popleft() + "\n"

    # -- the rest is the inner transport's --

    def drain_events(self) -> list[TransportEvent]:
        return self.inner.drain_events()

    def summary(self) -> str:
        own = (f"board console {self.options.port}: {self.task_lines} task lines, {self.other_lines} other"
               + (f", {self.dropped_lines} from before a command dropped" if self.dropped_lines else ""))
        inner = self.inner.summary()
        return f"{inner}\n{own}" if inner else own

    def _close(self) -> None:
        try:
            self.inner.close()   # its outputs safe first
        finally:
            self._stop.set()
            self._reader.join()
            self.port.close()
