"""f446: the emulated console USART as a pseudo-terminal (`hilbench run --target f446 --console pty`).

The lab's terminal: what the firmware sends on its console USART goes to the pty as it is sent,
and what a terminal program (CoolTerm, picocom, minicom, pyserial) writes there reaches the
USART's RX line one character per character time, from the virtual instant the bench reads it
(each plant step). The pty's line speed is set to the baud rate the firmware programmed (BRR), so
a program that opens it at that rate sees the rate it expects; the bytes pass unchanged (raw
mode), whatever rate the other end sets. Characters sent while nobody reads are kept up to
PTY_BACKLOG bytes, then the oldest are dropped (and counted).
"""

from __future__ import annotations

import errno
import os
import termios
import tty
from collections import deque
from typing import TYPE_CHECKING, Callable

if TYPE_CHECKING:
    from hilbench.devices.f446.board import Board

PTY_BACKLOG = 1 << 16
STANDARD_BAUDS = (1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 576000, 921600,
                  1000000, 1152000, 1500000, 2000000)


def termios_speed(baud: float) -> tuple[int, int]:
    """The standard line speed closest to `baud` (the USART's divider rarely gives an exact one):
    (baud, termios constant)."""
    best = min(STANDARD_BAUDS, key=lambda b: abs(b - baud))
    return best, getattr(termios, f"B{best}")


class ConsolePty:
    """A pty pair: the board's console USART at the master side, its path for the student."""

    def __init__(self, board: "Board", announce: Callable[[str], None]) -> None:
        self.board = board
        self.announce = announce
        self.master, self._slave = os.openpty()
        tty.setraw(self._slave)   # bytes as they are: no echo, no CR/LF translation
        os.set_blocking(self.master, False)
        self.path = os.ttyname(self._slave)
        self._out: deque[bytes] = deque()
        self._out_bytes = 0
        self.dropped = 0
        self._baud: int | None = None
        self._next_rx_cycle = 0
        self.typed = 0
        announce(f"console: {self.path} ({board.console.name} of the emulated STM32F446; open it with "
                 f"`picocom {self.path}` or pyserial at the baud rate the firmware programs)")

    def sent(self, byte: int) -> None:
        """A character the firmware sent."""
        self._out.append(bytes((byte,)))
        self._out_bytes += 1
        while self._out_bytes > PTY_BACKLOG:
            self._out_bytes -= len(self._out.popleft())
            self.dropped += 1
        if byte == 0x0A or self._out_bytes >= 256:
            self._flush()

    def _flush(self) -> None:
        if not self._out:
            return
        data = b"".join(self._out)
        try:
            written = os.write(self.master, data)
        except BlockingIOError:
            written = 0
        except OSError as exc:
            if exc.errno != errno.EIO:   # EIO: nobody has the pty open; keep the backlog
                raise
            written = 0
        rest = data[written:]
        self._out.clear()
        if rest:
            self._out.append(rest)
        self._out_bytes = len(rest)

    def pump(self) -> None:
        """Between plant steps: the line speed, what was sent, and what the terminal typed."""
        self._set_speed()
        self._flush()
        try:
            data = os.read(self.master, 4096)
        except (BlockingIOError, InterruptedError):
            return
        except OSError as exc:
            if exc.errno == errno.EIO:
                return
            raise
        char = self.board.console.char_cycles()
        if not data or char <= 0:
            return   # a USART with no baud rate hears nothing (as on the chip)
        board = self.board
        at = max(board.cycles, self._next_rx_cycle)
        for byte in data:
            at += char
            board.events.schedule(at, lambda b=byte: self.board.console.receive(b))
        self._next_rx_cycle = at
        self.typed += len(data)

    def _set_speed(self) -> None:
        baud = self.board.console.baud()
        if baud <= 0:
            return
        best, constant = termios_speed(baud)
        if best == self._baud:
            return
        attrs = termios.tcgetattr(self._slave)
        attrs[4] = attrs[5] = constant
        termios.tcsetattr(self._slave, termios.TCSANOW, attrs)
        self._baud = best
        self.announce(f"console: {self.path} at {best} baud (the firmware's {self.board.console.name} runs at {baud:.0f})")

    def close(self) -> None:
        self._flush()
        for fd in (self.master, self._slave):
            try:
                os.close(fd)
            except OSError:
                pass
