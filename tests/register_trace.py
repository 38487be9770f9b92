"""Test helper: run a stretch of an STM32F446 ELF under unicorn and record its register accesses.

Not an emulator of the chip (that is hilbench/mcu/f446): no NVIC, no exceptions, no peripheral
behaviour beyond the few status bits init code polls. It answers "what does this code write to
which register, in what order, how many instructions apart, and with which PRIMASK", which is
what the review fixes of the board and shim firmwares are about (RM0390 rules on the clock tree,
the ADC and the USART). One instruction counts as one cycle, as DWT_CYCCNT reads here.

Peripheral registers hold what was last written, except:
  RCC_CR      HSIRDY always, PLLRDY once PLLON is written
  RCC_CFGR    SWS follows SW
  DWT_CYCCNT  the instruction count
  USARTx_SR   TXE | TC, plus the bits a test sets with `set_usart_sr`; ORE and RXNE clear as
              RM0390 says: a DR read after an SR read clears ORE, a DR read clears RXNE
"""

from __future__ import annotations

import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import unicorn
from unicorn import arm_const

FLASH_BASE, FLASH_SIZE = 0x0800_0000, 512 * 1024
SRAM_BASE, SRAM_SIZE = 0x2000_0000, 128 * 1024
PERIPH_BASE, PERIPH_SIZE = 0x4000_0000, 0x0008_0000    # APB1, APB2, AHB1 (RCC, GPIO, FLASH)
PPB_BASE, PPB_SIZE = 0xE000_0000, 0x0010_0000          # DWT, NVIC, SCB
BITBAND_BASE, BITBAND_SIZE = 0x4200_0000, 0x0200_0000  # one word per peripheral bit (ST's HAL uses it)

RCC_CR, RCC_PLLCFGR, RCC_CFGR = 0x4002_3800, 0x4002_3804, 0x4002_3808
DWT_CYCCNT = 0xE000_1004
USART_BASES = {"USART1": 0x4001_1000, "USART2": 0x4000_4400}
USART_SR_ORE, USART_SR_RXNE, USART_SR_TC, USART_SR_TXE = 1 << 3, 1 << 5, 1 << 6, 1 << 7
RETURN_ADDRESS = SRAM_BASE + SRAM_SIZE - 0x100          # a call's LR: emulation stops there


@dataclass(frozen=True)
class Access:
    instruction: int     # instructions executed before the access
    pc: int
    address: int
    value: int
    write: bool
    primask: int


@dataclass
class RegisterTrace:
    elf: Path
    accesses: list[Access] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.symbols = symbols(self.elf)
        image = Path(str(self.elf) + ".trace.bin")
        subprocess.run(["arm-none-eabi-objcopy", "-O", "binary", str(self.elf), str(image)], check=True)
        self.uc = unicorn.Uc(unicorn.UC_ARCH_ARM, unicorn.UC_MODE_THUMB | unicorn.UC_MODE_MCLASS)
        self.uc.mem_map(FLASH_BASE, FLASH_SIZE)
        self.uc.mem_write(FLASH_BASE, image.read_bytes())
        image.unlink()
        self.uc.mem_map(SRAM_BASE, SRAM_SIZE)
        self.regs: dict[int, int] = {}
        self.usart_sr_extra = {base: 0 for base in USART_BASES.values()}
        self.sr_read_since = {base: False for base in USART_BASES.values()}
        self.instructions = 0
        self.stop_at_wfi = False
        self.wfi_primask: list[int] = []
        for base, size in ((PERIPH_BASE, PERIPH_SIZE), (PPB_BASE, PPB_SIZE)):
            self.uc.mmio_map(base, size, self._read, base, self._write, base)
        self.uc.mmio_map(BITBAND_BASE, BITBAND_SIZE, self._bitband_read, None, self._bitband_write, None)
        self.uc.hook_add(unicorn.UC_HOOK_CODE, self._code)
        self.ram_reads: dict[str, list[tuple[int, int]]] = {}

    # --- peripheral side ---
    def _primask(self) -> int:
        return self.uc.reg_read(arm_const.UC_ARM_REG_PRIMASK) & 1

    def _read(self, uc, offset, size, base) -> int:
        address = base + offset
        value = self.regs.get(address & ~3, 0)
        if address == RCC_CR:
            value |= 1 << 1 | ((value >> 24) & 1) << 25
        elif address == RCC_CFGR:
            value = (value & ~0xC) | (value & 3) << 2
        elif address == DWT_CYCCNT:
            value = self.instructions & 0xFFFF_FFFF
        for usart in USART_BASES.values():
            if address == usart:            # SR
                value = USART_SR_TXE | USART_SR_TC | self.usart_sr_extra[usart]
                self.sr_read_since[usart] = True
            elif address == usart + 4:      # DR
                value = self.regs.get(address, 0)
                if self.sr_read_since[usart]:
                    self.usart_sr_extra[usart] &= ~USART_SR_ORE
                self.usart_sr_extra[usart] &= ~USART_SR_RXNE
                self.sr_read_since[usart] = False
        if size < 4:
            value = (value >> (8 * (address & 3))) & ((1 << (8 * size)) - 1)
        self.accesses.append(Access(self.instructions, uc.reg_read(arm_const.UC_ARM_REG_PC), address, value,
                                    False, self._primask()))
        return value

    def _write(self, uc, offset, size, value, base) -> None:
        address = base + offset
        word = address & ~3
        if size < 4:
            shift = 8 * (address & 3)
            mask = ((1 << (8 * size)) - 1) << shift
            value = (self.regs.get(word, 0) & ~mask) | ((value << shift) & mask)
        self.regs[word] = value
        self.accesses.append(Access(self.instructions, uc.reg_read(arm_const.UC_ARM_REG_PC), word, value,
                                    True, self._primask()))

    @staticmethod
    def _bitband_target(offset: int) -> tuple[int, int]:
        byte, bit = divmod(offset // 4, 8)
        address = PERIPH_BASE + byte
        return address & ~3, 8 * (address & 3) + bit

    def _bitband_read(self, uc, offset, size, _) -> int:
        word, bit = self._bitband_target(offset)
        return (self._read(uc, word - PERIPH_BASE, 4, PERIPH_BASE) >> bit) & 1

    def _bitband_write(self, uc, offset, size, value, _) -> None:
        word, bit = self._bitband_target(offset)
        current = self.regs.get(word, 0)
        self._write(uc, word - PERIPH_BASE, 4, (current & ~(1 << bit)) | ((value & 1) << bit), PERIPH_BASE)

    def _code(self, uc, address, size, _) -> None:
        self.instructions += 1
        if size == 2 and uc.mem_read(address, 2) == b"\x30\xbf":   # WFI
            self.wfi_primask.append(self._primask())
            if self.stop_at_wfi:
                uc.emu_stop()

    def watch_ram(self, symbol: str) -> None:
        """Record each read of a RAM variable as (instruction, PRIMASK) in ram_reads[symbol]."""
        reads = self.ram_reads.setdefault(symbol, [])
        address = self.symbols[symbol]

        def on_read(uc, access, addr, size, value, _):
            reads.append((self.instructions, self._primask()))

        self.uc.hook_add(unicorn.UC_HOOK_MEM_READ, on_read, begin=address, end=address + 3)

    def set_usart_sr(self, usart: str, bits: int, dr: int | None = None) -> None:
        """What the next SR read of that USART shows besides TXE | TC (and DR's byte)."""
        base = USART_BASES[usart]
        self.usart_sr_extra[base] = bits
        if dr is not None:
            self.regs[base + 4] = dr

    # --- running ---
    def run_from_reset_to_wfi(self, max_instructions: int = 2_000_000) -> None:
        """Reset as the chip does it (SP and PC from the vector table), until the first WFI."""
        sp, pc = (int.from_bytes(self.uc.mem_read(FLASH_BASE + k, 4), "little") for k in (0, 4))
        self.uc.reg_write(arm_const.UC_ARM_REG_SP, sp)
        self.stop_at_wfi = True
        self.uc.emu_start(pc | 1, 0xFFFF_FFFF, count=max_instructions)
        self.stop_at_wfi = False
        if not self.wfi_primask:
            raise AssertionError(f"{self.elf}: no WFI within {max_instructions} instructions")

    def run_from_reset_to(self, function: str, max_instructions: int = 2_000_000) -> None:
        """Reset, and run until the entry of `function` (e.g. where an RTOS takes over)."""
        sp, pc = (int.from_bytes(self.uc.mem_read(FLASH_BASE + k, 4), "little") for k in (0, 4))
        self.uc.reg_write(arm_const.UC_ARM_REG_SP, sp)
        self.uc.emu_start(pc | 1, self.symbols[function] & ~1, count=max_instructions)
        if self.uc.reg_read(arm_const.UC_ARM_REG_PC) != self.symbols[function] & ~1:
            raise AssertionError(f"{self.elf}: {function} not reached within {max_instructions} instructions")

    def call(self, function: str, max_instructions: int = 100_000) -> None:
        """Call a function of the ELF (an interrupt handler, say) on the current stack."""
        sp = self.uc.reg_read(arm_const.UC_ARM_REG_SP)
        self.uc.reg_write(arm_const.UC_ARM_REG_SP, (sp - 64) & ~7)
        self.uc.reg_write(arm_const.UC_ARM_REG_LR, RETURN_ADDRESS | 1)
        self.uc.emu_start(self.symbols[function] | 1, RETURN_ADDRESS, count=max_instructions)
        if self.uc.reg_read(arm_const.UC_ARM_REG_PC) != RETURN_ADDRESS:
            raise AssertionError(f"{function} did not return within {max_instructions} instructions")
        self.uc.reg_write(arm_const.UC_ARM_REG_SP, sp)

    def read_ram(self, symbol: str, size: int) -> bytes:
        return bytes(self.uc.mem_read(self.symbols[symbol], size))

    def writes(self, address: int) -> list[Access]:
        return [a for a in self.accesses if a.write and a.address == address]

    def reads(self, address: int) -> list[Access]:
        return [a for a in self.accesses if not a.write and a.address == address]


def symbols(elf: Path) -> dict[str, int]:
    out = subprocess.run(["arm-none-eabi-nm", str(elf)], capture_output=True, text=True, check=True).stdout
    return {parts[2]: int(parts[0], 16) for parts in (line.split() for line in out.splitlines()) if len(parts) == 3}


def sysclk_hz(pllcfgr: int, hsi_hz: float = 16e6) -> float:
    """SYSCLK from the PLL fed by HSI (RM0390 6.3.2): HSI / M * N / P."""
    m, n, p = pllcfgr & 0x3F, (pllcfgr >> 6) & 0x1FF, 2 * (((pllcfgr >> 16) & 3) + 1)
    return hsi_hz / m * n / p


def apb2_hz(sysclk: float, cfgr: int) -> float:
    ppre2 = (cfgr >> 13) & 7
    return sysclk / (1 << (ppre2 - 3) if ppre2 >= 4 else 1)


def apb1_hz(sysclk: float, cfgr: int) -> float:
    ppre1 = (cfgr >> 10) & 7
    return sysclk / (1 << (ppre1 - 3) if ppre1 >= 4 else 1)
