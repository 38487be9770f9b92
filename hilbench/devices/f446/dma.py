"""f446: DMA1 and DMA2 (RM0390 chapter 9), 8 streams each.

Registers per controller: LISR/HISR (FEIF, DMEIF, TEIF, HTIF, TCIF of streams 0-3 / 4-7),
LIFCR/HIFCR (write 1 to clear), and per stream SxCR, SxNDTR, SxPAR, SxM0AR, SxM1AR, SxFCR.

A stream with EN set moves one data item per request of the peripheral its CHSEL selects on that
stream (table REQUESTS, RM0390 tables 28 and 29), a few cycles after the request
(REQUEST_LATENCY_CYCLES), so data arrive at the cycles they would, not all at once; a
memory-to-memory stream (DIR = 10) needs no request and moves one item every M2M_ITEM_CYCLES
from EN on. NDTR counts the items left in peripheral-size (PSIZE) units; PINC/MINC advance the
addresses by PSIZE/MSIZE (PINCOS: 4 bytes); HTIF when half the items of a pass are done, TCIF at
the last; CIRC reloads NDTR and the addresses; DBM swaps M0AR/M1AR at each reload (CT shows the
buffer in use, the stream is circular). Direct mode (DMDIS = 0) moves PSIZE to PSIZE. FIFO mode
(DMDIS = 1) packs and unpacks through a 16-byte FIFO: peripheral-to-memory data reach memory in
MSIZE items once the FIFO holds the threshold (FTH: 1/4, 1/2, 3/4, full) or the transfer ends;
memory-to-peripheral data are fetched ahead into the FIFO. FS in SxFCR shows the fill. A read or
write the bus refuses (a write to flash, an unmapped address) sets TEIF and disables the stream.
EN cleared by software stops the stream and sets TCIF, as the chip does. The stream's interrupt
line is TCIF & TCIE | HTIF & HTIE | TEIF & TEIE | DMEIF & DMEIE | FEIF & FEIE.

Not modelled (said at once when used): burst transfers (PBURST/MBURST), the peripheral flow
controller (PFCTRL), priority arbitration between streams (requests are served in the order they
come), bus stealing from the CPU, DMEIF and FEIF causes (they are never set).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.events import Event
from hilbench.devices.f446.platform import (FLASH_BASE, FLASH_SIZE, IRQ, PERIPH_BASE, PERIPH_SIZE, SRAM_BASE,
                                            SRAM_SIZE)
from hilbench.devices.f446.rules import RuleId

if TYPE_CHECKING:
    from hilbench.devices.f446.chip import Chip

REQUEST_LATENCY_CYCLES = 4   # a request to the first bus access (arbitration and the AHB access)
M2M_ITEM_CYCLES = 4          # one item memory to memory: a read and a write on the AHB matrix
M2M_LOOK_CYCLES = 64         # a memory-to-memory stream moves the items due by now this often (the CPU runs between)
FIFO_BYTES = 16

# (controller, stream, channel) -> the request: RM0390 tables 28 (DMA1) and 29 (DMA2), the modelled peripherals.
REQUESTS: dict[tuple[str, int, int], str] = {
    ("DMA1", 5, 4): "USART2_RX", ("DMA1", 6, 4): "USART2_TX",
    ("DMA1", 5, 7): "DAC1", ("DMA1", 6, 7): "DAC2",
    ("DMA1", 1, 7): "TIM6_UP", ("DMA1", 2, 1): "TIM7_UP", ("DMA1", 4, 1): "TIM7_UP",
    ("DMA1", 1, 3): "TIM2_UP", ("DMA1", 7, 3): "TIM2_UP", ("DMA1", 2, 5): "TIM3_UP",
    ("DMA1", 6, 2): "TIM4_UP", ("DMA1", 0, 6): "TIM5_UP", ("DMA1", 6, 6): "TIM5_UP",
    ("DMA2", 0, 0): "ADC1", ("DMA2", 4, 0): "ADC1",
    ("DMA2", 2, 4): "USART1_RX", ("DMA2", 5, 4): "USART1_RX", ("DMA2", 7, 4): "USART1_TX",
    ("DMA2", 1, 5): "USART6_RX", ("DMA2", 2, 5): "USART6_RX", ("DMA2", 6, 5): "USART6_TX",
    ("DMA2", 7, 5): "USART6_TX", ("DMA2", 5, 6): "TIM1_UP", ("DMA2", 1, 7): "TIM8_UP",
}

# SxCR bits
EN, DMEIE, TEIE, HTIE, TCIE, PFCTRL, CIRC, PINC, MINC, PINCOS, DBM, CT = (
    1, 1 << 1, 1 << 2, 1 << 3, 1 << 4, 1 << 5, 1 << 8, 1 << 9, 1 << 10, 1 << 15, 1 << 18, 1 << 19)
# flag bits of one stream in LISR/HISR (before the stream's shift)
FEIF, DMEIF, TEIF, HTIF, TCIF = 1, 1 << 2, 1 << 3, 1 << 4, 1 << 5
FLAG_SHIFT = (0, 6, 16, 22)
P2M, M2P, M2M = 0, 1, 2
SIZES = (1, 2, 4)


class BusRefused(Exception):
    """The DMA's bus access hit nothing it may reach (a transfer error)."""


class Stream:
    """One stream's transfer state (its registers live in the controller's value table)."""

    def __init__(self, dma: "DMA", n: int) -> None:
        self.dma, self.n = dma, n
        self.cr_off = 0x10 + 0x18 * n
        self.irq = IRQ[f"{dma.name}_Stream{n}"]
        self.left = 0            # items left in this pass (NDTR)
        self.reload = 0          # NDTR at EN (a circular pass's length)
        self.p_ptr = self.m_ptr = 0
        self.fifo = bytearray()
        self.fetched = 0         # M2P FIFO mode: bytes fetched from memory this pass
        self.beats_due = 0       # requests waiting for their bus access
        self.beat_event: Event | None = None
        self.items = 0           # items moved since reset (for tests and reports)
        self.m2m_next = 0        # memory to memory: the cycle the next item is moved at

    # -- configuration --

    @property
    def cr(self) -> int:
        return self.dma.value[self.cr_off]

    def direction(self) -> int:
        return self.cr >> 6 & 3

    def psize(self) -> int:
        return SIZES[min(self.cr >> 11 & 3, 2)]

    def msize(self) -> int:
        return self.psize() if not self.fifo_mode() else SIZES[min(self.cr >> 13 & 3, 2)]

    def fifo_mode(self) -> bool:
        return bool(self.dma.value[self.cr_off + 0x14] >> 2 & 1) or self.direction() == M2M

    def threshold_bytes(self) -> int:
        return ((self.dma.value[self.cr_off + 0x14] & 3) + 1) * 4

    def channel(self) -> int:
        return self.cr >> 25 & 7

    def request_name(self) -> str | None:
        return REQUESTS.get((self.dma.name, self.n, self.channel()))

    def memory_base(self) -> int:
        return self.dma.value[self.cr_off + (0x10 if self.cr & DBM and self.cr & CT else 0x0C)]

    # -- starting and stopping --

    def start(self) -> None:
        v, o = self.dma.value, self.cr_off
        cr = v[o]
        what = f"{self.dma.name}_S{self.n}CR = {cr:#010x}"
        if cr >> 21 & 0xF:
            self.dma.board.rules.violate(RuleId.UNMODELLED, f"{what}: burst transfers (PBURST/MBURST) are not "
                                         "modelled (single transfers only)")
        if cr & PFCTRL:
            self.dma.board.rules.violate(RuleId.UNMODELLED, f"{what}: the peripheral flow controller (PFCTRL) is "
                                         "not modelled")
        if self.direction() == 3:
            self.dma.board.rules.violate(RuleId.USAGE, f"{what}: DIR = 11 is reserved")
        self.reload = self.left = v[o + 0x04] & 0xFFFF
        self.p_ptr, self.m_ptr = v[o + 0x08], self.memory_base()
        self.fifo.clear()
        self.fetched = 0
        self.beats_due = 0
        if self.left == 0:
            self.dma.board.rules.violate(RuleId.USAGE, f"{self.dma.name}_S{self.n}NDTR = 0 at EN: the stream does "
                                         "nothing")
            v[o] &= ~EN
            return
        if self.direction() == M2P and self.fifo_mode():
            self._prefetch()
        if self.direction() == M2M:
            self.m2m_next = self.dma.board.cycles_now() + M2M_ITEM_CYCLES
            self._schedule(M2M_ITEM_CYCLES)
        elif self.request_name() is None:
            self.dma.board.rules.violate(RuleId.UNMODELLED, f"{what}: channel {self.channel()} on stream {self.n} is "
                                         "a request of a peripheral the model does not have (or none): the stream "
                                         "never moves data")
        else:
            self.dma.board.dma_stream_enabled(self.request_name() or "")

    def stop(self, by_software: bool) -> None:
        if self.beat_event is not None:
            self.beat_event.cancel()
            self.beat_event = None
        self.beats_due = 0
        self.dma.value[self.cr_off] &= ~EN
        if by_software and self.left:
            self.dma.flag(self.n, TCIF)   # RM0390 9.3.17: the stream disabled by software sets TCIF

    # -- requests and beats --

    def request(self) -> None:
        self.beats_due += 1
        if self.beat_event is None:
            self._schedule(REQUEST_LATENCY_CYCLES)

    def _schedule(self, delay: int) -> None:
        board = self.dma.board
        self.beat_event = board.events.schedule(board.cycles_now() + delay, self._beat)

    def _beat(self) -> None:
        self.beat_event = None
        if not self.cr & EN:
            return
        try:
            if self.direction() == M2M:
                # each item at its own cycle; looked at every M2M_LOOK_CYCLES, so the CPU runs in between
                now = self.dma.board.cycles
                while self.cr & EN and self.left and self.m2m_next <= now:
                    self._move_item()
                    self.m2m_next += M2M_ITEM_CYCLES
                if self.cr & EN and self.left:
                    board = self.dma.board
                    self.beat_event = board.events.schedule(max(self.m2m_next, now + M2M_LOOK_CYCLES), self._beat)
                return
            self.beats_due -= 1
            self._move_item()
        except BusRefused as refused:
            self._transfer_error(str(refused))
            return
        if self.beats_due > 0 and self.cr & EN and self.beat_event is None:
            self._schedule(REQUEST_LATENCY_CYCLES)

    def _move_item(self) -> None:
        d, ps = self.direction(), self.psize()
        pinc = (4 if self.cr & PINCOS else ps) if self.cr & PINC else 0
        if d == M2P:
            if self.fifo_mode():
                data = bytes(self.fifo[:ps])
                del self.fifo[:ps]
            else:
                data = self.dma.mem_read(self.m_ptr, ps)
                self.m_ptr += ps if self.cr & MINC else 0
            self.dma.mem_write(self.p_ptr, data)
            self.p_ptr += pinc
            self._item_done()
            if self.cr & EN and self.fifo_mode():
                self._prefetch()
            return
        data = self.dma.mem_read(self.p_ptr, ps)   # P2M: the peripheral; M2M: the source (PAR)
        self.p_ptr += pinc
        if self.fifo_mode():
            self.fifo += data
            last = self.left == 1
            if last or len(self.fifo) >= self.threshold_bytes():
                self._drain(flush=last)
        else:
            self.dma.mem_write(self.m_ptr, data)
            self.m_ptr += ps if self.cr & MINC else 0
        self._item_done()

    def _drain(self, flush: bool) -> None:
        ms = self.msize()
        while len(self.fifo) >= ms or (flush and self.fifo):
            chunk = bytes(self.fifo[:ms])
            del self.fifo[:ms]
            self.dma.mem_write(self.m_ptr, chunk)
            self.m_ptr += ms if self.cr & MINC else 0

    def _prefetch(self) -> None:
        """M2P in FIFO mode: memory items into the FIFO while there is room and data left this pass."""
        ms, total = self.msize(), self.reload * self.psize()
        while len(self.fifo) + ms <= FIFO_BYTES and self.fetched < total:
            self.fifo += self.dma.mem_read(self.m_ptr, ms)
            self.m_ptr += ms if self.cr & MINC else 0
            self.fetched += ms

    def _item_done(self) -> None:
        self.items += 1
        self.left -= 1
        done = self.reload - self.left
        if done * 2 >= self.reload and (done - 1) * 2 < self.reload:
            self.dma.flag(self.n, HTIF)
        if self.left:
            return
        cr = self.cr
        if cr & CIRC or cr & DBM:
            if cr & DBM:
                self.dma.value[self.cr_off] ^= CT
            self.left = self.reload
            self.p_ptr, self.m_ptr = self.dma.value[self.cr_off + 0x08], self.memory_base()
            self.fetched = 0
            self.dma.flag(self.n, TCIF)
        else:
            self.stop(by_software=False)
            self.dma.flag(self.n, TCIF)

    def _transfer_error(self, why: str) -> None:
        self.stop(by_software=False)
        self.dma.board.rules.violate(RuleId.USAGE, f"{self.dma.name} stream {self.n}: transfer error ({why}): TEIF "
                                     "set, the stream disabled")
        self.dma.flag(self.n, TEIF)

    def ndtr(self) -> int:
        return self.left if self.cr & EN else self.dma.value[self.cr_off + 0x04]

    def fifo_status(self) -> int:
        """SxFCR.FS: 100 empty, else 000 < 1/4, 001 < 1/2, 010 < 3/4, 011 < full, 101 full."""
        n = len(self.fifo)
        if not self.fifo_mode() or n == 0:
            return 0b100
        if n >= FIFO_BYTES:
            return 0b101
        return n * 4 // FIFO_BYTES


class DMA(Peripheral):
    """DMA1 or DMA2: the interrupt status and clear registers, and 8 streams."""

    size = 0x400

    def __init__(self, board: "Chip", base: int, name: str, clock_bit: int) -> None:
        regs = [Reg(0x00, "LISR"), Reg(0x04, "HISR"), Reg(0x08, "LIFCR"), Reg(0x0C, "HIFCR")]
        for n in range(8):
            o = 0x10 + 0x18 * n
            regs += [Reg(o, f"S{n}CR"), Reg(o + 4, f"S{n}NDTR"), Reg(o + 8, f"S{n}PAR"), Reg(o + 0xC, f"S{n}M0AR"),
                     Reg(o + 0x10, f"S{n}M1AR"), Reg(o + 0x14, f"S{n}FCR", 0x21)]
        self.regs = tuple(regs)
        self.clock = ("AHB1ENR", clock_bit)
        super().__init__(board, base, name)
        self.streams = [Stream(self, n) for n in range(8)]
        for n in range(8):
            o = 0x10 + 0x18 * n
            self._readers[o] = self._cr_reader(n)
            self._writers[o] = self._cr_writer(n)
            self._readers[o + 4] = self.streams[n].ndtr
            self._readers[o + 0x14] = self._fcr_reader(n)
            for k in (4, 8, 0xC, 0x10, 0x14):
                self._writers[o + k] = self._protected_writer(n, o + k)

    # -- memory as the DMA's AHB master sees it --

    def mem_read(self, addr: int, size: int) -> bytes:
        board = self.board
        if PERIPH_BASE <= addr < PERIPH_BASE + PERIPH_SIZE:
            return board.bus.read(addr - PERIPH_BASE, size).to_bytes(size, "little")
        if SRAM_BASE <= addr < SRAM_BASE + SRAM_SIZE - size + 1 or FLASH_BASE <= addr < FLASH_BASE + FLASH_SIZE - size + 1:
            return bytes(board.uc.mem_read(addr, size))
        raise BusRefused(f"{size}-byte read of {addr:#010x}")

    def mem_write(self, addr: int, data: bytes) -> None:
        board = self.board
        if PERIPH_BASE <= addr < PERIPH_BASE + PERIPH_SIZE:
            board.bus.write(addr - PERIPH_BASE, len(data), int.from_bytes(data, "little"))
            return
        if SRAM_BASE <= addr < SRAM_BASE + SRAM_SIZE - len(data) + 1:
            board.uc.mem_write(addr, data)
            return
        raise BusRefused(f"{len(data)}-byte write of {addr:#010x}" +
                         (" (flash: the DMA cannot write it)" if FLASH_BASE <= addr < FLASH_BASE + FLASH_SIZE else ""))

    # -- flags and the interrupt lines --

    def flag(self, n: int, bits: int) -> None:
        self.value[0x04 if n >= 4 else 0x00] |= bits << FLAG_SHIFT[n & 3]
        self._irq(n)

    def flags(self, n: int) -> int:
        return self.value[0x04 if n >= 4 else 0x00] >> FLAG_SHIFT[n & 3] & 0x3D

    def _irq(self, n: int) -> None:
        f = self.flags(n)
        cr = self.value[0x10 + 0x18 * n]
        fcr = self.value[0x10 + 0x18 * n + 0x14]
        line = bool(f & TCIF and cr & TCIE or f & HTIF and cr & HTIE or f & TEIF and cr & TEIE
                    or f & DMEIF and cr & DMEIE or f & FEIF and fcr & 0x80)
        self.board.nvic.set_level(self.streams[n].irq, line)

    def request(self, source: str) -> bool:
        """A peripheral's DMA request: True if an enabled stream of this controller serves it."""
        taken = False
        for s in self.streams:
            if s.cr & EN and s.direction() != M2M and s.request_name() == source:
                s.request()
                taken = True
        return taken

    # -- registers --

    def write_LISR(self, value: int) -> None:
        self._read_only("LISR")

    def write_HISR(self, value: int) -> None:
        self._read_only("HISR")

    def _read_only(self, reg: str) -> None:
        self.board.rules.violate(RuleId.USAGE, f"{self.name}_{reg} written at PC {self.board.pc_hex()}: it is read-only "
                                 f"(clear its flags in {self.name}_LIFCR/HIFCR)")

    def read_LIFCR(self) -> int:
        return 0

    def read_HIFCR(self) -> int:
        return 0

    def write_LIFCR(self, value: int) -> None:
        self.value[0x00] &= ~(value & 0x0F7D_0F7D)
        for n in range(4):
            self._irq(n)

    def write_HIFCR(self, value: int) -> None:
        self.value[0x04] &= ~(value & 0x0F7D_0F7D)
        for n in range(4, 8):
            self._irq(n)

    def _cr_reader(self, n: int):   # type: ignore[no-untyped-def]
        return lambda: self.value[0x10 + 0x18 * n]

    def _fcr_reader(self, n: int):   # type: ignore[no-untyped-def]
        o = 0x10 + 0x18 * n + 0x14
        return lambda: (self.value[o] & ~0x38) | self.streams[n].fifo_status() << 3

    def _cr_writer(self, n: int):   # type: ignore[no-untyped-def]
        o = 0x10 + 0x18 * n
        stream = self.streams[n]

        def write(value: int) -> None:
            old = self.value[o]
            if old & EN:
                # While EN = 1 only EN and the interrupt enables change (RM0390 9.5.5: the rest is read-only).
                free = EN | TCIE | HTIE | TEIE | DMEIE
                if (value ^ old) & ~free & 0x0FEF_FFFF:
                    self.board.rules.violate(RuleId.USAGE, f"{self.name}_S{n}CR = {value:#010x} written with EN = 1 "
                                             f"at PC {self.board.pc_hex()}: the chip ignores all but EN and the "
                                             "interrupt enables")
                self.value[o] = old & ~free | value & free
                if not value & EN:
                    stream.stop(by_software=True)
            else:
                self.value[o] = value & 0x0FEF_FFFF
                if value & EN:
                    if self.flags(n) & (TCIF | HTIF | TEIF | DMEIF | FEIF):
                        self.board.rules.violate(RuleId.USAGE, f"{self.name}_S{n}CR.EN set at PC "
                                                 f"{self.board.pc_hex()} with its flags in {self.name}_"
                                                 f"{'HISR' if n >= 4 else 'LISR'} not cleared (RM0390 9.3.18: "
                                                 "clear them first)")
                    stream.start()
            self._irq(n)
        return write

    def _protected_writer(self, n: int, offset: int):   # type: ignore[no-untyped-def]
        name = self.reg_name[offset]
        o = 0x10 + 0x18 * n

        def write(value: int) -> None:
            cr = self.value[o]
            free = name == "S%dM%dAR" % (n, 0 if cr & CT else 1) and cr & DBM
            if cr & EN and name.endswith("FCR"):
                # FEIE may change while the stream runs; FTH and DMDIS may not (RM0390 9.5.10)
                if (value ^ self.value[offset]) & 0x07:
                    self.board.rules.violate(RuleId.USAGE, f"{self.name}_{name} FTH/DMDIS written with EN = 1 at PC "
                                             f"{self.board.pc_hex()}: the chip ignores them")
                self.value[offset] = self.value[offset] & ~0x80 | value & 0x80
                self._irq(n)
                return
            if cr & EN and not free:
                self.board.rules.violate(RuleId.USAGE, f"{self.name}_{name} written with EN = 1 at PC "
                                         f"{self.board.pc_hex()}: the chip ignores it")
                return
            mask = 0xFFFF if name.endswith("NDTR") else (0xBF if name.endswith("FCR") else 0xFFFF_FFFF)
            self.value[offset] = value & mask
            if name.endswith("FCR"):
                self._irq(n)
        return write
