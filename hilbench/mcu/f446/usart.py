"""f446: USART1/2/6 as the reference manual has them, for what a console needs.

BRR (OVER8 = 0 or 1), the word length and stop bits give the character time. TX: a write to DR
goes to the shift register at once if it is idle (TXE stays 1), else into DR (TXE = 0); TC is
set when the last character is out. RX: a character arriving while RXNE = 1 sets ORE and is
lost; reading SR then DR clears ORE, reading DR clears RXNE. The interrupt line is the OR of
TXEIE & TXE, TCIE & TC, RXNEIE & (RXNE | ORE), IDLEIE & IDLE, PEIE & PE.

Transmission is computed when looked at (a register access, the end of a plant step): the
characters whose stop bit has passed are sent then, in order. The one future event that
matters to the CPU, the interrupt line rising when the character in the shift register is out,
is handed to the C hook, which raises it at its cycle without stopping the CPU.
"""

from __future__ import annotations

from typing import Callable

from hilbench.mcu.f446.bus import Peripheral, Reg
from hilbench.mcu.f446.rules import RuleId

NO_EXPIRY = 0xFFFF_FFFF_FFFF_FFFF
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

    def receive(self, byte: int) -> None:
        """A character's stop bit arrived from the bench."""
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
        self._irq()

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
        if raise_at != self._raise_at:
            self._raise_at = raise_at
            nvic.schedule_raise(self.slot, self.irq if raise_at is not None else -1, raise_at or 0)

    def read_SR(self) -> int:
        if self.catch_up():
            self._irq()
        self.sr_read = True
        self._cache_sr()
        return self.value[0x00]

    def _cache_sr(self) -> None:
        """Until the character in the shift register is out (or for ever if none is), only Python can
        change SR: the C hook answers the next reads itself (a TXE polling loop is then skipped).
        Only once SR was read since the last DR access: a cached read skips `sr_read`."""
        if not self.sr_read:
            return
        wires, slot, sr = self.board.wires, self.slot, self.value[0x00]
        if self._rc is None:
            self._rc = (wires.rc_addr, wires.rc_value, wires.rc_until, wires.rc_value2, wires.rc_until2, wires.rc_gen)
        addr, value, until, value2, until2, gen = self._rc
        addr[slot] = self.base - 0x4000_0000
        value[slot] = sr
        if self.shifting is None:
            until[slot] = until2[slot] = NO_EXPIRY
        elif self.holding is not None:   # then the held character moves on: TXE, for one character time
            until[slot], value2[slot], until2[slot] = self.shift_end, sr | TXE, self.shift_end + self.char_cycles()
        else:                            # then the last character is out: TC
            until[slot], value2[slot], until2[slot] = self.shift_end, sr | TC, NO_EXPIRY
        gen[slot] = wires.gen

    def read_DR(self) -> int:
        sr = self.value[0x00] & ~RXNE
        if self.sr_read:
            sr &= ~(ORE | NF | FE | PE | IDLE)
        self.sr_read = False
        self.value[0x00] = sr
        self._irq()
        return self.rx_data

    def write_SR(self, value: int) -> None:   # rc_w0 for RXNE and TC, others read-only
        self.catch_up()
        self.value[0x00] &= value | ~(RXNE | TC)
        self._irq()

    def write_DR(self, value: int) -> None:
        self.catch_up()
        byte = value & 0x1FF if self.value[0x0C] & M else value & 0xFF
        if self.sr_read:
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
        self.catch_up()
        self.value[0x0C] = value & 0xBFFF
        self._irq()

    def write_BRR(self, value: int) -> None:
        self.value[0x08] = value & 0xFFFF

    def clock_changed(self) -> None:
        pass   # the next character is timed at the new clock
