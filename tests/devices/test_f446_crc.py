"""The CRC unit: ST's HAL_CRC_Calculate and HAL_CRC_Accumulate on the emulated F446 give the
CRC-32 (poly 0x04C11DB7, MSB first, init 0xFFFFFFFF, no final XOR: CRC-32/MPEG-2) of the words."""

from __future__ import annotations

import struct

from tests.support.f446_hal_programs import build_hal_elf, needs_arm_gcc, run_hal

pytestmark = needs_arm_gcc

WORDS = (0x00001021, 0x20423063, 0x408450A5, 0x60C670E7, 0x9129A14A)


def mpeg2(data: bytes, crc: int = 0xFFFF_FFFF) -> int:
    """CRC-32/MPEG-2 bit by bit (an independent reference for the model's table)."""
    for byte in data:
        crc ^= byte << 24
        for _ in range(8):
            crc = ((crc << 1) ^ 0x04C1_1DB7 if crc & 0x8000_0000 else crc << 1) & 0xFFFF_FFFF
    return crc


def test_the_reference_is_crc32_mpeg2():
    assert mpeg2(b"123456789") == 0x0376_E6E7   # the catalogue's check value


MAIN = r"""
CRC_HandleTypeDef hcrc;
static const uint32_t data[] = {0x00001021, 0x20423063, 0x408450A5, 0x60C670E7, 0x9129A14A};
volatile uint32_t calc, accum;
int main(void) {
  HAL_Init();
  __HAL_RCC_CRC_CLK_ENABLE();
  hcrc.Instance = CRC;
  if (HAL_CRC_Init(&hcrc) != HAL_OK) report(2);
  calc = HAL_CRC_Calculate(&hcrc, (uint32_t *)data, 5);
  accum = HAL_CRC_Accumulate(&hcrc, (uint32_t *)data, 2);
  report(1);
}
"""


def test_hal_crc_calculate_and_accumulate_give_the_f4s_crc(tmp_path):
    from elftools.elf.elffile import ELFFile

    elf = build_hal_elf(tmp_path, MAIN, ("crc",))
    board, result = run_hal(elf, 0.2)
    assert result == 1
    with open(elf, "rb") as f:
        symtab = ELFFile(f).get_section_by_name(".symtab")
        calc, accum = (struct.unpack("<I", board.uc.mem_read(symtab.get_symbol_by_name(n)[0]["st_value"], 4))[0]
                       for n in ("calc", "accum"))
    be = b"".join(struct.pack(">I", w) for w in WORDS)
    assert calc == mpeg2(be)
    assert accum == mpeg2(be[:8], calc)   # Accumulate goes on from the last value
    assert board.rules.warnings == []
