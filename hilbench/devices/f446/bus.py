"""f446: the peripheral base class, the register tables and the bus that routes MMIO to them.

A peripheral is a class with a register table (offset, name, reset value) and, for registers
with behaviour, `read_<NAME>` / `write_<NAME>` methods. A register not in the table, or a
peripheral the model does not implement, is an unmodelled access: it ends the run with one
message naming the peripheral, the register (its RM0390 name, from the chip's register table in regnames.py), the
address, the PC and its function; under --lenient it is a rule warning instead (the read
returns 0 and the write is ignored, as the warning says, never silently).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

from hilbench.devices.f446.regnames import WHAT_IT_IS, register_label
from hilbench.devices.f446.platform import F446_MAP, PERIPH_BASE, PERIPH_SIZE, map_name  # noqa: F401 (the bus's names)
from hilbench.devices.f446.rules import RuleId

if TYPE_CHECKING:
    from hilbench.devices.f446.chip import Chip

GRANULE = 0x100

@dataclass(frozen=True)
class Reg:
    offset: int
    name: str
    reset: int = 0


class Peripheral:
    """Registers of one peripheral; behaviour in `read_NAME` / `write_NAME` methods."""

    name = "?"
    size = 0x400
    regs: tuple[Reg, ...] = ()
    clock: tuple[str, int] | None = None   # (RCC enable register, bit): e.g. ("APB1ENR", 17)

    def __init__(self, board: "Chip", base: int, name: str | None = None) -> None:
        self.board = board
        self.base = base
        if name is not None:
            self.name = name
        self.value: dict[int, int] = {r.offset: r.reset for r in self.regs}
        self.reg_name = {r.offset: r.name for r in self.regs}
        self._readers: dict[int, Callable[[], int]] = {}
        self._writers: dict[int, Callable[[int], None]] = {}
        for r in self.regs:
            reader = getattr(self, f"read_{r.name}", None)
            writer = getattr(self, f"write_{r.name}", None)
            if reader is not None:
                self._readers[r.offset] = reader
            if writer is not None:
                self._writers[r.offset] = writer

    # -- what the bus calls --

    def bus_read(self, offset: int, size: int) -> int:
        word = offset & ~3
        if word not in self.value:
            self._unmodelled("read", offset, size)
            return 0
        if not self.clocked():
            self._clock_off("read", word)
            return 0
        reader = self._readers.get(word)
        value = reader() if reader is not None else self.value[word]
        shift = 8 * (offset & 3)
        return (value >> shift) & ((1 << (8 * size)) - 1)

    def bus_write(self, offset: int, size: int, value: int) -> None:
        word = offset & ~3
        if word not in self.value:
            self._unmodelled("write", offset, size)
            return
        if not self.clocked():
            self._clock_off("write", word)
            return
        if size != 4:
            shift = 8 * (offset & 3)
            mask = ((1 << (8 * size)) - 1) << shift
            value = (self.sub_word_base(word) & ~mask) | ((value << shift) & mask)
        writer = self._writers.get(word)
        if writer is not None:
            writer(value & 0xFFFFFFFF)
        else:
            self.value[word] = value & 0xFFFFFFFF

    def sub_word_base(self, word: int) -> int:
        """The word a byte or halfword write is merged into (the stored value)."""
        return self.value[word]

    # -- helpers --

    def clocked(self) -> bool:
        clock = self.clock
        if clock is None:
            return True
        rcc = self.board.rcc
        return bool(rcc.value[rcc.ENABLE_OFFSETS[clock[0]]] >> clock[1] & 1)

    def _clock_off(self, what: str, word: int) -> None:
        enr, bit = self.clock   # type: ignore[misc]
        self.board.rules.violate(RuleId.CLOCK_OFF, f"{self.name}_{self.reg_name[word]} {what} at PC "
                                 f"{self.board.pc_hex()} with RCC_{enr} bit {bit} (the {self.name} clock) off: "
                                 f"the chip ignores it")

    def _unmodelled(self, what: str, offset: int, size: int) -> None:
        addr = self.base + offset
        reg = register_label(self.name, addr)
        self.board.rules.violate(RuleId.UNMODELLED, f"unmodelled register: {size}-byte {what} of {reg} ({addr:#010x}, "
                                 f"not a register of the model's {self.name}) at PC {self.board.pc_hex()}",
                                 effect="read as 0" if what == "read" else "ignored")

    def reset(self) -> None:
        for r in self.regs:
            self.value[r.offset] = r.reset


class Bus:
    """Routes the peripheral region (0x4000_0000-0x4007_FFFF) to the peripherals, 256-byte granules."""

    def __init__(self, board: "Chip") -> None:
        self.board = board
        self.table: list[Peripheral | None] = [None] * (PERIPH_SIZE // GRANULE)
        self.peripherals: list[Peripheral] = []

    def attach(self, p: Peripheral) -> Peripheral:
        first = (p.base - PERIPH_BASE) // GRANULE
        for g in range(first, first + max(1, p.size // GRANULE)):
            self.table[g] = p
        self.peripherals.append(p)
        return p

    def read(self, offset: int, size: int) -> int:
        p = self.table[offset >> 8]
        if p is None:
            self._nothing("read", offset, size)
            return 0
        return p.bus_read(PERIPH_BASE + offset - p.base, size)

    def write(self, offset: int, size: int, value: int) -> None:
        p = self.table[offset >> 8]
        if p is None:
            self._nothing("write", offset, size)
            return
        p.bus_write(PERIPH_BASE + offset - p.base, size, value)

    def outside(self, what: str, offset: int) -> None:
        """A bit-band access to a peripheral address past the modelled region."""
        self._nothing(what, offset, 4)

    def _nothing(self, what: str, offset: int, size: int) -> None:
        addr = PERIPH_BASE + offset
        name = map_name(addr)
        reg = register_label(name, addr)
        where = f"{name} is not modelled" + (f": {WHAT_IT_IS[name]}" if name in WHAT_IT_IS else "") \
            if name != "reserved" else "a reserved address"
        self.board.rules.violate(RuleId.UNMODELLED, f"unmodelled peripheral: {size}-byte {what} of {reg} "
                                 f"({addr:#010x}; {where}) at PC {self.board.pc_hex()}",
                                 effect="read as 0" if what == "read" else "ignored")
