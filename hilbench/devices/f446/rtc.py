"""f446: the real-time clock (RM0390 chapter 26) and its backup registers.

The calendar (TR, DR, SSR) counts in virtual time from RTCCLK (RCC_BDCR.RTCSEL: LSE, LSI or
HSE / RCC_CFGR.RTCPRE) through the asynchronous and synchronous prescalers (PRER: ck_apre =
RTCCLK / (PREDIV_A + 1), ck_spre = ck_apre / (PREDIV_S + 1), 1 Hz with ST's values), while
RCC_BDCR.RTCEN is set, the clock is ready and INIT is clear. Registers are write protected
until WPR receives 0xCA then 0x53 (any other value locks again), and the whole backup domain
needs PWR_CR.DBP: a protected write is ignored, as on the chip, with a warning. INIT stops the
calendar and sets INITF; TR, DR and PRER are written then; clearing INIT restarts it, and RSF
is set at the next read of ISR (the shadow registers' 2-RTCCLK copy is not timed). TR and DR
read the calendar as it is now (the shadow registers are always in step: BYPSHAD either way).

Alarms A and B (ALRMxR: seconds, minutes, hours, date or weekday, each with its mask bit) are
compared at every second of the calendar; a match sets ALRxF and, with ALRxIE, an edge on EXTI
line 17 (RTC_Alarm, IRQ 41). The wakeup timer (WUTR, WUCKSEL: RTCCLK / 16, 8, 4, 2 or ck_spre,
with or without 2^16 added) sets WUTF every (WUT + 1) ticks of its clock once WUTE is set, and
with WUTIE an edge on EXTI line 22 (RTC_WKUP, IRQ 3). ALRAWF, ALRBWF and WUTWF read 1 while
the alarm or timer is disabled. The 20 backup registers BKP0R-BKP19R keep their values over a
system reset (a backup domain reset, RCC_BDCR.BDRST, clears them and the RTC).

Not modelled (stops the run, or a warning under --lenient): the 12-hour format (CR.FMT), the
time stamp and tamper inputs (CR.TSE, TAFCR beyond the alarm output type), the calibration
output and alarm output (COE, OSEL), the daylight-saving steps (ADD1H, SUB1H), the shift
(SHIFTR), digital and smooth calibration (CALIBR, CALR), coarse calibration (DCE), and alarm
sub-second comparison (ALRMxSSR.MASKSS other than 0).
"""

from __future__ import annotations

import datetime as dt
import math

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.events import Event
from hilbench.devices.f446.rules import RuleId

# ISR bits
ALRAWF, ALRBWF, WUTWF, SHPF, INITS, RSF, INITF, INIT = (1 << i for i in range(8))
ALRAF, ALRBF, WUTF = 1 << 8, 1 << 9, 1 << 10
ISR_RC_W0 = ALRAF | ALRBF | WUTF | 1 << 11 | 1 << 12 | 1 << 13 | 1 << 14 | RSF   # cleared by writing 0
# CR bits
FMT, DCE, ALRAE, ALRBE, WUTE, TSE, ALRAIE, ALRBIE, WUTIE, TSIE = (1 << 6, 1 << 7, 1 << 8, 1 << 9, 1 << 10, 1 << 11,
                                                                 1 << 12, 1 << 13, 1 << 14, 1 << 15)
CR_UNMODELLED = {FMT: "FMT (12-hour format)", DCE: "DCE (coarse digital calibration)", TSE: "TSE (time stamp)",
                 TSIE: "TSIE (time stamp interrupt)", 1 << 16: "ADD1H (daylight saving)",
                 1 << 17: "SUB1H (daylight saving)", 1 << 23: "COE (calibration output)",
                 3 << 21: "OSEL (alarm/wakeup output on RTC_AF1)"}
PROTECTED = frozenset((0x00, 0x04, 0x08, 0x10, 0x14, 0x18, 0x1C, 0x20, 0x2C, 0x3C, 0x44, 0x48))
WPR_KEYS = (0xCA, 0x53)
TAFCR_ALARMOUTTYPE = 1 << 18
N_BKP = 20
BCD_BAD = -1
TICK_EPS = 1e-6   # an event at the ceiling cycle of a tick boundary sees the boundary passed


def _bcd(value: int) -> int:
    tens, units = value >> 4, value & 15
    return BCD_BAD if units > 9 or tens > 9 else 10 * tens + units


def _to_bcd(value: int) -> int:
    return (value // 10) << 4 | value % 10


class RTC(Peripheral):
    name = "RTC"
    regs = (Reg(0x00, "TR"), Reg(0x04, "DR", 0x2101), Reg(0x08, "CR"), Reg(0x0C, "ISR", 0x7),
            Reg(0x10, "PRER", 0x007F_00FF), Reg(0x14, "WUTR", 0xFFFF), Reg(0x18, "CALIBR"), Reg(0x1C, "ALRMAR"),
            Reg(0x20, "ALRMBR"), Reg(0x24, "WPR"), Reg(0x28, "SSR"), Reg(0x2C, "SHIFTR"), Reg(0x30, "TSTR"),
            Reg(0x34, "TSDR"), Reg(0x38, "TSSSR"), Reg(0x3C, "CALR"), Reg(0x40, "TAFCR"), Reg(0x44, "ALRMASSR"),
            Reg(0x48, "ALRMBSSR"), *(Reg(0x50 + 4 * i, f"BKP{i}R") for i in range(N_BKP)))

    def __init__(self, board, base: int) -> None:   # type: ignore[no-untyped-def]
        super().__init__(board, base)
        self._writers.update({0x50 + 4 * i: self._write_bkp(0x50 + 4 * i) for i in range(N_BKP)})
        self._backup_reset()

    def _backup_reset(self) -> None:
        """The backup domain's reset (power-on or RCC_BDCR.BDRST): the RTC and BKPxR to their reset values."""
        Peripheral.reset(self)
        self._key = 0                              # WPR: 0 locked, 1 after 0xCA, 2 unlocked
        self._cal = dt.datetime(2000, 1, 1)        # the calendar at the origin (a second boundary)
        self._weekday = 1                          # WDU at the origin (1 = Monday ... 7 = Sunday)
        self._sub = 0                              # ck_apre ticks into that second at the origin
        self._acc_ticks = 0.0                      # RTCCLK ticks counted up to _acc_cycle
        self._acc_cycle = self.board.cycles
        self._rtcclk, self._hclk = 0.0, 1          # the rates in effect since _acc_cycle
        self._running = False
        self._cal_ticks = 0.0                      # the tick count at the calendar's origin
        self._second_event: Event | None = None
        self._wakeup_event: Event | None = None
        self._wut_start = 0.0                      # RTCCLK ticks when WUTE was set
        self._wut_count = 0                        # wakeups since
        self._alarm_line = self._wakeup_line = False

    def reset(self) -> None:
        """A system reset leaves the backup domain as it is (RM0390 5.1.2): the calendar runs on
        (the board keeps this RTC over a reset)."""

    # -- the clock --

    def _ticks_now(self) -> float:
        """RTCCLK ticks counted since the backup domain's reset, at the current cycle."""
        if not self._running:
            return self._acc_ticks
        return self._acc_ticks + (self.board.cycles - self._acc_cycle) * self._rtcclk / self._hclk

    def _cycle_of(self, ticks: float) -> int:
        return self._acc_cycle + max(0, math.ceil((ticks - self._acc_ticks) * self._hclk / self._rtcclk))

    def _prescalers(self) -> tuple[int, int]:
        prer = self.value[0x10]
        return (prer >> 16 & 0x7F) + 1, (prer & 0x7FFF) + 1

    def clock_changed(self) -> None:
        """HCLK, RTCCLK, RTCEN or INIT changed: count on at the new rates from now."""
        self._acc_ticks, self._acc_cycle = self._ticks_now(), self.board.cycles
        self._rtcclk, self._hclk = self.board.rcc.rtcclk_hz(), self.board.rcc.tree.hclk_hz
        self._running = self._rtcclk > 0 and not self.value[0x0C] & INIT
        self._reschedule()

    # -- the calendar --

    def _now(self) -> tuple[dt.datetime, int, int]:
        """(calendar, weekday, ck_apre ticks into the second) now."""
        a, s = self._prescalers()
        seconds, sub = divmod(self._sub + int((self._ticks_now() - self._cal_ticks + TICK_EPS) // a), s)
        if not seconds:
            return self._cal, self._weekday, sub
        cal = self._cal + dt.timedelta(seconds=seconds)
        days = (cal.date() - self._cal.date()).days
        return cal, (self._weekday - 1 + days) % 7 + 1, sub

    def _freeze(self) -> None:
        """The calendar as it is now becomes its origin (before INIT or a prescaler change)."""
        self._cal, self._weekday, self._sub = self._now()
        self._cal_ticks = self._ticks_now()

    def read_TR(self) -> int:
        cal = self._now()[0]
        return _to_bcd(cal.hour) << 16 | _to_bcd(cal.minute) << 8 | _to_bcd(cal.second)

    def read_DR(self) -> int:
        cal, wd, _ = self._now()
        return _to_bcd(cal.year - 2000) << 16 | wd << 13 | _to_bcd(cal.month) << 8 | _to_bcd(cal.day)

    def read_SSR(self) -> int:
        _, s = self._prescalers()
        return s - 1 - self._now()[2]

    def _set_calendar(self, tr: int | None = None, dr: int | None = None) -> None:
        cal, wd, _ = self._now()
        try:
            if tr is not None:
                h, m, sec = _bcd(tr >> 16 & 0x3F), _bcd(tr >> 8 & 0x7F), _bcd(tr & 0x7F)
                cal = cal.replace(hour=h, minute=m, second=sec)
            if dr is not None:
                y, mo, d = _bcd(dr >> 16 & 0xFF), _bcd(dr >> 8 & 0x1F), _bcd(dr & 0x3F)
                cal = cal.replace(year=2000 + y, month=mo, day=d)
                wd = dr >> 13 & 7 or wd
        except ValueError:
            self.board.rules.violate(RuleId.USAGE, f"RTC_{'TR' if tr is not None else 'DR'} written with an invalid "
                                     f"BCD time or date ({tr if tr is not None else dr:#010x}) at PC "
                                     f"{self.board.pc_hex()}: the model keeps the calendar as it was")
            return
        self._cal, self._weekday, self._sub = cal, wd, 0
        self._cal_ticks = self._ticks_now()

    # -- register writes --

    def bus_write(self, offset: int, size: int, value: int) -> None:
        word = offset & ~3
        if word in self.value and not self.board.pwr.backup_writable():
            self.board.rules.violate(RuleId.USAGE, f"RTC_{self.reg_name[word]} written with PWR_CR.DBP = 0 at PC "
                                     f"{self.board.pc_hex()}: the backup domain is write protected, the chip "
                                     "ignores it")
            return
        if word in PROTECTED and self._key != 2:
            self.board.rules.violate(RuleId.USAGE, f"RTC_{self.reg_name[word]} written while RTC_WPR is locked "
                                     f"(write 0xCA then 0x53 first) at PC {self.board.pc_hex()}: the chip ignores it")
            return
        super().bus_write(offset, size, value)

    def _write_bkp(self, offset: int):   # type: ignore[no-untyped-def]
        def write(value: int) -> None:
            self.value[offset] = value
        return write

    def write_WPR(self, value: int) -> None:
        value &= 0xFF
        self._key = 1 if value == WPR_KEYS[0] else 2 if value == WPR_KEYS[1] and self._key == 1 else 0

    def read_WPR(self) -> int:
        return 0

    def _in_init(self, reg: str) -> bool:
        if self.value[0x0C] & INITF:
            return True
        self.board.rules.violate(RuleId.USAGE, f"RTC_{reg} written outside initialisation mode (ISR.INITF = 0) at "
                                 f"PC {self.board.pc_hex()}: the chip ignores it")
        return False

    def write_TR(self, value: int) -> None:
        if self._in_init("TR"):
            self._set_calendar(tr=value & 0x007F_7F7F)
            if value >> 22 & 1:
                self._unmodelled_feature("TR.PM (12-hour format)")

    def write_DR(self, value: int) -> None:
        if self._in_init("DR"):
            self._set_calendar(dr=value & 0x00FF_FF3F)

    def write_PRER(self, value: int) -> None:
        if self._in_init("PRER"):
            self._freeze()
            self.value[0x10] = value & 0x007F_7FFF

    def write_ISR(self, value: int) -> None:
        isr = self.value[0x0C]
        if (value ^ isr) & INIT and self._key != 2:
            self.board.rules.violate(RuleId.USAGE, f"RTC_ISR.INIT written while RTC_WPR is locked at PC "
                                     f"{self.board.pc_hex()}: the chip ignores it")
            value = (value & ~INIT) | (isr & INIT)
        isr &= value | ~ISR_RC_W0
        if value & INIT and not isr & INIT:
            self._freeze()
            isr |= INIT | (INITF if self.board.rcc.rtcclk_hz() > 0 else 0)
            isr &= ~RSF
        elif not value & INIT and isr & INIT:
            isr &= ~(INIT | INITF)
        self.value[0x0C] = isr
        self.clock_changed()

    def read_ISR(self) -> int:
        isr = self.value[0x0C]
        if self._running:
            isr |= RSF     # the shadow registers are copied every two RTCCLK periods
        if isr & INIT and not isr & INITF and self.board.rcc.rtcclk_hz() > 0:
            isr |= INITF
        cr = self.value[0x08]
        isr = isr & ~(ALRAWF | ALRBWF | WUTWF)
        isr |= (0 if cr & ALRAE else ALRAWF) | (0 if cr & ALRBE else ALRBWF) | (0 if cr & WUTE else WUTWF)
        if self._now()[0].year != 2000:
            isr |= INITS
        self.value[0x0C] = isr
        return isr

    def write_CR(self, value: int) -> None:
        for bits, what in CR_UNMODELLED.items():
            if value & bits:
                self._unmodelled_feature(f"CR.{what}")
        old = self.value[0x08]
        if value & WUTE and not old & WUTE:
            self._wut_start, self._wut_count = self._ticks_now(), 0
        self.value[0x08] = value & 0x00FF_FF7F
        self._reschedule()
        self._line()

    def write_WUTR(self, value: int) -> None:
        if self.value[0x08] & WUTE:
            self.board.rules.violate(RuleId.USAGE, f"RTC_WUTR written with CR.WUTE = 1 (WUTWF = 0) at PC "
                                     f"{self.board.pc_hex()}: the chip ignores it")
            return
        self.value[0x14] = value & 0xFFFF

    def _write_alarm(self, offset: int, enable: int, name: str, value: int) -> None:
        if self.value[0x08] & enable:
            self.board.rules.violate(RuleId.USAGE, f"RTC_{name} written with the alarm enabled (its write flag 0) at "
                                     f"PC {self.board.pc_hex()}: the chip ignores it")
            return
        if value >> 22 & 1:
            self._unmodelled_feature(f"{name}.PM (12-hour format)")
        self.value[offset] = value

    def write_ALRMAR(self, value: int) -> None:
        self._write_alarm(0x1C, ALRAE, "ALRMAR", value)

    def write_ALRMBR(self, value: int) -> None:
        self._write_alarm(0x20, ALRBE, "ALRMBR", value)

    def _write_ss(self, offset: int, name: str, value: int) -> None:
        if value >> 24 & 15:
            self._unmodelled_feature(f"{name}.MASKSS = {value >> 24 & 15} (sub-second alarm comparison)")
        self.value[offset] = value & 0x0F00_7FFF

    def write_ALRMASSR(self, value: int) -> None:
        self._write_ss(0x44, "ALRMASSR", value)

    def write_ALRMBSSR(self, value: int) -> None:
        self._write_ss(0x48, "ALRMBSSR", value)

    def write_TAFCR(self, value: int) -> None:
        if value & ~TAFCR_ALARMOUTTYPE:
            self._unmodelled_feature(f"TAFCR = {value:#010x} (tamper detection, time stamp, PC13 output)")
        self.value[0x40] = value & 0x00FF_FFFF

    def _zero_only(self, name: str, offset: int, value: int) -> None:
        if value:
            self._unmodelled_feature(f"{name} = {value:#010x} (calibration / shift)")
        self.value[offset] = value

    def write_CALIBR(self, value: int) -> None:
        self._zero_only("CALIBR", 0x18, value)

    def write_CALR(self, value: int) -> None:
        self._zero_only("CALR", 0x3C, value)

    def write_SHIFTR(self, value: int) -> None:
        self._zero_only("SHIFTR", 0x2C, value)

    def write_SSR(self, value: int) -> None:
        pass   # read-only

    def _unmodelled_feature(self, what: str) -> None:
        self.board.rules.violate(RuleId.UNMODELLED, f"unmodelled feature: RTC_{what} at PC {self.board.pc_hex()}",
                                 effect="the model goes on without it")

    # -- alarms and the wakeup timer --

    def _reschedule(self) -> None:
        for event in (self._second_event, self._wakeup_event):
            if event is not None:
                event.cancel()
        self._second_event = self._wakeup_event = None
        if not self._running:
            return
        cr = self.value[0x08]
        a, s = self._prescalers()
        if cr & (ALRAE | ALRBE):
            # the next second boundary of the calendar
            apre_now = self._sub + int((self._ticks_now() - self._cal_ticks + TICK_EPS) // a)
            ticks = self._cal_ticks + ((apre_now // s + 1) * s - self._sub) * a
            self._second_event = self.board.events.schedule(self._cycle_of(ticks), self._second_tick)
        if cr & WUTE:
            period = self._wut_period(a, s)
            ticks = self._wut_start + (self._wut_count + 1) * period
            self._wakeup_event = self.board.events.schedule(self._cycle_of(ticks), self._wakeup)

    def _wut_period(self, a: int, s: int) -> float:
        cr, wut = self.value[0x08], self.value[0x14] + 1
        sel = cr & 7
        if sel < 4:
            return wut * (16 >> sel)
        return (wut + (65536 if sel >= 6 else 0)) * a * s

    def _second_tick(self) -> None:
        self._second_event = None
        cal, wd, _ = self._now()
        cr, isr = self.value[0x08], self.value[0x0C]
        for enable, offset, flag in ((ALRAE, 0x1C, ALRAF), (ALRBE, 0x20, ALRBF)):
            if cr & enable and self._matches(self.value[offset], cal, wd):
                isr |= flag
        self.value[0x0C] = isr
        self._line()
        self._reschedule()

    @staticmethod
    def _matches(alarm: int, cal: dt.datetime, weekday: int) -> bool:
        if not alarm >> 7 & 1 and _bcd(alarm & 0x7F) != cal.second:
            return False
        if not alarm >> 15 & 1 and _bcd(alarm >> 8 & 0x7F) != cal.minute:
            return False
        if not alarm >> 23 & 1 and _bcd(alarm >> 16 & 0x3F) != cal.hour:
            return False
        if not alarm >> 31 & 1:
            if alarm >> 30 & 1:
                return (alarm >> 24 & 15) == weekday
            return _bcd(alarm >> 24 & 0x3F) == cal.day
        return True

    def _wakeup(self) -> None:
        self._wakeup_event = None
        self._wut_count += 1
        self.value[0x0C] |= WUTF
        self._line()
        self._reschedule()

    def _line(self) -> None:
        """The EXTI lines 17 (alarms) and 22 (wakeup) see a rising edge when a flag with its enable rises."""
        cr, isr = self.value[0x08], self.value[0x0C]
        alarm = bool(cr & ALRAIE and isr & ALRAF or cr & ALRBIE and isr & ALRBF)
        wakeup = bool(cr & WUTIE and isr & WUTF)
        exti = self.board.exti
        if alarm and not self._alarm_line:
            exti.line_edge(17)
        if wakeup and not self._wakeup_line:
            exti.line_edge(22)
        self._alarm_line, self._wakeup_line = alarm, wakeup
