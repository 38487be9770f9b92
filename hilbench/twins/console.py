"""Twins: the board's own console port (its USART2 through the ST-LINK's virtual COM port), on a pty.

`ConsoleStandIn(board)` opens a pseudo-terminal whose far end (`path`, e.g. /dev/pts/7) is what a
rig's `[console]` port or `--console-port` opens, as it would open /dev/ttyACM1. The board's
firmware prints its task lines there after every tick (the C firmware's own words, `MPC 12: 1749
cycles, 10 us, qp 0`), and a line typed there is a console command (`MPC start`) whose answer
comes back on it. A thread serves it until `close()`; the pty's descriptors are closed then.
"""

from __future__ import annotations

import os
import select
import threading
import tty

from hilbench.twins.board import StandInBoard

POLL_S = 0.02


class ConsoleStandIn:
    def __init__(self, board: StandInBoard) -> None:
        if getattr(board.firmware, "read_serial", None) is None:
            raise ValueError("the board console twin needs the C firmware (controller c): it prints the lab's "
                             "task lines itself; the Python oracle prints none")
        self.board = board
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)
        self.path = os.ttyname(self._slave)
        self._write_lock = threading.Lock()
        self._stop = threading.Event()
        self._typed = bytearray()
        self.lines_typed: list[str] = []
        board.console_sinks.append(self._print)
        self._thread = threading.Thread(target=self._serve, name="console-standin", daemon=True)
        self._thread.start()

    def _print(self, text: str) -> None:
        data = text.replace("\n", "\r\n").encode("ascii", "replace")   # a terminal's line ends, as the board sends
        with self._write_lock:
            if self._stop.is_set():
                return   # closed: a tick that was under way prints into nothing
            view = memoryview(data)
            while view:
                view = view[os.write(self._master, view):]

    def _serve(self) -> None:
        while not self._stop.is_set():
            ready, _, _ = select.select([self._master], [], [], POLL_S)
            if not ready:
                continue
            try:
                data = os.read(self._master, 256)
            except OSError:
                return
            for byte in data:
                if byte in (10, 13):
                    if self._typed:
                        line = self._typed.decode("ascii", "replace")
                        self._typed.clear()
                        self.lines_typed.append(line)
                        self._print(self.board.console(line))
                else:
                    self._typed.append(byte)

    def close(self) -> None:
        """Stop serving and close the pty; safe to call twice."""
        if self._sink_attached():
            self.board.console_sinks.remove(self._print)
        with self._write_lock:
            self._stop.set()
        if self._thread.is_alive():
            self._thread.join()
        for fd in (self._master, self._slave):
            try:
                os.close(fd)
            except OSError:
                pass
        self._master = self._slave = -1

    def _sink_attached(self) -> bool:
        return self._print in self.board.console_sinks

    def __enter__(self) -> "ConsoleStandIn":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
