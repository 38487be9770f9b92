"""Flash programming on the emulated F446 with ST's HAL: unlock, erase sector 7 (128 KB, 1 s
busy, the core stalled meanwhile as it runs from flash), program words and a byte, read them
back through the firmware's own loads; and
programming without the unlock is ignored with a warning, as the chip ignores it."""

from __future__ import annotations

from tests.support.f446_hal_programs import build_hal_elf, needs_arm_gcc, run_hal

pytestmark = needs_arm_gcc

SECTOR7 = 0x0806_0000

FLASH_MAIN = r"""
int main(void) {
  HAL_Init();
  volatile uint32_t *p = (volatile uint32_t *)0x08060000;
  p[1];                                                 /* the ELF put words here: not erased */
  if (HAL_FLASH_Unlock() != HAL_OK) report(2);
  FLASH_EraseInitTypeDef e = {0};
  uint32_t bad = 0;
  e.TypeErase = FLASH_TYPEERASE_SECTORS; e.Sector = FLASH_SECTOR_7; e.NbSectors = 1;
  e.VoltageRange = FLASH_VOLTAGE_RANGE_3;
  CoreDebug->DEMCR |= CoreDebug_DEMCR_TRCENA_Msk; DWT->CTRL |= DWT_CTRL_CYCCNTENA_Msk;
  uint32_t t0 = DWT->CYCCNT;
  if (HAL_FLASHEx_Erase(&e, &bad) != HAL_OK) report(3);
  uint32_t took = DWT->CYCCNT - t0;     /* the core stalls for the erase: 1 s at 16 MHz */
  if (p[0] != 0xFFFFFFFF || p[8191] != 0xFFFFFFFF) report(4);
  if (HAL_FLASH_Program(FLASH_TYPEPROGRAM_WORD, 0x08060000, 0x12345678) != HAL_OK) report(5);
  if (HAL_FLASH_Program(FLASH_TYPEPROGRAM_WORD, 0x08060004, 0xCAFEF00D) != HAL_OK) report(6);
  if (HAL_FLASH_Program(FLASH_TYPEPROGRAM_BYTE, 0x08060008, 0x5A) != HAL_OK) report(7);
  HAL_FLASH_Lock();
  if (p[0] != 0x12345678 || p[1] != 0xCAFEF00D || p[2] != 0xFFFFFF5A) report(8);
  report(took >= 16000000 && took <= 16100000 ? 1 : 9);
}
__attribute__((section(".sector7"), used)) const uint32_t old_words[4] = {1, 2, 3, 4};
"""


def test_hal_erases_a_sector_and_programs_words_and_a_byte(tmp_path):
    elf = build_hal_elf(tmp_path, FLASH_MAIN, ldflags=("-Wl,--section-start=.sector7=0x08060000",))
    board, result = run_hal(elf, 3)
    assert result == 1, f"the firmware reported {result}"
    assert bytes(board.uc.mem_read(SECTOR7, 12)) == bytes.fromhex("78563412 0df0feca 5affffff")
    assert board.flash.erased_sectors == [7] and board.flash.programmed_bytes == 9
    assert board.rules.warnings == []


LOCKED = r"""
int main(void) {
  FLASH->CR |= FLASH_CR_PG;               /* LOCK is set: ignored */
  FLASH->KEYR = 0x12345678;               /* a wrong key: CR stays locked until reset */
  FLASH->KEYR = 0x45670123; FLASH->KEYR = 0xCDEF89AB;
  report(FLASH->CR & FLASH_CR_LOCK ? 1 : 2);
}
"""


def test_flash_cr_stays_locked_without_the_key_sequence(tmp_path):
    board, result = run_hal(build_hal_elf(tmp_path, LOCKED), 0.1)
    assert result == 1
    text = " ".join(board.rules.warnings)
    assert "FLASH_CR written while LOCK is set" in text and "(main)" in text
    assert "FLASH_KEYR: 0x12345678 out of the unlock sequence" in text


MPU_MAIN = r"""
volatile uint32_t guarded[8] __attribute__((aligned(32)));
int main(void) {
  HAL_Init();
  MPU_Region_InitTypeDef r = {0};
  HAL_MPU_Disable();
  r.Enable = MPU_REGION_ENABLE; r.Number = MPU_REGION_NUMBER1;
  r.BaseAddress = (uint32_t)guarded; r.Size = MPU_REGION_SIZE_32B;
  r.AccessPermission = MPU_REGION_PRIV_RO; r.DisableExec = MPU_INSTRUCTION_ACCESS_DISABLE;
  r.TypeExtField = MPU_TEX_LEVEL0; r.IsShareable = MPU_ACCESS_NOT_SHAREABLE;
  r.IsCacheable = MPU_ACCESS_NOT_CACHEABLE; r.IsBufferable = MPU_ACCESS_NOT_BUFFERABLE;
  HAL_MPU_ConfigRegion(&r);
  HAL_MPU_Enable(MPU_PRIVILEGED_DEFAULT);
  SCB->SHCSR |= SCB_SHCSR_MEMFAULTENA_Msk;
  uint32_t first = guarded[0];           /* read-only: a read is fine */
  MPU->RNR = 1;
  if ((MPU->RASR >> 24 & 7) != 5 || MPU->TYPE != 0x800 || first) report(2);
  guarded[1] = 5;                        /* a MemManage fault */
  report(1);
}
"""


def test_mpu_read_only_region_faults_a_write_with_memmanage(tmp_path):
    import pytest

    from hilbench.devices.f446.system import FirmwareFault

    elf = build_hal_elf(tmp_path, MPU_MAIN)
    with pytest.raises(FirmwareFault, match=r"MemManage at PC 0x[0-9a-f]+ \(main\): privileged write to "
                                            r"0x2000[0-9a-f]{4} in MPU region 1 .*AP = 101.*DACCVIOL, MMARVALID"):
        run_hal(elf, 0.1)
