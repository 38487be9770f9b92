"""f446: the task as the chip shows it, and the firmware's own console lines beside it.

A task tick is a write to the DAC channel on `f446.dac_pin` at least half a period
(`controller.T` / 2) after the previous tick, from the trigger's falling edge on: the handout's
task emits the stored control action first, so its DAC write marks the start of every period
whatever the firmware prints (a HAL or RTOS firmware, its own words, or none). Other DAC writes
within the same half period belong to that tick. The tick's compute time is the CPU's busy cycles
from that write until the core next sleeps (WFI, WFE, sleep-on-exit) or idles (a busy wait the
board skips: an RTOS idle loop, `HAL_Delay`), interrupts in between included; a tick whose core
never idled before the next one began was busy the whole period. The console lines are parsed with
the parser a rig's board console uses (hilbench/devices/console_lines.py); a line that matches is the
firmware's own figure for the tick whose window [its DAC write, the next one) it completed in.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from hilbench.devices.console_lines import LineBuffer, TelemetryParser

__all__ = ["ChipTick", "ConsoleLine", "LineBuffer", "TaskObserver", "TelemetryParser"]

CONSOLE_LINES_KEPT = 100_000   # console lines a run keeps for its recording and messages (the oldest go)


@dataclass
class ChipTick:
    number: int                   # 1 = the first tick after the trigger
    start_cycle: int              # the DAC write that began it
    busy_cycles: int | None = None   # until the core slept or idled; None: not yet
    idled: bool = True            # False: the core did not idle before the next tick began


@dataclass(frozen=True)
class ConsoleLine:
    start_cycle: int   # its first character's stop bit
    end_cycle: int     # the line's end (CR or LF)
    text: str          # "> ..." for a line the bench typed
    typed: bool = False   # the bench typed it (its command), not the firmware


class TaskObserver:
    """Task ticks from the DAC writes, and their busy time from the core's first sleep or idle."""

    def __init__(self, hook_state: object) -> None:
        self.st = hook_state               # the C hook's hb_state: idle_at
        self.origin: int | None = None     # cycle of the trigger's falling edge
        self.current: ChipTick | None = None
        self.closed: deque[ChipTick] = deque()
        self.count = 0
        self.never_idled = 0
        self.half_period_cycles = 0

    def start(self, origin_cycle: int, period_cycles: int) -> None:
        self.origin = origin_cycle
        self.half_period_cycles = max(1, period_cycles // 2)

    def dac_written(self, cycle: int) -> None:
        if self.origin is None or cycle < self.origin:
            return
        cur = self.current
        if cur is not None and cycle - cur.start_cycle < self.half_period_cycles:
            return   # the same tick's writes
        if cur is not None:
            self._close(cur, cycle)
        self.count += 1
        self.current = ChipTick(self.count, cycle)
        self.st.idle_at = 0   # type: ignore[attr-defined]

    def settle(self) -> None:
        """The current tick's busy time, once the core has slept or idled."""
        cur = self.current
        if cur is not None and cur.busy_cycles is None:
            idle = int(self.st.idle_at)   # type: ignore[attr-defined]
            if idle:
                cur.busy_cycles = max(0, idle - cur.start_cycle)

    def _close(self, tick: ChipTick, next_start: int) -> None:
        self.settle()
        if tick.busy_cycles is None:
            tick.busy_cycles = next_start - tick.start_cycle
            tick.idled = False
            self.never_idled += 1
        self.closed.append(tick)

    def finish(self, now_cycle: int) -> None:
        """The run's end: the current tick is closed as far as it got. Its DAC write happened, so it
        counts; a core still busy at the end (a blocking printf of the last period still sending)
        gives its busy time up to the end, the most the run saw (not a tick that never idled: no
        next tick began)."""
        cur = self.current
        if cur is not None:
            self.settle()
            if cur.busy_cycles is None:
                cur.busy_cycles = max(0, now_cycle - cur.start_cycle)
            self.closed.append(cur)
            self.current = None
