"""f446: RCC (oscillators, PLL, the clock tree from the registers), PWR and the FLASH interface.

Ready bits follow their enables at once (HSIRDY, HSERDY, PLLRDY; SWS follows SW if the chosen
clock is ready). The tree: SYSCLK from HSI, HSE, PLL_P or PLL_R; HCLK = SYSCLK / HPRE; PCLK1,
PCLK2 = HCLK / PPRE1, PPRE2; a timer on APBx counts at PCLKx, or twice that if PPREx is not 1
(DCKCFGR.TIMPRE = 0). Every change is checked against RM0390 and the datasheet (rules.py).
"""

from __future__ import annotations

from dataclasses import dataclass

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.platform import IRQ, LSE_HZ, LSI_HZ
from hilbench.devices.f446.rules import (FLASH_WS_HCLK_MAX_HZ, OVERDRIVE_HCLK_MAX_HZ, VOS_HCLK_MAX_HZ, RuleId)

HSI_HZ = 16_000_000
AHB_DIV = (1, 1, 1, 1, 1, 1, 1, 1, 2, 4, 8, 16, 64, 128, 256, 512)
APB_DIV = (1, 1, 1, 1, 2, 4, 8, 16)


@dataclass(frozen=True)
class ClockTree:
    sysclk_hz: int
    hclk_hz: int
    pclk1_hz: int
    pclk2_hz: int
    tim_apb1_hz: int
    tim_apb2_hz: int


class RCC(Peripheral):
    name = "RCC"
    regs = (Reg(0x00, "CR", 0x0000_0083), Reg(0x04, "PLLCFGR", 0x2400_3010), Reg(0x08, "CFGR"), Reg(0x0C, "CIR"),
            Reg(0x10, "AHB1RSTR"), Reg(0x14, "AHB2RSTR"), Reg(0x18, "AHB3RSTR"), Reg(0x20, "APB1RSTR"),
            Reg(0x24, "APB2RSTR"), Reg(0x30, "AHB1ENR", 0x0010_0000), Reg(0x34, "AHB2ENR"), Reg(0x38, "AHB3ENR"),
            Reg(0x40, "APB1ENR"), Reg(0x44, "APB2ENR"), Reg(0x50, "AHB1LPENR", 0x6065_90FF),
            Reg(0x54, "AHB2LPENR", 0x80), Reg(0x58, "AHB3LPENR", 0x3), Reg(0x60, "APB1LPENR", 0x3FFF_C9FF),
            Reg(0x64, "APB2LPENR", 0x00CF_7F33), Reg(0x70, "BDCR"), Reg(0x74, "CSR", 0x0E00_0000),
            Reg(0x80, "SSCGR"), Reg(0x84, "PLLI2SCFGR", 0x2400_3010), Reg(0x88, "PLLSAICFGR", 0x2400_3010),
            Reg(0x8C, "DCKCFGR"), Reg(0x90, "CKGATENR"), Reg(0x94, "DCKCFGR2"))
    ENABLE_OFFSETS = {"AHB1ENR": 0x30, "AHB2ENR": 0x34, "AHB3ENR": 0x38, "APB1ENR": 0x40, "APB2ENR": 0x44}

    lse_startup_s = 0.1   # LSEON to LSERDY [s] (the datasheet's t_SU(LSE) is up to 2 s; LSEBYP: at once)

    def __init__(self, board, base: int, hse_hz: float) -> None:   # type: ignore[no-untyped-def]
        super().__init__(board, base)
        self.hse_hz = int(hse_hz)
        self.tree = self.compute()
        self.lse_ready_at: int | None = None   # the cycle LSERDY rises (LSEON set), None: LSE off

    # -- the low-speed oscillators and the backup domain (RM0390 6.2.4, 6.2.5, 6.3.20, 6.3.21) --

    def read_BDCR(self) -> int:
        v = self.value[0x70] & ~2
        if v & 1 and (v & 4 or self.lse_ready_at is not None and self.board.cycles >= self.lse_ready_at):
            v |= 2   # LSERDY
        return v

    def write_BDCR(self, value: int) -> None:
        old = self.value[0x70]
        if not self.board.pwr.backup_writable():
            if (value ^ old) & 0x1_830D:
                self.board.rules.violate(RuleId.USAGE, f"RCC_BDCR written with PWR_CR.DBP = 0 at PC "
                                         f"{self.board.pc_hex()}: the backup domain is write protected, the chip "
                                         "ignores it")
            return
        if value >> 16 & 1:   # BDRST: the backup domain back to its reset state
            self.value[0x70] = 1 << 16
            self.lse_ready_at = None
            self.board.rtc._backup_reset()
            self.board.rtc.clock_changed()
            return
        sel_old, sel_new = old >> 8 & 3, value >> 8 & 3
        if sel_old and sel_new != sel_old:
            self.board.rules.violate(RuleId.USAGE, f"RCC_BDCR.RTCSEL changed from {sel_old} to {sel_new} at PC "
                                     f"{self.board.pc_hex()}: only a backup domain reset (BDRST) changes it; the "
                                     "chip keeps it")
            value = (value & ~0x300) | sel_old << 8
        if value & 1 and not old & 1:
            hz = self.board.hclk_hz
            self.lse_ready_at = self.board.cycles + (0 if value & 4 else round(self.lse_startup_s * hz))
            self.board.events.schedule(self.lse_ready_at, self.board.rtc.clock_changed)
        elif not value & 1:
            self.lse_ready_at = None
        self.value[0x70] = value & 0x0000_830D
        self.board.rtc.clock_changed()

    def write_CSR(self, value: int) -> None:
        """LSION (LSIRDY follows at once, as the model's other ready bits); RMVF clears the reset flags."""
        v = (self.value[0x74] & 0xFE00_0000) | (value & 1) | (value & 1) << 1
        if value >> 24 & 1:
            v &= 0x00FF_FFFF
        self.value[0x74] = v
        self.board.rtc.clock_changed()

    def lse_ready(self) -> bool:
        return bool(self.read_BDCR() & 2)

    def lsi_ready(self) -> bool:
        return bool(self.value[0x74] & 2)

    def rtcclk_hz(self) -> float:
        """RTCCLK (RCC_BDCR.RTCSEL, RTCEN; HSE / RCC_CFGR.RTCPRE), 0 while off or its oscillator is not ready."""
        bdcr = self.value[0x70]
        if not bdcr >> 15 & 1:
            return 0.0
        sel = bdcr >> 8 & 3
        if sel == 1:
            return float(LSE_HZ) if self.lse_ready() else 0.0
        if sel == 2:
            return float(LSI_HZ) if self.lsi_ready() else 0.0
        if sel == 3:
            pre = self.value[0x08] >> 16 & 31
            return self.hse_hz / pre if pre >= 2 and self.value[0] >> 17 & 1 else 0.0
        return 0.0

    def enabled(self, register: str, bit: int) -> bool:
        return bool(self.value[self.ENABLE_OFFSETS[register]] >> bit & 1)

    # -- registers --

    def write_CR(self, value: int) -> None:
        old = self.value[0x00]
        v = value & 0x150D_00F9 | (old & 0xFF00)             # HSICAL read-only
        for on, rdy in ((0, 1), (16, 17), (24, 25), (26, 27), (28, 29)):
            v = v | (1 << rdy) if v >> on & 1 else v & ~(1 << rdy)
        sw = self.value[0x08] & 3
        if (sw == 2 or sw == 3) and not v >> 24 & 1 and old >> 24 & 1:
            v |= 1 << 24 | 1 << 25                            # the PLL cannot be stopped while it clocks the CPU
            self.board.rules.violate(RuleId.USAGE, f"RCC_CR: PLLOFF while the PLL is SYSCLK (PC {self.board.pc_hex()}): "
                                     "the chip keeps it on")
        self.value[0x00] = v
        if v >> 24 & 1 and not old >> 24 & 1:
            self.check_pll()

    def write_PLLCFGR(self, value: int) -> None:
        if self.value[0x00] >> 24 & 1:
            self.board.rules.violate(RuleId.USAGE, f"RCC_PLLCFGR written with PLLON = 1 at PC {self.board.pc_hex()}: "
                                     "RM0390 says to write it only with the PLL off")
        self.value[0x04] = value & 0x7F43_7FFF

    def bus_write(self, offset: int, size: int, value: int) -> None:
        # A USART's character path in the C hook assumes its clock and character time: the model
        # takes it back first (it is handed over again at the USART's next access).
        for usart in getattr(self.board, "usarts", {}).values():
            usart.take_back()
        adc = getattr(self.board, "adc", None)
        if adc is not None:
            adc.forget_cached_sr()   # its clock may go off: SR reads 0 with a warning then
        super().bus_write(offset, size, value)

    def write_CFGR(self, value: int) -> None:
        sw = value & 3
        ready = {0: True, 1: bool(self.value[0] >> 17 & 1), 2: bool(self.value[0] >> 25 & 1),
                 3: bool(self.value[0] >> 25 & 1)}[sw]
        sws = sw if ready else self.value[0x08] >> 2 & 3
        self.value[0x08] = (value & ~0xC) | (sws << 2)
        self.clock_changed()
        rtc = getattr(self.board, "rtc", None)
        if rtc is not None:
            rtc.clock_changed()   # RTCPRE, or HCLK

    def write_DCKCFGR(self, value: int) -> None:
        self.value[0x8C] = value
        if value >> 24 & 1:
            self.board.rules.violate(RuleId.UNMODELLED, "RCC_DCKCFGR.TIMPRE = 1: timer clock x4 rule not modelled")
        self.clock_changed()

    # -- the tree --

    def pll(self) -> tuple[float, int, int, int, int, int, float]:
        p = self.value[0x04]
        m, n = p & 63, p >> 6 & 511
        pdiv, q, r = 2 * ((p >> 16 & 3) + 1), p >> 24 & 15, p >> 28 & 7
        src = self.hse_hz if p >> 22 & 1 else HSI_HZ
        return src, m, n, pdiv, q, r, (src / m if m else 0.0)

    def compute(self) -> ClockTree:
        cfgr = self.value[0x08]
        sws = cfgr >> 2 & 3
        src, m, n, pdiv, _, r, vin = self.pll()
        vco = vin * n
        sysclk = {0: HSI_HZ, 1: self.hse_hz, 2: int(vco / pdiv) if m else HSI_HZ,
                  3: int(vco / r) if m and r else HSI_HZ}[sws]
        hclk = sysclk // AHB_DIV[cfgr >> 4 & 15]
        d1, d2 = APB_DIV[cfgr >> 10 & 7], APB_DIV[cfgr >> 13 & 7]
        p1, p2 = hclk // d1, hclk // d2
        return ClockTree(sysclk, hclk, p1, p2, p1 if d1 == 1 else 2 * p1, p2 if d2 == 1 else 2 * p2)

    def clock_changed(self) -> None:
        old, self.tree = self.tree, self.compute()
        if self.tree != old:
            self.check_tree()
            self.board.clock_changed(old, self.tree)

    def check_pll(self) -> None:
        src, m, n, pdiv, q, r, vin = self.pll()
        rules, pc = self.board.rules, self.board.pc_hex()
        where = f"RCC_PLLCFGR = {self.value[0x04]:#010x} at PLLON (PC {pc})"
        if not 0.95e6 <= vin <= 2.1e6:
            rules.violate(RuleId.PLL_INPUT, f"{where}: PLL input {src / 1e6:g} MHz / M={m} = {vin / 1e6:.3f} MHz")
        if not (100e6 <= vin * n <= 432e6 and 50 <= n <= 432):
            rules.violate(RuleId.PLL_VCO, f"{where}: VCO {vin * n / 1e6:.1f} MHz (N={n})")
        if r < 2:
            rules.violate(RuleId.PLL_DIVIDERS, f"{where}: PLLR = {r}")
        if q < 2:
            rules.violate(RuleId.PLL_DIVIDERS, f"{where}: PLLQ = {q}")

    def check_tree(self) -> None:
        t, rules, pc = self.tree, self.board.rules, self.board.pc_hex()
        where = f"RCC_CFGR = {self.value[0x08]:#010x} (PC {pc})"
        if t.sysclk_hz > 180e6:
            rules.violate(RuleId.SYSCLK_MAX, f"{where}: SYSCLK {t.sysclk_hz / 1e6:g} MHz")
        if t.hclk_hz > 180e6:
            rules.violate(RuleId.HCLK_MAX, f"{where}: HCLK {t.hclk_hz / 1e6:g} MHz")
        pwr = self.board.pwr
        vos = pwr.value[0x00] >> 14 & 3
        limit = (OVERDRIVE_HCLK_MAX_HZ if pwr.overdrive() else VOS_HCLK_MAX_HZ).get(vos, 120e6)
        if t.hclk_hz > limit:
            rules.violate(RuleId.OVERDRIVE, f"{where}: HCLK {t.hclk_hz / 1e6:g} MHz over {limit / 1e6:g} MHz at "
                          f"PWR_CR.VOS = {vos}, over-drive {'on' if pwr.overdrive() else 'off'}")
        if t.pclk1_hz > 45e6:
            rules.violate(RuleId.APB1_MAX, f"{where}: APB1 {t.pclk1_hz / 1e6:g} MHz")
        if t.pclk2_hz > 90e6:
            rules.violate(RuleId.APB2_MAX, f"{where}: APB2 {t.pclk2_hz / 1e6:g} MHz")
        self.board.flash.check_latency()


class PWR(Peripheral):
    name = "PWR"
    clock = ("APB1ENR", 28)
    regs = (Reg(0x00, "CR", 0x0000_C000), Reg(0x04, "CSR"))

    def backup_writable(self) -> bool:
        """PWR_CR.DBP: the backup domain (RCC_BDCR, the RTC, BKPxR) accepts writes (RM0390 5.1.2)."""
        return bool(self.value[0x00] >> 8 & 1)

    def overdrive(self) -> bool:
        return self.value[0x00] >> 16 & 3 == 3

    def read_CSR(self) -> int:
        cr = self.value[0x00]
        return (self.value[0x04] & ~(7 << 14 | 3 << 16)) | 1 << 14 | (cr >> 16 & 1) << 16 | (cr >> 17 & 1) << 17


# The F446's flash sectors (RM0390 table 4): (start offset, size) of sectors 0-7.
FLASH_SECTORS = tuple((off, size * 1024) for off, size in (
    (0x0_0000, 16), (0x0_4000, 16), (0x0_8000, 16), (0x0_C000, 16), (0x1_0000, 64), (0x2_0000, 128),
    (0x4_0000, 128), (0x6_0000, 128)))
# Erase and program times at x32 parallelism (datasheet DS10693 table 48, typical) [s].
FLASH_ERASE_S = {16 * 1024: 0.25, 64 * 1024: 0.55, 128 * 1024: 1.0}
FLASH_MASS_ERASE_S = 8.0
FLASH_PROGRAM_S = 16e-6
FLASH_KEYS, FLASH_OPTKEYS = (0x4567_0123, 0xCDEF_89AB), (0x0819_2A3B, 0x4C5D_6E7F)
# FLASH_SR bits
EOP, OPERR, WRPERR, PGAERR, PGPERR, PGSERR, BSY = 1, 1 << 1, 1 << 4, 1 << 5, 1 << 6, 1 << 7, 1 << 16
# FLASH_CR bits
PG, SER, MER, STRT, EOPIE, ERRIE, LOCK = 1, 1 << 1, 1 << 2, 1 << 16, 1 << 24, 1 << 25, 1 << 31


class FLASH(Peripheral):
    """ACR (the wait states and the ART accelerator) and programming (RM0390 3.6-3.8): the
    KEYR unlock sequence (0x45670123, 0xCDEF89AB; a wrong key locks CR until reset), CR's PG,
    SER / SNB, MER, PSIZE, STRT and LOCK, SR's BSY, EOP (with EOPIE) and the errors (PGSERR,
    PGPERR, PGAERR, WRPERR), sector erase to 0xFF over the sector map above and programming by
    writes of PSIZE into flash while PG is set, each busy (BSY) for its time in virtual time,
    with the core stalled meanwhile when it runs from flash (as the chip's bus stalls).
    OPTKEYR unlocks OPTCR; programming the option bytes (OPTSTRT) is not modelled."""

    name = "FLASH"
    regs = (Reg(0x00, "ACR"), Reg(0x04, "KEYR"), Reg(0x08, "OPTKEYR"), Reg(0x0C, "SR"), Reg(0x10, "CR", 0x8000_0000),
            Reg(0x14, "OPTCR", 0x0FFF_AAED))

    def __init__(self, board, base: int) -> None:   # type: ignore[no-untyped-def]
        super().__init__(board, base)
        self._key = self._optkey = 0
        self._keys_broken = False
        self.busy_until = 0
        self.programmed_bytes = 0
        self.erased_sectors: list[int] = []

    # -- programming --

    def _busy(self) -> bool:
        return self.board.cycles < self.busy_until

    def _done_at(self, seconds: float) -> None:
        """BSY for `seconds`; the core, fetching from flash, stalls until then (RM0390 3.6.1: a read
        of flash during an erase or a program stalls the bus), unless it runs from SRAM."""
        self.busy_until = self.board.cycles + max(1, round(seconds * self.board.hclk_hz))
        self.board.events.schedule(self.busy_until, self._operation_done)
        if self.board.pc_value() < 0x2000_0000:
            self.board.stall_until(self.busy_until)

    def _operation_done(self) -> None:
        if self.value[0x10] & EOPIE:
            self.value[0x0C] |= EOP
        self._line()

    def _line(self) -> None:
        cr, sr = self.value[0x10], self.value[0x0C]
        self.board.nvic.set_level(IRQ["FLASH"], bool(cr & EOPIE and sr & EOP or cr & ERRIE and sr & OPERR))

    def read_SR(self) -> int:
        return self.value[0x0C] | (BSY if self._busy() else 0)

    def write_SR(self, value: int) -> None:   # rc_w1
        self.value[0x0C] &= ~(value & (EOP | OPERR | WRPERR | PGAERR | PGPERR | PGSERR))
        self._line()

    def write_KEYR(self, value: int) -> None:
        if not self.value[0x10] & LOCK:
            return
        if not self._keys_broken and value == FLASH_KEYS[self._key]:
            self._key += 1
            if self._key == 2:
                self.value[0x10] &= ~LOCK
                self._key = 0
            return
        self._keys_broken, self._key = True, 0
        self.board.rules.violate(RuleId.USAGE, f"FLASH_KEYR: {value:#010x} out of the unlock sequence (0x45670123, "
                                 f"0xCDEF89AB) at PC {self.board.pc_hex()}: the chip answers with a bus error and "
                                 "locks FLASH_CR until the next reset (the model locks it and goes on)")

    def read_KEYR(self) -> int:
        return 0

    def write_OPTKEYR(self, value: int) -> None:
        if value == FLASH_OPTKEYS[self._optkey]:
            self._optkey += 1
            if self._optkey == 2:
                self.value[0x14] &= ~1
                self._optkey = 0
        else:
            self._optkey = 0

    def read_OPTKEYR(self) -> int:
        return 0

    def write_OPTCR(self, value: int) -> None:
        if self.value[0x14] & 1:
            self.board.rules.violate(RuleId.USAGE, f"FLASH_OPTCR written while OPTLOCK is set at PC "
                                     f"{self.board.pc_hex()}: the chip ignores it")
            return
        if value & 2:
            self.board.rules.violate(RuleId.UNMODELLED, f"unmodelled feature: FLASH_OPTCR.OPTSTRT (option byte "
                                     f"programming) at PC {self.board.pc_hex()}", effect="ignored")
        self.value[0x14] = (self.value[0x14] & ~0xFFFF_FFFC) | (value & 0xFFFF_FFFC) | (value & 1)

    def write_CR(self, value: int) -> None:
        cr = self.value[0x10]
        if cr & LOCK:
            if value != cr:
                self.board.rules.violate(RuleId.USAGE, f"FLASH_CR written while LOCK is set (FLASH_KEYR not unlocked) "
                                         f"at PC {self.board.pc_hex()}: the chip ignores it")
            return
        new = value & 0x8301_037F
        self.value[0x10] = new & ~STRT
        if new & STRT:
            self._start(new)
        self._line()

    def _error(self, flag: int, what: str) -> None:
        self.value[0x0C] |= flag
        self._line()
        self.board.rules.violate(RuleId.USAGE, f"FLASH: {what} at PC {self.board.pc_hex()}")

    def _start(self, cr: int) -> None:
        if self._busy():
            self._error(PGSERR, "STRT while BSY (an operation is in progress): PGSERR")
            return
        if cr & MER:
            if self.value[0x14] >> 16 & 0xFF != 0xFF:
                self._error(WRPERR, "mass erase with a write-protected sector (OPTCR.nWRP): WRPERR")
                return
            self.board.flash_erase(0, sum(size for _, size in FLASH_SECTORS))
            self.erased_sectors.extend(range(len(FLASH_SECTORS)))
            self._done_at(FLASH_MASS_ERASE_S)
            return
        if cr & SER:
            snb = cr >> 3 & 15
            if snb >= len(FLASH_SECTORS):
                self._error(PGSERR, f"sector erase of SNB = {snb}: the F446 has sectors 0-7")
                return
            if not self.value[0x14] >> (16 + snb) & 1:
                self._error(WRPERR, f"erase of write-protected sector {snb} (OPTCR.nWRP): WRPERR")
                return
            start, size = FLASH_SECTORS[snb]
            self.board.flash_erase(start, size)
            self.erased_sectors.append(snb)
            self._done_at(FLASH_ERASE_S[size])
            return
        self._error(PGSERR, "STRT with neither SER nor MER: PGSERR")

    def programmed(self, offset: int, size: int, old: bytes, new: int) -> None:
        """A write of `size` bytes at flash offset `offset` while PG is set (the board stores it)."""
        psize = 1 << (self.value[0x10] >> 8 & 3)
        if self._busy():
            self._error(PGSERR, f"flash write at {0x0800_0000 + offset:#010x} while BSY; the model stores it")
        elif size != psize and not (psize == 8 and size == 4):   # x64: HAL writes two words
            self._error(PGPERR, f"{size}-byte flash write at {0x0800_0000 + offset:#010x} with FLASH_CR.PSIZE = "
                        f"{psize} bytes: PGPERR; the model stores it (the chip does not)")
        elif offset % size:
            self._error(PGAERR, f"unaligned flash write at {0x0800_0000 + offset:#010x}: PGAERR; the model stores it")
        elif any(b != 0xFF for b in old):
            self.board.rules.violate(RuleId.USAGE, f"FLASH: write at {0x0800_0000 + offset:#010x} over bytes not "
                                     f"erased ({old.hex()}) at PC {self.board.pc_hex()}: the chip can only clear "
                                     "bits, the model stores the value")
        sector = next(i for i, (start, sz) in enumerate(FLASH_SECTORS) if start <= offset < start + sz)
        if not self.value[0x14] >> (16 + sector) & 1:
            self._error(WRPERR, f"flash write into write-protected sector {sector}: WRPERR")
        self.programmed_bytes += size
        self._done_at(FLASH_PROGRAM_S)

    def write_ACR(self, value: int) -> None:
        """LATENCY (wait states), PRFTEN, ICEN, DCEN set the flash timing the core sees (RM0390 3.5);
        ICRST / DCRST empty the ART caches (they read back as written, as on the chip)."""
        self.value[0x00] = value & 0x1F0F
        self.board.flash_access_changed(value & 15, bool(value >> 8 & 1), bool(value >> 9 & 1),
                                        bool(value >> 10 & 1))
        if value >> 11 & 3:
            self.board.flash_caches_reset(bool(value >> 11 & 1), bool(value >> 12 & 1))
        self.check_latency()

    def check_latency(self) -> None:
        ws = self.value[0x00] & 15
        hclk = self.board.rcc.tree.hclk_hz
        if ws < len(FLASH_WS_HCLK_MAX_HZ) and hclk > FLASH_WS_HCLK_MAX_HZ[ws]:
            needs = next((i for i, f in enumerate(FLASH_WS_HCLK_MAX_HZ) if hclk <= f), None)
            self.board.rules.violate(RuleId.FLASH_WAIT_STATES, f"FLASH_ACR.LATENCY = {ws} WS at HCLK "
                                     f"{hclk / 1e6:g} MHz (needs {needs if needs is not None else 'more than 5'} WS "
                                     f"at 2.7-3.6 V, PC {self.board.pc_hex()})")
