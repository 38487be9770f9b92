"""f446: the CRC calculation unit (RM0390 chapter 3 of the CRC: DR, IDR, CR).

Each 32-bit word written to CRC_DR is fed, most significant bit first, into the CRC-32 of
polynomial 0x04C11DB7 (Ethernet's), with no reflection of input or output and no final XOR, as
the F4's unit computes it; CR.RESET (write 1) sets DR back to 0xFFFFFFFF. IDR is an 8-bit scratch
register. The F4 unit computes on whole words only: a byte or halfword write to DR is a usage
warning (the chip takes it as a word write of the value on the bus, as the model does).
"""

from __future__ import annotations

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.rules import RuleId

POLY = 0x04C1_1DB7


def _table() -> tuple[int, ...]:
    out = []
    for byte in range(256):
        crc = byte << 24
        for _ in range(8):
            crc = ((crc << 1) ^ POLY if crc & 0x8000_0000 else crc << 1) & 0xFFFF_FFFF
        out.append(crc)
    return tuple(out)


TABLE = _table()


def crc32_word(crc: int, word: int) -> int:
    """The F4 CRC unit's step: `crc` after the 32-bit `word` is fed in, MSB first."""
    for shift in (24, 16, 8, 0):
        crc = ((crc << 8) & 0xFFFF_FFFF) ^ TABLE[((crc >> 24) ^ (word >> shift)) & 0xFF]
    return crc


class CRC(Peripheral):
    name = "CRC"
    clock = ("AHB1ENR", 12)
    regs = (Reg(0x00, "DR", 0xFFFF_FFFF), Reg(0x04, "IDR"), Reg(0x08, "CR"))

    def bus_write(self, offset: int, size: int, value: int) -> None:
        if offset & ~3 == 0 and size != 4 and self.clocked():
            self.board.rules.violate(RuleId.USAGE, f"CRC_DR: {size}-byte write at PC {self.board.pc_hex()}: the F4's "
                                     "CRC unit computes on 32-bit words (taken as a word write)")
            self.write_DR(value & 0xFFFF_FFFF)
            return
        super().bus_write(offset, size, value)

    def write_DR(self, value: int) -> None:
        self.value[0x00] = crc32_word(self.value[0x00], value)

    def write_IDR(self, value: int) -> None:
        self.value[0x04] = value & 0xFF

    def write_CR(self, value: int) -> None:
        if value & 1:
            self.value[0x00] = 0xFFFF_FFFF

    def read_CR(self) -> int:
        return 0
