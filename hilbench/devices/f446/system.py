"""f446: the Cortex-M4 system control space and the exception model unicorn does not have.

Registers (one class each): NVIC (ISER ICER ISPR ICPR IABR IPR STIR), SCB (CPUID ICSR VTOR AIRCR
SCR CCR SHPR1-3 SHCSR CFSR HFSR MMFAR BFAR CPACR), SysTick, DWT (CTRL, CYCCNT), FPU (FPCCR
FPCAR FPDSCR), debug (DEMCR, DHCSR) and DBGMCU.

`ExceptionModel` is the Python view of the exception model that runs in C (native/f446hooks.c):
the 8-word frame (26 with the FP context when CONTROL.FPCA is set; the FP registers are written
at entry, which is what lazy stacking leaves in the frame whenever the handler or a context
switch looks, and FPCCR.LSPACT/FPCAR read as lazy stacking sets them), the stack alignment bit,
EXC_RETURN F1/F9/FD/E1/E9/ED, MSP and PSP, priority by group with PRIGROUP, preemption and
tail-chaining, level-sensitive lines re-pending after return. Execution priority includes
PRIMASK, FAULTMASK and BASEPRI, read from the CPU before every translation block while a
pending exception waits on them; unicorn ends a block after each MSR and CPS, so a lowered
mask lets the exception in at the next instruction.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hilbench.core.errors import FirmwareError
from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.mpu import MPURegs
from hilbench.devices.f446.rules import RuleId
from hilbench.devices.f446.regnames import register_at

if TYPE_CHECKING:
    from hilbench.devices.f446.chip import Chip

NUM_IRQS = 97
NMI, HARDFAULT, MEMMANAGE, BUSFAULT, USAGEFAULT, SVCALL, DEBUGMON, PENDSV, SYSTICK = 2, 3, 4, 5, 6, 11, 12, 14, 15
EXC_NAMES = {1: "Reset", NMI: "NMI", HARDFAULT: "HardFault", MEMMANAGE: "MemManage", BUSFAULT: "BusFault",
             USAGEFAULT: "UsageFault", SVCALL: "SVCall", DEBUGMON: "DebugMonitor", PENDSV: "PendSV", SYSTICK: "SysTick"}

# CFSR bits (RM: MMFSR [7:0], BFSR [15:8], UFSR [31:16]).
CFSR_BITS = {0: "IACCVIOL", 1: "DACCVIOL", 3: "MUNSTKERR", 4: "MSTKERR", 5: "MLSPERR", 7: "MMARVALID",
             8: "IBUSERR", 9: "PRECISERR", 10: "IMPRECISERR", 11: "UNSTKERR", 12: "STKERR", 13: "LSPERR",
             15: "BFARVALID", 16: "UNDEFINSTR", 17: "INVSTATE", 18: "INVPC", 19: "NOCP", 24: "UNALIGNED",
             25: "DIVBYZERO"}


def decode_cfsr(cfsr: int) -> str:
    names = [name for bit, name in CFSR_BITS.items() if cfsr >> bit & 1]
    return ", ".join(names) if names else "no fault bits"


def exc_name(n: int) -> str:
    return EXC_NAMES.get(n, f"IRQ{n - 16}" if n >= 16 else f"exception {n}")


class FirmwareFault(FirmwareError):
    """The firmware faulted (HardFault, UsageFault, ...) or asked for something that ends the run."""


class ExceptionModel:
    """Pending, enabled and active exceptions: a view of the C hook's state (native/f446hooks.c),
    which does the entry, the return and the tail-chaining itself."""

    def __init__(self, board: "Chip") -> None:
        import ctypes

        from hilbench.devices.f446.native import library

        self.board = board
        self.lib = library()
        self.st = board.hook_state
        self._uc = board.uc._uch
        self._st = ctypes.byref(self.st)
        self.st.fpccr = 0xC000_0000
        self._levels = self.st.levels   # one view of the array (the hot path reads it per line change)
        self.lib.hb_refresh(self._st)

    # -- state --

    @staticmethod
    def _bits(words: "object") -> int:
        return int.from_bytes(bytes(words), "little")   # type: ignore[call-overload]   # uint32 words, little-endian

    @property
    def enabled(self) -> int:
        return self._bits(self.st.enabled)

    @enabled.setter
    def enabled(self, value: int) -> None:
        for i in range(4):
            self.st.enabled[i] = value >> 32 * i & 0xFFFFFFFF
        self.changed()

    @property
    def pending(self) -> int:
        return self._bits(self.st.pending)

    @pending.setter
    def pending(self, value: int) -> None:
        for i in range(5):
            self.st.pending[i] = value >> 32 * i & 0xFFFFFFFF
        self.changed()

    @property
    def levels(self) -> int:
        return self._bits(self.st.levels)

    @property
    def priority(self):   # type: ignore[no-untyped-def]
        return self.st.priority

    @property
    def active(self) -> list[int]:
        return list(self.st.active[:self.st.n_active])

    @property
    def prigroup(self) -> int:
        return self.st.prigroup

    @prigroup.setter
    def prigroup(self, value: int) -> None:
        self.st.prigroup = value
        self.changed()

    @property
    def entries(self) -> dict[int, int]:
        return {n: c for n, c in enumerate(self.st.entries) if c}

    def group(self, prio: int) -> int:
        return prio & ~((2 << self.prigroup) - 1) & 0xFF

    def best_pending(self) -> tuple[int, int] | None:
        st = self.st
        return (st.best_group, st.best_n) if st.best_n >= 0 else None

    # -- changes --

    def changed(self) -> None:
        self.lib.hb_refresh(self._st)

    def pend(self, n: int) -> None:
        self.lib.hb_pend(self._st, n, 1)

    def unpend(self, n: int) -> None:
        self.lib.hb_pend(self._st, n, 0)

    def set_level(self, irq: int, level: bool) -> None:
        """A peripheral's interrupt line: high pends it (unless it is active: it re-pends on return)."""
        bit = 1 << (irq & 31)
        if bool(self._levels[irq >> 5] & bit) != level:
            self.lib.hb_set_level(self._st, irq, int(level))

    def schedule_raise(self, slot: int, irq: int, cycle: int, period: int = 0) -> None:
        """The C hook raises `irq` at `cycle` itself, then every `period` cycles if not 0 (irq -1: cancel
        the slot; -n for n >= 2: pend exception n). Slots: 0-2 the USARTs, 7 SysTick."""
        self.lib.hb_schedule_raise(self._st, slot, irq, cycle, period)

    def fire_raises(self) -> None:
        if self.st.cycles >= self.st.raise_next:
            self.lib.hb_fire_raises(self._st)

    def waiting(self) -> bool:
        """A pending, enabled exception outranks the active ones (a mask may still hold it off)."""
        return bool(self.st.waiting)

    def wakes_from_sleep(self) -> bool:
        return bool(self.lib.hb_wakes(self._uc, self._st))

    def take(self, return_addr: int) -> int:
        """Enter the best pending exception if it may preempt now: its handler's address, else 0."""
        return self.lib.hb_take(self._uc, self._st, return_addr)



class _Block(Peripheral):
    """A system-control-space block (always clocked)."""

    def __init__(self, board: "Chip", base: int) -> None:
        super().__init__(board, base)
        self.model = board.nvic


class NVICRegs(_Block):
    name = "NVIC"
    size = 0xD00
    regs = tuple([Reg(0x100 + 4 * i, f"ISER{i}") for i in range(8)] + [Reg(0x180 + 4 * i, f"ICER{i}") for i in range(8)]
                 + [Reg(0x200 + 4 * i, f"ISPR{i}") for i in range(8)] + [Reg(0x280 + 4 * i, f"ICPR{i}") for i in range(8)]
                 + [Reg(0x300 + 4 * i, f"IABR{i}") for i in range(8)] + [Reg(0x400 + 4 * i, f"IPR{i}") for i in range(25)]
                 + [Reg(0x004, "ICTR", 2)])

    def bus_read(self, offset: int, size: int) -> int:
        m = self.model
        if 0x100 <= offset < 0x120 or 0x180 <= offset < 0x1A0:
            return (m.enabled >> 8 * (offset & 0x1F)) & ((1 << 8 * size) - 1)
        if 0x200 <= offset < 0x220 or 0x280 <= offset < 0x2A0:
            return (m.pending >> 16 >> 8 * (offset & 0x1F)) & ((1 << 8 * size) - 1)
        if 0x300 <= offset < 0x320:
            act = sum(1 << (n - 16) for n in m.active if n >= 16)
            return (act >> 8 * (offset & 0x1F)) & ((1 << 8 * size) - 1)
        if 0x400 <= offset < 0x400 + NUM_IRQS:
            return int.from_bytes(bytes(m.priority[16 + offset - 0x400:16 + offset - 0x400 + size]), "little")
        return super().bus_read(offset, size)

    def bus_write(self, offset: int, size: int, value: int) -> None:
        m = self.model
        bits = (value & ((1 << 8 * size) - 1)) << 8 * (offset & 0x1F)
        if 0x100 <= offset < 0x120:
            m.enabled |= bits & ((1 << NUM_IRQS) - 1)
        elif 0x180 <= offset < 0x1A0:
            m.enabled &= ~bits
        elif 0x200 <= offset < 0x220:
            m.pending |= (bits & ((1 << NUM_IRQS) - 1)) << 16
        elif 0x280 <= offset < 0x2A0:
            m.pending &= ~(bits << 16)
        elif 0x400 <= offset < 0x400 + NUM_IRQS:
            for i in range(size):
                if offset - 0x400 + i < NUM_IRQS:
                    m.priority[16 + offset - 0x400 + i] = (value >> 8 * i) & 0xF0
        elif 0x300 <= offset < 0x320:
            pass   # IABR is read-only
        else:
            super().bus_write(offset, size, value)
            return
        m.changed()


class SCB(_Block):
    name = "SCB"
    size = 0x100
    regs = (Reg(0x00, "CPUID", 0x410FC241), Reg(0x04, "ICSR"), Reg(0x08, "VTOR"), Reg(0x0C, "AIRCR", 0xFA050000),
            Reg(0x10, "SCR"), Reg(0x14, "CCR", 0x200), Reg(0x18, "SHPR1"), Reg(0x1C, "SHPR2"), Reg(0x20, "SHPR3"),
            Reg(0x24, "SHCSR"), Reg(0x28, "CFSR"), Reg(0x2C, "HFSR"), Reg(0x30, "DFSR"), Reg(0x34, "MMFAR"),
            Reg(0x38, "BFAR"), Reg(0x3C, "AFSR"), Reg(0x88, "CPACR"))

    def cpacr_fp_on(self) -> bool:
        return self.value[0x88] >> 20 & 15 in (0b0101, 0b1111)

    def read_ICSR(self) -> int:
        m = self.model
        best = m.best_pending()
        active, pending = m.active, m.pending   # an RTOS's every critical section reads ICSR: compute each once
        v = (active[-1] if active else 0) | ((best[1] if best else 0) << 12)
        if pending >> 16:
            v |= 1 << 22
        if len(active) <= 1:
            v |= 1 << 11
        v |= (pending >> PENDSV & 1) << 28 | (pending >> SYSTICK & 1) << 26 | (pending >> NMI & 1) << 31
        return v

    def write_ICSR(self, value: int) -> None:
        m = self.model
        if value >> 31 & 1:
            m.pend(NMI)
        if value >> 28 & 1:
            m.pend(PENDSV)
        elif value >> 27 & 1:
            m.unpend(PENDSV)
        if value >> 26 & 1:
            m.pend(SYSTICK)
        elif value >> 25 & 1:
            m.unpend(SYSTICK)

    def write_VTOR(self, value: int) -> None:
        self.value[0x08] = value & 0xFFFFFE00
        self.board.hook_state.vtor = self.value[0x08]

    def write_AIRCR(self, value: int) -> None:
        if value >> 16 != 0x05FA:
            return   # without VECTKEY the write is ignored
        self.model.prigroup = value >> 8 & 7
        self.value[0x0C] = 0xFA050000 | (value & 0x700)
        self.model.changed()
        if value & 4:
            self.board.request_reset(28, f"SCB_AIRCR.SYSRESETREQ at PC {self.board.pc_hex()}")   # SFTRSTF

    def _shpr(self, offset: int, value: int) -> None:
        self.value[offset] = value & 0xF0F0F0F0
        first = 4 + 4 * ((offset - 0x18) // 4)
        for i in range(4):
            self.model.priority[first + i] = (value >> 8 * i) & 0xF0
        self.model.changed()

    def write_SHPR1(self, value: int) -> None:
        self._shpr(0x18, value)

    def write_SHPR2(self, value: int) -> None:
        self._shpr(0x1C, value)

    def write_SHPR3(self, value: int) -> None:
        self._shpr(0x20, value)

    def write_SCR(self, value: int) -> None:
        self.value[0x10] = value & 0x16
        self.board.hook_state.scr = self.value[0x10]

    def write_CCR(self, value: int) -> None:
        """STKALIGN reads 1 (RM0390 / PM0214: fixed on the M4F); DIV_0_TRP makes UDIV/SDIV by zero a
        UsageFault (DIVBYZERO), UNALIGN_TRP an unaligned LDR/STR one (unicorn faults those itself)."""
        self.value[0x14] = (value & 0x31B) | 0x200
        board = self.board
        err = board.nvic.lib.hb_div0_trap(board.uc._uch, board.nvic._st, int(bool(value >> 4 & 1)))
        if err:
            raise FirmwareError(f"unicorn: the SCB_CCR.DIV_0_TRP divide hooks failed (error {err})")

    def write_CFSR(self, value: int) -> None:
        self.value[0x28] &= ~value

    def write_HFSR(self, value: int) -> None:
        self.value[0x2C] &= ~value

    def write_CPUID(self, value: int) -> None:
        pass

    def write_CPACR(self, value: int) -> None:
        self.value[0x88] = value & 0x00F00000
        self.board.fp_access_changed()


class SysTick(_Block):
    """SysTick counted from the cycle clock when looked at; its interrupt is pended by the C hook
    every period (slot 7), so the CPU does not stop for it."""

    name = "SysTick"
    size = 0x10
    regs = (Reg(0x0, "CSR"), Reg(0x4, "RVR"), Reg(0x8, "CVR"), Reg(0xC, "CALIB", 0x4000_0000 | 20_999))
    SLOT = 7

    def __init__(self, board: "Chip", base: int) -> None:
        super().__init__(board, base)
        self.zero0: int | None = None     # cycle of a zero (a wrap to RVR); None: stopped
        self.period = 0                    # cycles between zeros
        self.flag_since = 0                # COUNTFLAG: a zero after this cycle

    def _div(self) -> int:
        return 1 if self.value[0x0] & 4 else 8

    def _next_zero(self, after: int) -> int:
        """The first zero at a cycle > after."""
        assert self.zero0 is not None
        if after < self.zero0:
            return self.zero0
        return self.zero0 + ((after - self.zero0) // self.period + 1) * self.period

    def _arm(self, first_ticks: int | None) -> None:
        """Start counting: the first zero `first_ticks` ticks from now (None: stop)."""
        self.zero0 = None
        rvr = self.value[0x4] & 0xFFFFFF
        if first_ticks is not None and self.value[0x0] & 1 and rvr:
            self.zero0 = self.board.cycles + first_ticks * self._div()
            self.period = (rvr + 1) * self._div()
        self._raise()

    def _raise(self) -> None:
        if self.zero0 is not None and self.value[0x0] & 2:
            self.model.schedule_raise(self.SLOT, -SYSTICK, self._next_zero(self.board.cycles - 1), self.period)
        else:
            self.model.schedule_raise(self.SLOT, -1, 0)

    def _counted(self) -> bool:
        """A zero since the last CSR read (COUNTFLAG)."""
        return self.zero0 is not None and self._next_zero(self.flag_since) <= self.board.cycles

    def read_CSR(self) -> int:
        v = (self.value[0x0] & 7) | (self._counted() << 16)
        self.flag_since = self.board.cycles
        return v

    def write_CSR(self, value: int) -> None:
        was = self.value[0x0] & 1
        if value & 1 and not was:
            self.value[0x0] = value & 7
            cvr = self.value[0x8]
            self.flag_since = self.board.cycles
            self._arm(cvr if cvr else (self.value[0x4] & 0xFFFFFF) + 1)
        elif not value & 1 and was:
            self.value[0x8] = self.read_CVR()
            self.value[0x0] = value & 7
            self._arm(None)
        else:
            self.value[0x0] = value & 7
            self._raise()                  # TICKINT may have changed

    def read_CVR(self) -> int:
        if self.zero0 is None:
            return self.value[0x8]
        left = -(-(self._next_zero(self.board.cycles - 1) - self.board.cycles) // self._div())
        return min(max(left, 0), self.value[0x4] & 0xFFFFFF)

    def write_CVR(self, value: int) -> None:
        self.value[0x8] = 0
        self.flag_since = self.board.cycles
        if self.zero0 is not None:
            self._arm((self.value[0x4] & 0xFFFFFF) + 1)

    def write_RVR(self, value: int) -> None:
        self.value[0x4] = value & 0xFFFFFF
        if self.zero0 is not None:
            # The new reload counts from the next wrap on.
            nxt = self._next_zero(self.board.cycles - 1)
            self.zero0, self.period = nxt, ((value & 0xFFFFFF) + 1) * self._div()
            if not value & 0xFFFFFF:
                self.zero0 = None
            self._raise()

    def clock_changed(self) -> None:
        pass   # it counts HCLK cycles (or HCLK / 8): the same in cycles at any clock


class DWT(_Block):
    name = "DWT"
    size = 0x1000
    regs = (Reg(0x0, "CTRL", 0x4000_0000), Reg(0x4, "CYCCNT"), Reg(0xFB0, "LAR"), Reg(0xFB4, "LSR"))

    def __init__(self, board: "Chip", base: int) -> None:
        super().__init__(board, base)
        self.base_count, self.since = 0, 0

    def running(self) -> bool:
        return bool(self.value[0x0] & 1 and self.board.scs.debug.value[0xC] >> 24 & 1)

    def read_CYCCNT(self) -> int:
        if not self.running():
            return self.base_count
        return (self.base_count + self.board.cycles_now() - self.since) & 0xFFFFFFFF

    def write_CYCCNT(self, value: int) -> None:
        self.base_count, self.since = value, self.board.cycles_now()

    def write_CTRL(self, value: int) -> None:
        self.base_count, self.since = self.read_CYCCNT(), self.board.cycles_now()
        self.value[0x0] = (self.value[0x0] & 0xF000_0000) | (value & 0x0FFF_FFFF)


class DebugRegs(_Block):
    name = "CoreDebug"
    size = 0x10
    regs = (Reg(0x0, "DHCSR"), Reg(0x4, "DCRSR"), Reg(0x8, "DCRDR"), Reg(0xC, "DEMCR"))

    def write_DEMCR(self, value: int) -> None:
        dwt = self.board.scs.dwt
        count = dwt.read_CYCCNT()
        self.value[0xC] = value
        dwt.base_count, dwt.since = count, self.board.cycles_now()

    def write_DHCSR(self, value: int) -> None:
        pass


class FPURegs(_Block):
    name = "FPU"
    size = 0x10
    regs = (Reg(0x4, "FPCCR", 0xC000_0000), Reg(0x8, "FPCAR"), Reg(0xC, "FPDSCR"))

    def read_FPCCR(self) -> int:
        return self.board.hook_state.fpccr

    def read_FPCAR(self) -> int:
        return self.board.hook_state.fpcar

    def write_FPCCR(self, value: int) -> None:
        self.board.hook_state.fpccr = value & 0xC000_01FB

    def write_FPCAR(self, value: int) -> None:
        self.board.hook_state.fpcar = value & ~7


class STIR(_Block):
    name = "NVIC_STIR"
    size = 0x4
    regs = (Reg(0x0, "STIR"),)

    def write_STIR(self, value: int) -> None:
        if value & 0x1FF < NUM_IRQS:
            self.model.pend(16 + (value & 0x1FF))


class DBGMCU(_Block):
    name = "DBGMCU"
    size = 0x10
    regs = (Reg(0x0, "IDCODE", 0x1000_6421), Reg(0x4, "CR"), Reg(0x8, "APB1_FZ"), Reg(0xC, "APB2_FZ"))

    def write_IDCODE(self, value: int) -> None:
        pass


class SystemSpace:
    """The PPB (0xE000_0000-0xE00F_FFFF): routes to the blocks above."""

    def __init__(self, board: "Chip") -> None:
        self.board = board
        self.nvic = NVICRegs(board, 0xE000E000)
        self.systick = SysTick(board, 0xE000E010)
        self.scb = SCB(board, 0xE000ED00)
        self.debug = DebugRegs(board, 0xE000EDF0)
        self.stir = STIR(board, 0xE000EF00)
        self.fpu = FPURegs(board, 0xE000EF30)
        self.dwt = DWT(board, 0xE0001000)
        self.dbgmcu = DBGMCU(board, 0xE0042000)
        self.mpu = MPURegs(board, 0xE000ED90)
        self.blocks = sorted((self.systick, self.scb, self.debug, self.stir, self.fpu, self.dwt, self.dbgmcu, self.nvic,
                              self.mpu), key=lambda b: b.size)

    def _find(self, offset: int) -> tuple[_Block | None, int]:
        addr = 0xE0000000 + offset
        for block in self.blocks:
            if block.base <= addr < block.base + block.size:
                return block, addr - block.base
        return None, addr

    def read(self, offset: int, size: int) -> int:
        block, rel = self._find(offset)
        if block is None:
            self._nothing("read", rel, size)
            return 0
        return block.bus_read(rel, size)

    def write(self, offset: int, size: int, value: int) -> None:
        block, rel = self._find(offset)
        if block is None:
            self._nothing("write", rel, size)
            return
        block.bus_write(rel, size, value)

    def _nothing(self, what: str, addr: int, size: int) -> None:
        found = register_at(addr)
        reg = f"{found[0]}_{found[1]} ({addr:#010x}" if found else f"{addr:#010x} (no register there"
        self.board.rules.violate(RuleId.UNMODELLED, f"unmodelled register: {size}-byte {what} of {reg}; "
                                 f"system control space, not modelled) at PC {self.board.pc_hex()}",
                                 effect="read as 0" if what == "read" else "ignored")
