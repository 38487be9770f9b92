"""f446: what a peripheral sees of the chip it sits on (a Protocol the Board satisfies).

The peripherals (bus.py's Peripheral and its subclasses, system.py) are typed against this small
interface instead of importing board.py, so the board imports them and nothing imports the board
back: the board is the one place that knows every peripheral.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.devices.f446.events import EventQueue
    from hilbench.devices.f446.rules import RuleChecker


class Chip(Protocol):
    """The board as its peripherals use it: time, rules, the exception model, the C hook's state,
    and the sibling peripherals they are wired to (the clock tree's RCC, GPIO, EXTI, timers)."""

    cycles: int
    rules: "RuleChecker"
    events: "EventQueue"
    nvic: Any          # system.py ExceptionModel
    hook_state: Any    # the C hook's shared state (native.py)
    wires: Any         # the peripheral fast paths in C (native.py Wires)
    rcc: Any
    uc: Any
    bus: Any           # bus.py Bus (the DMA's AHB master reaches the peripherals through it)

    def cycles_now(self) -> int:
        """The clock as the running instruction sees it."""
        ...

    def dma_request(self, source: str) -> bool:
        """A peripheral's DMA request; True if a stream serves it."""
        ...

    def dma_stream_enabled(self, source: str) -> None:
        """A DMA stream selecting `source` was enabled."""
        ...

    def timer_trgo(self, timer: str) -> None:
        """A timer's trigger output pulsed."""
        ...

    def request_reset(self, cause: int, why: str) -> None:
        """A system reset (a watchdog, SYSRESETREQ): `cause` is RCC_CSR's flag bit."""
        ...

    def between_runs(self, action: Any) -> None:
        """Run `action` with the CPU stopped (at the end of the running block)."""
        ...

    def pc_hex(self) -> str:
        """The program counter, for messages."""
        ...
