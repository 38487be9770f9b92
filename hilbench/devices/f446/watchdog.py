"""f446: the independent and the window watchdogs (RM0390 chapters 19 and 20).

IWDG: KR 0xCCCC starts it (and the LSI, RCC_CSR.LSION, as the chip does), 0xAAAA reloads the
counter from RLR, 0x5555 unlocks PR and RLR (any other key locks them again). The 12-bit
counter counts down at LSI (32 kHz) / 4 * 2^PR; at 0 the chip resets (RCC_CSR.IWDGRSTF). PR and
RLR take effect at once (SR.PVU and RVU read 0: the 5 LSI-cycle update is not timed). Once
started nothing stops it but a reset.

WWDG: CR.WDGA starts it (only a reset stops it), its 7-bit counter T counts down at PCLK1 / 4096
/ 2^WDGTB; the chip resets (RCC_CSR.WWDGRSTF) when T6 falls (T goes from 0x40 to 0x3F) or when CR
is written while T > W (CFR's window, "too early"). CFR.EWI raises the early-wakeup interrupt
(SR.EWIF, IRQ 0) when T reaches 0x40; writing 0 to SR clears it.
"""

from __future__ import annotations

import math

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.events import Event
from hilbench.devices.f446.platform import IRQ, LSI_HZ
from hilbench.devices.f446.rules import RuleId


class ResetCause:
    """RCC_CSR's reset flag (bit) of each cause; PINRSTF (26) is set with every one of them, as the
    F4 drives NRST low for an internal reset."""
    SOFTWARE, IWDG, WWDG = 28, 29, 30


class IWDG(Peripheral):
    name = "IWDG"
    regs = (Reg(0x00, "KR"), Reg(0x04, "PR"), Reg(0x08, "RLR", 0xFFF), Reg(0x0C, "SR"))

    def __init__(self, board, base: int) -> None:   # type: ignore[no-untyped-def]
        super().__init__(board, base)
        self.running = False
        self._unlocked = False
        self._expiry: Event | None = None
        self._reloaded_at = 0

    def _period_cycles(self) -> int:
        div = 4 << min(self.value[0x04] & 7, 6)
        return round((self.value[0x08] + 1) * div / LSI_HZ * self.board.rcc.tree.hclk_hz)

    def _arm(self) -> None:
        if self._expiry is not None:
            self._expiry.cancel()
        self._reloaded_at = self.board.cycles
        self._expiry = self.board.events.schedule(self.board.cycles + self._period_cycles(), self._expired)

    def _expired(self) -> None:
        self._expiry = None
        self.board.request_reset(ResetCause.IWDG, "the independent watchdog (IWDG) counted down to 0")

    def clock_changed(self) -> None:
        """HCLK changed: the counter keeps counting LSI periods from its last reload."""
        if self.running:
            self._arm()

    def write_KR(self, value: int) -> None:
        key = value & 0xFFFF
        if key == 0xCCCC:
            rcc = self.board.rcc
            rcc.value[0x74] |= 3   # the IWDG starts the LSI
            self.running = True
            self._arm()
        elif key == 0xAAAA:
            if self.running:
                self._arm()
        self._unlocked = key == 0x5555

    def read_KR(self) -> int:
        return 0

    def _locked_write(self, offset: int, name: str, value: int, mask: int) -> None:
        if not self._unlocked:
            self.board.rules.violate(RuleId.USAGE, f"IWDG_{name} written without the 0x5555 key in IWDG_KR at PC "
                                     f"{self.board.pc_hex()}: the chip ignores it")
            return
        self.value[offset] = value & mask

    def write_PR(self, value: int) -> None:
        self._locked_write(0x04, "PR", value, 7)

    def write_RLR(self, value: int) -> None:
        self._locked_write(0x08, "RLR", value, 0xFFF)

    def write_SR(self, value: int) -> None:
        pass   # read-only


class WWDG(Peripheral):
    name = "WWDG"
    clock = ("APB1ENR", 11)
    regs = (Reg(0x00, "CR", 0x7F), Reg(0x04, "CFR", 0x7F), Reg(0x08, "SR"))

    def __init__(self, board, base: int) -> None:   # type: ignore[no-untyped-def]
        super().__init__(board, base)
        self.running = False
        self._set_at = 0                 # the cycle T was written
        self._event: Event | None = None

    def _tick_cycles(self) -> float:
        tree = self.board.rcc.tree
        return 4096 * (1 << (self.value[0x04] >> 7 & 3)) * tree.hclk_hz / tree.pclk1_hz

    def counter(self) -> int:
        t = self.value[0x00] & 0x7F
        if not self.running:
            return t
        return max(0, t - int((self.board.cycles - self._set_at) / self._tick_cycles()))

    def _schedule(self) -> None:
        if self._event is not None:
            self._event.cancel()
        self._event = None
        if not self.running:
            return
        t = self.value[0x00] & 0x7F
        ticks = t - 0x40 if t > 0x40 and self.value[0x04] >> 9 & 1 else t - 0x3F
        if ticks <= 0:
            ticks = max(1, t - 0x3F)
        at = self._set_at + math.ceil(ticks * self._tick_cycles())
        self._event = self.board.events.schedule(max(at, self.board.cycles), self._due)

    def _due(self) -> None:
        self._event = None
        t = self.counter()
        if t <= 0x3F:
            self.board.request_reset(ResetCause.WWDG, "the window watchdog (WWDG) counter fell below 0x40 (T6 = 0)")
            return
        if t == 0x40 and self.value[0x04] >> 9 & 1 and not self.value[0x08] & 1:
            self.value[0x08] |= 1
            self.board.nvic.set_level(IRQ["WWDG"], True)
        self._schedule_reset_only()

    def _schedule_reset_only(self) -> None:
        at = self._set_at + math.ceil(((self.value[0x00] & 0x7F) - 0x3F) * self._tick_cycles())
        self._event = self.board.events.schedule(max(at, self.board.cycles), self._due)

    def read_CR(self) -> int:
        return (self.value[0x00] & 0x80) | self.counter()

    def write_CR(self, value: int) -> None:
        t = self.counter()
        window = self.value[0x04] & 0x7F
        if self.running and t > window:
            self.board.request_reset(ResetCause.WWDG, f"WWDG_CR written with the counter at {t:#x}, above the "
                                     f"window {window:#x} (refreshed too early)")
            return
        self.running = self.running or bool(value & 0x80)
        self.value[0x00] = (value & 0x7F) | (0x80 if self.running else 0)
        self._set_at = self.board.cycles
        self._schedule()

    def write_CFR(self, value: int) -> None:
        self.value[0x04] = value & 0x3FF
        self._schedule()

    def write_SR(self, value: int) -> None:
        self.value[0x08] &= value & 1
        if not self.value[0x08] & 1:
            self.board.nvic.set_level(IRQ["WWDG"], False)

    def clock_changed(self) -> None:
        if self.running:
            t = self.counter()
            self.value[0x00] = 0x80 | t
            self._set_at = self.board.cycles
            self._schedule()
