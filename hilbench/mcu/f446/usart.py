"""f446: USART1/2/6 as the reference manual has them, for what a console needs.

BRR (OVER8 = 0 or 1), the word length and stop bits give the character time. TX: a write to DR
goes to the shift register at once if it is idle (TXE stays 1), else into DR (TXE = 0); TC is
set when the last character is out. RX: a character arriving while RXNE = 1 sets ORE and is
lost; reading SR then DR clears ORE, reading DR clears RXNE. The interrupt line is the OR of
TXEIE & TXE, TCIE & TC, RXNEIE & (RXNE | ORE), IDLEIE & IDLE, PEIE & PE.

Transmission is computed when looked at (a register access, the end of a plant step): the
characters whose stop bit has passed are sent then, in order. The one future event that
matters to the CPU, the interrupt line rising when the character in the shift register is out,
is handed to the C hook, which raises it at its cycle without stopping the CPU. Characters that
another emulated chip sends (`receive_at`, the wired rig) are taken in the same way, when looked
at, with the RXNE interrupt raised by the C hook at their stop bit.
"""

from __future__ import annotations

import itertools
from collections import deque
from typing import Callable

from hilbench.mcu.f446.bus import Peripheral, Reg
from hilbench.mcu.f446.rules import RuleId

NO_EXPIRY = 0xFFFF_FFFF_FFFF_FFFF
RC_STAGES = 4   # native.RC_STAGES
PE, FE, NF, ORE, IDLE, RXNE, TC, TXE = (1 << i for i in range(8))
UE, M, PCE, TXEIE, TCIE, RXNEIE, IDLEIE, TE, RE, PEIE = 1 << 13, 1 << 12, 1 << 10, 1 << 7, 1 << 6, 1 << 5, 1 << 4, \
    1 << 3, 1 << 2, 1 << 8


class USART(Peripheral):
    regs = (Reg(0x00, "SR", 0x00C0), Reg(0x04, "DR"), Reg(0x08, "BRR"), Reg(0x0C, "CR1"), Reg(0x10, "CR2"),
            Reg(0x14, "CR3"), Reg(0x18, "GTPR"))

    def __init__(self, board, base: int, name: str, irq: int, apb: int, clock_bit: int,   # type: ignore[no-untyped-def]
                 slot: int) -> None:
        self.clock = ("APB1ENR" if apb == 1 else "APB2ENR", clock_bit)
        super().__init__(board, base, name)
        self.irq, self.apb, self.slot = irq, apb, slot
        self.shifting: int | None = None         # byte in the TX shift register
        self.shift_end = 0                       # cycle its stop bit ends
        self.holding: int | None = None          # byte in DR waiting for it
        self._raise_at: int | None = None
        self._char_key: tuple[object, ...] = ()
        self._char = 0
        self.rx_data = 0
        self.sr_read = False                      # SR read since the last DR read (the ORE clear sequence)
        self.on_tx: Callable[[int], None] | None = None
        self.tx_bytes = 0
        self.rx_lost = 0
        self.rx_queue: deque[tuple[int, int]] = deque()   # (cycle, byte) on the way in (receive_at)
        self._rc_used = RC_STAGES - 1
        self._rc_seen = None
        self._rc: tuple | None = None   # type: ignore[type-arg]   # the C read cache's arrays (native.Wires)

    # -- timing --

    def baud(self) -> float:
        tree = self.board.rcc.tree
        pclk = tree.pclk1_hz if self.apb == 1 else tree.pclk2_hz
        brr = self.value[0x08] & 0xFFFF
        if self.value[0x0C] >> 15 & 1:   # OVER8
            div = (brr >> 4) * 8 + (brr & 7)
        else:
            div = brr
        return pclk / div if div else 0.0

    def char_cycles(self) -> int:
        key = (self.value[0x08], self.value[0x0C], self.value[0x10], self.board.rcc.tree)
        if key != self._char_key:
            self._char_key, self._char = key, self._char_time()
        return self._char

    def _char_time(self) -> int:
        baud = self.baud()
        if baud <= 0:
            return 0
        stop = {0: 1.0, 1: 0.5, 2: 2.0, 3: 1.5}[self.value[0x10] >> 12 & 3]
        bits = 1 + (9 if self.value[0x0C] & M else 8) + stop
        return max(1, round(bits * self.board.rcc.tree.hclk_hz / baud))

    def ready(self, direction: int) -> bool:
        cr1 = self.value[0x0C]
        return bool(cr1 & UE and cr1 & direction) and self.value[0x08] != 0

    # -- TX --

    def _shift(self, byte: int, start: int) -> None:
        self.shifting = byte
        self.shift_end = start + self.char_cycles()
        self.value[0x00] &= ~TC

    def catch_up(self) -> bool:
        """Send the characters whose stop bit has passed by now; True if any was."""
        if self.shifting is None or self.shift_end > self.board.hook_state.cycles:
            return False
        st = self.board.hook_state
        now = st.cycles
        while self.shifting is not None and self.shift_end <= now:
            byte, self.shifting = self.shifting, None
            self.tx_bytes += 1
            if self.on_tx is not None:
                # The listener sees the virtual time the byte's stop bit ended, not when it was looked at.
                st.cycles = self.shift_end
                try:
                    self.on_tx(byte)
                finally:
                    st.cycles = now
            if self.holding is not None:
                nxt, self.holding = self.holding, None
                self.value[0x00] |= TXE
                self._shift(nxt, self.shift_end)
            else:
                self.value[0x00] |= TC
        return True

    # -- RX (the bench side) --

    def receive_at(self, cycle: int, byte: int) -> None:
        """A character whose stop bit arrives at `cycle` (now or later; after the ones already on
        the way): taken in when the firmware looks (a register access, the end of a run), and its
        RXNE interrupt raised by the C hook at its cycle, so the CPU does not stop for it."""
        self.rx_queue.append((cycle, byte))
        wires = self.board.wires
        wires.rc_gen[self.slot] = wires.gen - 1   # the cached SR's timeline did not know of it
        if len(self.rx_queue) == 1:   # the first on the way: the line rises at its cycle
            self._irq()

    def rx_catch_up(self) -> bool:
        """Take in the characters on the way whose stop bit has passed; True if any was."""
        queue = self.rx_queue
        if not queue or queue[0][0] > self.board.hook_state.cycles:
            return False
        now = self.board.hook_state.cycles
        while queue and queue[0][0] <= now:
            self._arrive(queue.popleft()[1])
        self._irq()
        return True

    def receive(self, byte: int) -> None:
        """A character's stop bit arrived from the bench."""
        self._arrive(byte)
        self._irq()

    def _arrive(self, byte: int) -> None:
        if not self.ready(RE):
            self.rx_lost += 1
            self.board.rules.violate(RuleId.USAGE, f"{self.name}: a character arrived with the receiver off "
                                     "(CR1.UE/RE or BRR not set): lost")
            return
        sr = self.value[0x00]
        if sr & RXNE:
            self.value[0x00] = sr | ORE   # the new character is lost
            self.rx_lost += 1
        else:
            self.rx_data = byte
            self.value[0x00] = sr | RXNE

    # -- registers --

    @staticmethod
    def _line(sr: int, cr1: int) -> bool:
        return bool((cr1 & TXEIE and sr & TXE) or (cr1 & TCIE and sr & TC) or (cr1 & RXNEIE and sr & (RXNE | ORE))
                    or (cr1 & IDLEIE and sr & IDLE) or (cr1 & PEIE and sr & PE))

    def _irq(self) -> None:
        sr, cr1 = self.value[0x00], self.value[0x0C]
        line = self._line(sr, cr1)
        nvic = self.board.nvic
        nvic.set_level(self.irq, line)
        raise_at = None
        if not line and self.shifting is not None:
            # When the shift register empties: TXE if a character waits in DR (it moves on), and
            # TC once that one is out too; TC at once if none waits.
            if self.holding is not None:
                after = sr | TXE
                if self._line(after, cr1):
                    raise_at = self.shift_end
                elif self._line(after | TC, cr1):
                    raise_at = self.shift_end + self.char_cycles()
            elif self._line(sr | TC, cr1):
                raise_at = self.shift_end
        if not line and self.rx_queue and self._line(sr | RXNE, cr1):
            arrives = self.rx_queue[0][0]   # the next character on the way from the wire
            raise_at = arrives if raise_at is None else min(raise_at, arrives)
        if raise_at != self._raise_at:
            self._raise_at = raise_at
            nvic.schedule_raise(self.slot, self.irq if raise_at is not None else -1, raise_at or 0)

    def read_SR(self) -> int:
        self.rx_catch_up()
        if self.catch_up():
            self._irq()
        self.sr_read = True
        self._cache_sr()
        return self.value[0x00]

    def _cache_sr(self) -> None:
        """Hand SR's timeline to the C read cache: only Python (an access, an event) changes SR
        otherwise, and what time changes is known now: TXE when the held character moves on, TC
        when the last is out, RXNE (then ORE) when the characters on the way arrive. A TXE or RXNE
        polling loop is then skipped to the change, and an interrupt handler's SR read costs no
        Python call. A cached read marks SR as read (`rc_seen`), as the ORE/TC clear sequence needs."""
        wires, slot = self.board.wires, self.slot
        if self._rc is None:
            self._rc = (wires.rc_addr, wires.rc_value[slot], wires.rc_until[slot], wires.rc_gen)
            self._rc[0][slot] = self.base - 0x4000_0000
        _, values, untils, gen = self._rc
        sr = self.value[0x00]
        queue = self.rx_queue
        if self.shifting is None and not queue:   # the common case: nothing on the way
            values[0], untils[0] = sr, NO_EXPIRY
            used = 0
        else:
            changes: list[tuple[int, int]] = []
            if self.shifting is not None:
                if self.holding is not None:
                    changes += [(self.shift_end, TXE), (self.shift_end + self.char_cycles(), TC)]
                else:
                    changes.append((self.shift_end, TC))
            if queue:   # 0: a character arrives (the ones not listed all come after these)
                changes += [(cycle, 0) for cycle, _ in itertools.islice(queue, RC_STAGES)]
                changes.sort(key=lambda change: change[0])
            used = min(len(changes), RC_STAGES - 1)
            for stage in range(used):
                cycle, flag = changes[stage]
                values[stage], untils[stage] = sr, cycle
                sr |= flag if flag else (ORE if sr & RXNE else RXNE)
            values[used], untils[used] = sr, changes[used][0] if len(changes) > used else NO_EXPIRY
        for i in range(used + 1, self._rc_used + 1):
            untils[i] = 0
        self._rc_used = used
        gen[slot] = wires.gen

    def _seen(self) -> bool:
        """SR was read since the last DR access (by Python, or answered by the C read cache)."""
        if self._rc_seen is None:
            self._rc_seen = self.board.wires.rc_seen
        seen = self._rc_seen
        if seen[self.slot]:
            seen[self.slot] = 0
            self.sr_read = True
        return self.sr_read

    def read_DR(self) -> int:
        self.rx_catch_up()
        sr = self.value[0x00] & ~RXNE
        if self._seen():
            sr &= ~(ORE | NF | FE | PE | IDLE)
        self.sr_read = False
        self.value[0x00] = sr
        self._irq()
        self._cache_sr()
        return self.rx_data

    def write_SR(self, value: int) -> None:   # rc_w0 for RXNE and TC, others read-only
        self.rx_catch_up()
        self.catch_up()
        self.value[0x00] &= value | ~(RXNE | TC)
        self._irq()

    def write_DR(self, value: int) -> None:
        self.catch_up()
        byte = value & 0x1FF if self.value[0x0C] & M else value & 0xFF
        if self._seen():
            self.value[0x00] &= ~TC
        if not self.ready(TE):
            self.board.rules.violate(RuleId.USAGE, f"{self.name}_DR written with the transmitter off (CR1.UE/TE or "
                                     f"BRR not set) at PC {self.board.pc_hex()}: nothing is sent")
            return
        if self.shifting is None:
            self._shift(byte, self.board.cycles)
        else:
            if self.holding is not None:
                self.board.rules.violate(RuleId.USAGE, f"{self.name}_DR written with TXE = 0 at PC "
                                         f"{self.board.pc_hex()}: the previous character is overwritten")
            self.holding = byte
            self.value[0x00] &= ~TXE
        self._irq()
        self._cache_sr()   # the TXE poll for the next character reads it

    def write_CR1(self, value: int) -> None:
        self.rx_catch_up()
        self.catch_up()
        self.value[0x0C] = value & 0xBFFF
        self._irq()

    def write_BRR(self, value: int) -> None:
        self.value[0x08] = value & 0xFFFF

    def clock_changed(self) -> None:
        pass   # the next character is timed at the new clock
