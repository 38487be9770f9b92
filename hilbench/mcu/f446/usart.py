"""f446: USART1/2/6 as the reference manual has them, for what a console needs.

BRR (OVER8 = 0 or 1), the word length and stop bits give the character time. TX: a write to DR
goes to the shift register at once if it is idle (TXE stays 1), else into DR (TXE = 0); TC is
set when the last character is out. RX: a character arriving while RXNE = 1 sets ORE and is
lost; reading SR then DR clears ORE, reading DR clears RXNE. The interrupt line is the OR of
TXEIE & TXE, TCIE & TC, RXNEIE & (RXNE | ORE), IDLEIE & IDLE, PEIE & PE.
"""

from __future__ import annotations

from typing import Callable

from hilbench.mcu.f446.bus import Peripheral, Reg
from hilbench.mcu.f446.events import Event
from hilbench.mcu.f446.rules import RuleId

PE, FE, NF, ORE, IDLE, RXNE, TC, TXE = (1 << i for i in range(8))
UE, M, PCE, TXEIE, TCIE, RXNEIE, IDLEIE, TE, RE, PEIE = 1 << 13, 1 << 12, 1 << 10, 1 << 7, 1 << 6, 1 << 5, 1 << 4, \
    1 << 3, 1 << 2, 1 << 8


class USART(Peripheral):
    regs = (Reg(0x00, "SR", 0x00C0), Reg(0x04, "DR"), Reg(0x08, "BRR"), Reg(0x0C, "CR1"), Reg(0x10, "CR2"),
            Reg(0x14, "CR3"), Reg(0x18, "GTPR"))

    def __init__(self, board, base: int, name: str, irq: int, apb: int, clock_bit: int) -> None:   # type: ignore[no-untyped-def]
        self.clock = ("APB1ENR" if apb == 1 else "APB2ENR", clock_bit)
        super().__init__(board, base, name)
        self.irq, self.apb = irq, apb
        self.shifting: int | None = None         # byte in the TX shift register
        self.holding: int | None = None          # byte in DR waiting for it
        self.tx_event: Event | None = None
        self.rx_data = 0
        self.sr_read = False                      # SR read since the last DR read (the ORE clear sequence)
        self.on_tx: Callable[[int], None] | None = None
        self.tx_bytes = 0
        self.rx_lost = 0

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

    def _shift(self, byte: int) -> None:
        self.shifting = byte
        self.value[0x00] &= ~TC
        self.tx_event = self.board.events.schedule(self.board.cycles + self.char_cycles(), self._shifted)

    def _shifted(self) -> None:
        byte, self.shifting, self.tx_event = self.shifting, None, None
        if byte is not None:
            self.tx_bytes += 1
            if self.on_tx is not None:
                self.on_tx(byte)
        if self.holding is not None:
            nxt, self.holding = self.holding, None
            self.value[0x00] |= TXE
            self._shift(nxt)
        else:
            self.value[0x00] |= TC
        self._irq()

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

    def _irq(self) -> None:
        sr, cr1 = self.value[0x00], self.value[0x0C]
        line = (cr1 & TXEIE and sr & TXE) or (cr1 & TCIE and sr & TC) or (cr1 & RXNEIE and sr & (RXNE | ORE)) \
            or (cr1 & IDLEIE and sr & IDLE) or (cr1 & PEIE and sr & PE)
        self.board.nvic.set_level(self.irq, bool(line))

    def read_SR(self) -> int:
        self.sr_read = True
        return self.value[0x00]

    def read_DR(self) -> int:
        sr = self.value[0x00] & ~RXNE
        if self.sr_read:
            sr &= ~(ORE | NF | FE | PE | IDLE)
        self.sr_read = False
        self.value[0x00] = sr
        self._irq()
        return self.rx_data

    def write_SR(self, value: int) -> None:   # rc_w0 for RXNE and TC, others read-only
        self.value[0x00] &= value | ~(RXNE | TC)
        self._irq()

    def write_DR(self, value: int) -> None:
        byte = value & 0x1FF if self.value[0x0C] & M else value & 0xFF
        if self.sr_read:
            self.value[0x00] &= ~TC
        if not self.ready(TE):
            self.board.rules.violate(RuleId.USAGE, f"{self.name}_DR written with the transmitter off (CR1.UE/TE or "
                                     f"BRR not set) at PC {self.board.pc_hex()}: nothing is sent")
            return
        if self.shifting is None:
            self._shift(byte)
        else:
            if self.holding is not None:
                self.board.rules.violate(RuleId.USAGE, f"{self.name}_DR written with TXE = 0 at PC "
                                         f"{self.board.pc_hex()}: the previous character is overwritten")
            self.holding = byte
            self.value[0x00] &= ~TXE
        self._irq()

    def write_CR1(self, value: int) -> None:
        self.value[0x0C] = value & 0xBFFF
        self._irq()

    def write_BRR(self, value: int) -> None:
        self.value[0x08] = value & 0xFFFF

    def clock_changed(self) -> None:
        pass   # the next character is timed at the new clock
