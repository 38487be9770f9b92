"""f446: USART1/2/3/6 and UART4/5 as the reference manual has them, for what a console needs.

BRR (OVER8 = 0 or 1), the word length and stop bits give the character time. TX: a write to DR
goes to the shift register at once if it is idle (TXE stays 1), else into DR (TXE = 0); TC is
set when the last character is out. RX: a character arriving while RXNE = 1 sets ORE and is
lost; reading SR then DR clears ORE, reading DR clears RXNE. IDLE (RM0390 27.6.1) is set when
the line stays idle for one character time after a received character's stop bit (the next
character's start bit not begun by then), armed again only by the next character, and cleared by
reading SR then DR: `HAL_UARTEx_ReceiveToIdle_IT` returns a line with it. The interrupt line is the OR of
TXEIE & TXE, TCIE & TC, RXNEIE & (RXNE | ORE), IDLEIE & IDLE, PEIE & PE.

Transmission is computed when looked at (a register access, the end of a plant step): the
characters whose stop bit has passed are sent then, in order. The one future event that
matters to the CPU, the interrupt line rising when the character in the shift register is out,
is handed to the C hook, which raises it at its cycle without stopping the CPU. Characters that
another emulated chip sends (`receive_at`, the wired rig) are taken in the same way, when looked
at, with the RXNE interrupt raised by the C hook at their stop bit.

While its configuration is steady (clocked; UE, TE and RE set; BRR set) the model hands its
character path over to the C hook (native/f446hooks.c hb_usart: every register read, SR and DR
word writes and CR1 writes that change only interrupt enables, the characters on the way in and
the ones sent, the same state and rules as
here), so a character costs no Python call: `hand_over` after a Python access, `take_back`
before every other one (and an RCC write, a clock change). The characters sent are handed to
`on_tx` after the CPU run with the virtual time of their stop bit (`drain_tx`), as here.
"""

from __future__ import annotations

import ctypes
import itertools
from collections import deque
from typing import Callable

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.native import library
from hilbench.devices.f446.rules import RuleId

NO_EXPIRY = 0xFFFF_FFFF_FFFF_FFFF
RC_STAGES = 4   # native.RC_STAGES
PE, FE, NF, ORE, IDLE, RXNE, TC, TXE = (1 << i for i in range(8))
DMAT, DMAR = 1 << 7, 1 << 6   # CR3
UE, M, PCE, TXEIE, TCIE, RXNEIE, IDLEIE, TE, RE, PEIE = 1 << 13, 1 << 12, 1 << 10, 1 << 7, 1 << 6, 1 << 5, 1 << 4, \
    1 << 3, 1 << 2, 1 << 8


class _Registers(dict):   # type: ignore[type-arg]
    """A USART's register values: SR (offset 0) is the C hook's while it has the character path,
    so looking at it or changing any register takes the path back first."""

    def __init__(self, usart: "USART", values: dict[int, int]) -> None:
        super().__init__(values)
        self.usart = usart

    def __getitem__(self, offset: int) -> int:
        if offset == 0 and self.usart.handed:
            self.usart.take_back()
        return dict.__getitem__(self, offset)

    def __setitem__(self, offset: int, value: int) -> None:
        if self.usart.handed:
            self.usart.take_back()
        dict.__setitem__(self, offset, value)


class USART(Peripheral):
    regs = (Reg(0x00, "SR", 0x00C0), Reg(0x04, "DR"), Reg(0x08, "BRR"), Reg(0x0C, "CR1"), Reg(0x10, "CR2"),
            Reg(0x14, "CR3"), Reg(0x18, "GTPR"))

    def __init__(self, board, base: int, name: str, irq: int, apb: int, clock_bit: int,   # type: ignore[no-untyped-def]
                 slot: int | None) -> None:
        """`slot`: the C hook's fast-path slot (0-2: its character path, read cache and interrupt
        raise), or None: a USART run wholly in Python, its interrupt line raised by an event."""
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
        self.idle_at: int | None = None          # cycle IDLE rises (an idle frame after the last character)
        self.sr_read = False                      # SR read since the last DR read (the ORE clear sequence)
        self.on_tx: Callable[[int], None] | None = None
        # Instead of on_tx for the characters the C hook sent: a listener that needs no times gets
        # them as one block (the same effect as on_tx for each, in order).
        self.on_tx_block: Callable[[bytes], None] | None = None
        self.tx_bytes = 0
        self.rx_lost = 0
        self._overwrites_seen = 0
        self.rx_queue: deque[tuple[int, int]] = deque()   # (cycle, byte) on the way in (receive_at)
        self._rc_used = RC_STAGES - 1
        self._rc_seen = None
        self._rc: tuple | None = None   # type: ignore[type-arg]   # the C read cache's arrays (native.Wires)
        self.handed = False                       # the C hook owns the state (hand_over / take_back)
        self.value = _Registers(self, self.value)
        self._us = board.wires.us[slot] if slot is not None else None
        self._line_event = None                   # slot None: the event that raises the line
        self._lib = library()
        self._tx_at = (ctypes.c_uint64 * 256)()
        self._tx_byte = (ctypes.c_uint8 * 256)()
        self._dma_tx_asked = False               # a TX request (TXE with DMAT) is with the DMA
        self._dma_tx_wake = None                 # the event at the shift register's end while DMAT waits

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
        if self.handed:
            self.take_back()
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
        if self.handed and byte <= 0xFF:
            self.receive_block(cycle, 0, bytes((byte,)))
            return
        self.take_back()
        self._receive_one(cycle, byte)

    def receive_block(self, first_cycle: int, step_cycles: int, data: bytes) -> None:
        """Characters on the way: character i's stop bit at first_cycle + i * step_cycles (as
        `receive_at` for each, in one call to the C hook when it has the character path)."""
        if self.handed:
            if self._lib.hb_usart_receive(self.board.nvic._st, self.slot, first_cycle, step_cycles, data,
                                          len(data)) >= 0:
                return
            self.take_back()   # the C queue is full: on in Python
        for i, byte in enumerate(data):
            self._receive_one(first_cycle + i * step_cycles, byte)

    def _receive_one(self, cycle: int, byte: int) -> None:
        self.rx_queue.append((cycle, byte))
        if self.value[0x14] & DMAR:
            self.board.events.schedule(cycle, self._dma_rx_due)
        wires = self.board.wires
        if self.slot is not None:
            wires.rc_gen[self.slot] = wires.gen - 1   # the cached SR's timeline did not know of it
        if len(self.rx_queue) == 1:   # the first on the way: the line rises at its cycle
            self._irq()

    def rx_catch_up(self) -> bool:
        """Take in the characters on the way whose stop bit has passed; True if any was."""
        if self.handed:
            self.take_back()
        queue = self.rx_queue
        if (not queue or queue[0][0] > self.board.hook_state.cycles) and (
                self.idle_at is None or self.idle_at > self.board.hook_state.cycles):
            return False
        now = self.board.hook_state.cycles
        while queue and queue[0][0] <= now:
            cycle, byte = queue.popleft()
            self._arrive(byte, cycle)
        self._idle_check(now)
        self._irq()
        return True

    def _idle_free(self, idle_at: int) -> bool:
        """No character on the way starts before the idle frame ending at `idle_at` is complete."""
        return not self.rx_queue or self.rx_queue[0][0] >= idle_at + self.char_cycles()

    def _idle_check(self, now: int) -> bool:
        """IDLE rises if its idle frame has passed by `now`; True if it did."""
        if self.idle_at is not None and self.idle_at <= now and self._idle_free(self.idle_at):
            self.value[0x00] |= IDLE
            self.idle_at = None
            return True
        return False

    def receive(self, byte: int) -> None:
        """A character's stop bit arrived from the bench."""
        self.take_back()
        self._idle_check(self.board.hook_state.cycles)
        self._arrive(byte, self.board.hook_state.cycles)
        self._irq()

    def _arrive(self, byte: int, cycle: int) -> None:
        if not self.ready(RE):
            self.rx_lost += 1
            self.board.rules.violate(RuleId.USAGE, f"{self.name}: a character arrived with the receiver off "
                                     "(CR1.UE/RE or BRR not set): lost")
            return
        char = self.char_cycles()
        if self.idle_at is not None and self.idle_at + char <= cycle:
            self.value[0x00] |= IDLE      # the line was idle a whole frame before this start bit
        self.idle_at = cycle + char
        sr = self.value[0x00]
        if sr & RXNE:
            self.value[0x00] = sr | ORE   # the new character is lost
            self.rx_lost += 1
        else:
            self.rx_data = byte
            self.value[0x00] = sr | RXNE

    # -- the C hook's character path --

    def hand_over(self) -> None:
        """Give the character path to the C hook if the configuration is steady."""
        board = self.board
        if self.handed or self.slot is None or not board.fast_usarts or not self.clocked():
            return
        if not (self.ready(RE) and self.ready(TE)):
            return
        if dict.__getitem__(self.value, 0x14) & (DMAT | DMAR):
            return   # its DMA requests are paced in Python, character by character
        char = self.char_cycles()
        if char <= 0:
            return
        self._seen()   # a cached SR read marks SR read
        u = self._us
        u.base, u.irq = self.base - 0x4000_0000, self.irq
        u.sr, u.cr1, u.rx_data, u.sr_read = self.value[0x00], self.value[0x0C], self.rx_data, int(self.sr_read)
        value = self.value
        u.brr, u.cr2, u.cr3, u.gtpr = value[0x08], value[0x10], value[0x14], value[0x18]
        u.data_mask = 0x1FF if self.value[0x0C] & M else 0xFF
        u.shifting = -1 if self.shifting is None else self.shifting
        u.holding = -1 if self.holding is None else self.holding
        u.shift_end, u.char_cycles = self.shift_end, char
        u.has_raise, u.raise_at = int(self._raise_at is not None), self._raise_at or 0
        u.idle_at = self.idle_at or 0
        u.tx_bytes, u.rx_lost = self.tx_bytes, self.rx_lost
        u.overwrites, u.overwrite_pc, self._overwrites_seen = 0, 0, 0
        u.rx_head = u.rx_tail = u.tx_head = u.tx_tail = 0
        queue = self.rx_queue
        if len(queue) > len(u.rx_at) - 64:
            return
        for i, (cycle, byte) in enumerate(queue):
            u.rx_at[i], u.rx_byte[i] = cycle, byte
        u.rx_head = len(queue)
        queue.clear()
        u.handed = 1
        self.handed = True

    def take_back(self) -> None:
        """The C hook's state back into the model (the characters it sent handed on first)."""
        if not self.handed:
            return
        self.drain_tx()
        u = self._us
        u.handed = 0
        self.handed = False
        self.value[0x00], self.rx_data, self.sr_read = u.sr, u.rx_data, bool(u.sr_read)
        dict.__setitem__(self.value, 0x0C, u.cr1)   # its interrupt enables may have changed in C
        self.shifting = None if u.shifting < 0 else u.shifting
        self.holding = None if u.holding < 0 else u.holding
        self.shift_end = u.shift_end
        self._raise_at = u.raise_at if u.has_raise else None
        self.idle_at = u.idle_at or None
        self.tx_bytes, self.rx_lost = u.tx_bytes, u.rx_lost
        ring = len(u.rx_at)
        self.rx_queue.extend((u.rx_at[i % ring], u.rx_byte[i % ring]) for i in range(u.rx_tail, u.rx_head))

    def _report_overwrites(self) -> None:
        """The DR writes with TXE = 0 the C hook counted: one rule warning (at the first one's PC) with the count."""
        u = self._us
        n = u.overwrites - self._overwrites_seen
        if n <= 0:
            return
        self._overwrites_seen = u.overwrites
        pc, u.overwrite_pc = u.overwrite_pc, 0
        self.board.rules.violate(RuleId.USAGE, f"{self.name}_DR written with TXE = 0 at PC {pc:#010x} "
                                 f"({self.board.image.function_at(pc)}): the previous character is overwritten",
                                 count=n)

    def drain_tx(self) -> None:
        """Hand the characters the C hook sent to `on_tx`, each at the virtual time its stop bit ended."""
        u = self._us
        if u is None:
            return
        if u.overwrites != self._overwrites_seen:
            self._report_overwrites()
        if u.tx_head == u.tx_tail:
            return
        st = self.board.hook_state
        now = st.cycles
        on_tx = self.on_tx
        try:
            while True:
                n = self._lib.hb_usart_tx_take(self.board.nvic._st, self.slot, self._tx_at, self._tx_byte, 256)
                if n <= 0:
                    break
                if self.on_tx_block is not None:
                    self.on_tx_block(ctypes.string_at(self._tx_byte, n))
                elif on_tx is not None:
                    at, data = self._tx_at, self._tx_byte
                    for i in range(n):
                        st.cycles = at[i]
                        on_tx(data[i])
        finally:
            st.cycles = now

    def settle(self) -> None:
        """The end of a CPU run: the characters that arrived and the ones sent by now."""
        if self.handed:
            self._lib.hb_usart_settle(self.board.nvic._st, self.slot)
            self.drain_tx()
            if self._us.overwrites != self._overwrites_seen:
                self._report_overwrites()
            return
        if self.rx_queue or self.idle_at is not None:
            self.rx_catch_up()
        if self.shifting is not None:
            self.catch_up()

    def bus_read(self, offset: int, size: int) -> int:
        self.take_back()
        value = super().bus_read(offset, size)
        self.hand_over()
        return value

    def bus_write(self, offset: int, size: int, value: int) -> None:
        self.take_back()
        super().bus_write(offset, size, value)
        self.hand_over()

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
        idle = self.idle_at
        if not line and idle is not None and not sr & IDLE and self._line(sr | IDLE, cr1) and self._idle_free(idle):
            raise_at = idle if raise_at is None else min(raise_at, idle)
        if raise_at != self._raise_at:
            self._raise_at = raise_at
            if self.slot is not None:
                nvic.schedule_raise(self.slot, self.irq if raise_at is not None else -1, raise_at or 0)
            else:
                if self._line_event is not None:
                    self._line_event.cancel()
                self._line_event = None if raise_at is None else self.board.events.schedule(raise_at, self._line_due)

    def _line_due(self) -> None:
        """A Python-only USART's line rises now (the character out, one arrived, the idle frame)."""
        self._line_event = None
        self._raise_at = None
        self.rx_catch_up()
        self.catch_up()
        self._irq()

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
        if slot is None:
            return
        if self._rc is None:
            self._rc = (wires.rc_addr, wires.rc_value[slot], wires.rc_until[slot], wires.rc_gen)
            self._rc[0][slot] = self.base - 0x4000_0000
        _, values, untils, gen = self._rc
        sr = self.value[0x00]
        queue = self.rx_queue
        if self.shifting is None and not queue and self.idle_at is None:   # the common case: nothing on the way
            values[0], untils[0] = sr, NO_EXPIRY
            used = 0
        else:
            changes: list[tuple[int, int]] = []
            if self.shifting is not None:
                if self.holding is not None:
                    changes += [(self.shift_end, TXE), (self.shift_end + self.char_cycles(), TC)]
                else:
                    changes.append((self.shift_end, TC))
            # 0: a character arrives (the ones not listed all come after these); IDLE after an idle frame
            idle, char = self.idle_at, self.char_cycles()
            for cycle, _ in itertools.islice(queue, RC_STAGES):
                if idle is not None and idle + char <= cycle:
                    changes.append((idle, IDLE))
                changes.append((cycle, 0))
                idle = cycle + char
            if idle is not None and len(queue) <= RC_STAGES:
                changes.append((idle, IDLE))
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
        if self.slot is None:
            return self.sr_read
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

    # -- DMA requests (CR3.DMAT / DMAR, RM0390 27.3.13 and 27.3.14) --

    def dma_tx_check(self) -> None:
        """With DMAT: a TX request while TXE = 1 (once per TXE), else a look again when the shift register empties."""
        if not self.value[0x14] & DMAT:
            return
        self.catch_up()
        if self.value[0x00] & TXE:
            if not self._dma_tx_asked and self.board.dma_request(f"{self.name}_TX"):
                self._dma_tx_asked = True
        elif self.shifting is not None and self._dma_tx_wake is None:
            self._dma_tx_wake = self.board.events.schedule(self.shift_end, self._dma_tx_woken)

    def _dma_tx_woken(self) -> None:
        self._dma_tx_wake = None
        self.dma_tx_check()
        self._irq()

    def _dma_rx_due(self) -> None:
        """A character's stop bit with DMAR: RXNE is the DMA's request (its DR read clears it)."""
        if not self.value[0x14] & DMAR:
            return
        self.rx_catch_up()
        if self.value[0x00] & RXNE:
            self.board.dma_request(f"{self.name}_RX")

    def write_CR3(self, value: int) -> None:
        old = self.value[0x14]
        self.value[0x14] = value & 0xFFF
        if value & ~(DMAT | DMAR | 1) & 0xFFF:
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_CR3 = {value:#x} at PC {self.board.pc_hex()}: "
                                     "only DMAT, DMAR and EIE are modelled (no hardware flow control, IrDA, "
                                     "smartcard, half duplex, ONEBIT)")
        if value & DMAR and not old & DMAR:
            for cycle, _ in self.rx_queue:
                self.board.events.schedule(max(cycle, self.board.cycles), self._dma_rx_due)
        if value & DMAT and not old & DMAT:
            self._dma_tx_asked = False
            self.dma_tx_check()

    def write_DR(self, value: int) -> None:
        self._dma_tx_asked = False
        self._write_DR(value)
        self.dma_tx_check()

    def _write_DR(self, value: int) -> None:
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
