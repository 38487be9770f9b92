"""f446: the Cortex-M4 system control space and the exception model unicorn does not have.

Registers (one class each): NVIC (ISER ICER ISPR ICPR IABR IPR STIR), SCB (CPUID ICSR VTOR AIRCR
SCR CCR SHPR1-3 SHCSR CFSR HFSR MMFAR BFAR CPACR), SysTick, DWT (CTRL, CYCCNT), FPU (FPCCR
FPCAR FPDSCR), debug (DEMCR, DHCSR) and DBGMCU.

`ExceptionModel` does what the core does on exception entry and return: the 8-word frame (26
with the FP context when CONTROL.FPCA is set; the FP registers are written at entry, which is
what lazy stacking leaves in the frame whenever the handler or a context switch looks), the
stack alignment bit, EXC_RETURN F1/F9/FD/E1/E9/ED, MSP and PSP, priority by group with
PRIGROUP, preemption and tail-chaining, level-sensitive lines re-pending after return.
Execution priority includes PRIMASK, FAULTMASK and BASEPRI, read from the CPU when a pending
exception waits on them: the board checks before every translation block, and unicorn ends a
block after each MSR and CPS, so a lowered mask lets the exception in at the next instruction.
"""

from __future__ import annotations

import struct
from typing import TYPE_CHECKING

from unicorn.arm_const import (UC_ARM_REG_APSR, UC_ARM_REG_BASEPRI, UC_ARM_REG_CONTROL, UC_ARM_REG_FAULTMASK,
                               UC_ARM_REG_FPSCR, UC_ARM_REG_IPSR, UC_ARM_REG_LR, UC_ARM_REG_MSP, UC_ARM_REG_PRIMASK,
                               UC_ARM_REG_PSP, UC_ARM_REG_R0, UC_ARM_REG_R1, UC_ARM_REG_R2, UC_ARM_REG_R3,
                               UC_ARM_REG_R12, UC_ARM_REG_S0, UC_ARM_REG_SP, UC_ARM_REG_XPSR)

from hilbench.errors import FirmwareError
from hilbench.mcu.f446.bus import Peripheral, Reg
from hilbench.mcu.f446.events import Event
from hilbench.mcu.f446.rules import RuleId

if TYPE_CHECKING:
    from hilbench.mcu.f446.board import Board

NUM_IRQS = 97
NMI, HARDFAULT, MEMMANAGE, BUSFAULT, USAGEFAULT, SVCALL, DEBUGMON, PENDSV, SYSTICK = 2, 3, 4, 5, 6, 11, 12, 14, 15
EXC_NAMES = {1: "Reset", NMI: "NMI", HARDFAULT: "HardFault", MEMMANAGE: "MemManage", BUSFAULT: "BusFault",
             USAGEFAULT: "UsageFault", SVCALL: "SVCall", DEBUGMON: "DebugMonitor", PENDSV: "PendSV", SYSTICK: "SysTick"}
VALID_EXC_RETURN = (0xFFFFFFF1, 0xFFFFFFF9, 0xFFFFFFFD, 0xFFFFFFE1, 0xFFFFFFE9, 0xFFFFFFED)
BASIC = (UC_ARM_REG_R0, UC_ARM_REG_R1, UC_ARM_REG_R2, UC_ARM_REG_R3, UC_ARM_REG_R12, UC_ARM_REG_LR)
FP_REGS = tuple(UC_ARM_REG_S0 + i for i in range(16)) + (UC_ARM_REG_FPSCR,)
ENTRY_CYCLES, EXIT_CYCLES, TAILCHAIN_CYCLES = 12, 10, 6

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
    """Pending, enabled and active exceptions; entry, return and tail-chaining on unicorn's registers."""

    def __init__(self, board: "Board") -> None:
        self.board = board
        self.enabled = 0                     # IRQ bits (ISER)
        self.pending = 0                     # exception-number bits
        self.levels = 0                      # IRQ lines a peripheral holds high
        self.priority = bytearray(16 + NUM_IRQS)
        self.active: list[int] = []
        self.prigroup = 0
        self.entries: dict[int, int] = {}
        self._best: tuple[int, int] | None = None   # (group priority, number) of the best pending
        self._active = 256
        self._waiting = False

    # -- priorities --

    def group(self, prio: int) -> int:
        return prio & ~((2 << self.prigroup) - 1) & 0xFF

    def prio_of(self, n: int) -> int:
        if n == HARDFAULT:
            return -1
        if n == NMI:
            return -2
        return self.priority[n]

    def active_priority(self) -> int:
        best = 256
        for n in self.active:
            p = self.prio_of(n)
            p = p if p < 0 else self.group(p)
            best = min(best, p)
        return best

    def execution_priority(self) -> int:
        """Active exceptions, then BASEPRI, PRIMASK and FAULTMASK read from the CPU."""
        uc = self.board.uc
        prio = self.active_priority()
        primask, basepri, faultmask = uc.reg_read_batch((UC_ARM_REG_PRIMASK, UC_ARM_REG_BASEPRI, UC_ARM_REG_FAULTMASK))
        if basepri & 0xF0:
            prio = min(prio, self.group(basepri & 0xF0))
        if primask & 1:
            prio = min(prio, 0)
        if faultmask & 1:
            prio = min(prio, -1)
        return prio

    # -- pending --

    def changed(self) -> None:
        self._refresh()

    def _refresh(self) -> None:
        """Recompute the best pending exception and publish what the block hook needs."""
        best: tuple[int, int, int] | None = None
        bits, enabled = self.pending, self.enabled << 16
        n = 0
        while bits:
            if bits & 1 and (n < 16 or enabled >> n & 1):
                p = self.prio_of(n)
                key = (p if p < 0 else self.group(p), p, n)
                if best is None or key < best:
                    best = key
            bits >>= 1
            n += 1
        self._best = (best[0], best[2]) if best is not None else None
        self._active = self.active_priority()
        self._waiting = self._best is not None and self._best[0] < self._active
        st = self.board.hook_state
        st.check_irq = int(self._waiting)
        st.wait_group = self._best[0] if self._best is not None else 1 << 20
        st.active_prio = self._active
        st.group_mask = ~((2 << self.prigroup) - 1) & 0xFF

    def best_pending(self) -> tuple[int, int] | None:
        """(group priority, exception number) of the pending exception that would go first."""
        return self._best

    def pend(self, n: int) -> None:
        if not self.pending >> n & 1:
            self.pending |= 1 << n
            self._refresh()

    def unpend(self, n: int) -> None:
        if self.pending >> n & 1:
            self.pending &= ~(1 << n)
            self._refresh()

    def set_level(self, irq: int, level: bool) -> None:
        """A peripheral's interrupt line: high pends it (unless it is active: it re-pends on return)."""
        bit = 1 << irq
        if level:
            if not self.levels & bit:
                self.levels |= bit
                if 16 + irq not in self.active:
                    self.pend(16 + irq)
        else:
            self.levels &= ~bit

    def takeable(self) -> int | None:
        """The exception to take now, if one may preempt what runs."""
        if not self._waiting:
            return None
        best = self._best
        assert best is not None
        if best[0] < self.execution_priority():
            return best[1]
        return None

    def waiting(self) -> bool:
        """A pending, enabled exception could preempt the active ones (a mask may still hold it off)."""
        return self._waiting

    def wakes_from_sleep(self) -> bool:
        """WFI wakes on a pending interrupt that would preempt, PRIMASK aside."""
        best = self.best_pending()
        if best is None or best[0] >= self.active_priority():
            return False
        basepri = self.board.uc.reg_read(UC_ARM_REG_BASEPRI) & 0xF0
        return not basepri or best[0] < self.group(basepri)

    # -- entry and return --

    def enter(self, n: int, return_addr: int) -> int:
        """Push the frame of what runs now, switch to handler mode; returns the handler's address."""
        board, uc = self.board, self.board.uc
        self.pending &= ~(1 << n)
        regs = uc.reg_read_batch(BASIC + (UC_ARM_REG_SP, UC_ARM_REG_CONTROL, UC_ARM_REG_XPSR))
        sp, control, xpsr = regs[6], regs[7], regs[8]
        thread = not self.active
        fpca = bool(control & 4)
        on_psp = thread and bool(control & 2)
        words = 26 if fpca else 8
        align = sp >> 2 & 1
        frame_sp = (sp - 4 * words) & ~4 & 0xFFFFFFFF
        board.check_stack(frame_sp, n, on_psp)
        stacked_xpsr = (xpsr & ~(1 << 9) & ~0x1FF) | (self.active[-1] if self.active else 0) | 1 << 24 | align << 9
        frame = struct.pack("<8I", *regs[:6], return_addr & ~1, stacked_xpsr)
        if fpca:
            frame += struct.pack("<17I", *uc.reg_read_batch(FP_REGS)) + b"\0\0\0\0"
            board.scs.fpu.lazy_frame(frame_sp + 32)
        uc.mem_write(frame_sp, frame)
        exc_return = 0xFFFFFFE1 if fpca else 0xFFFFFFF1
        if thread:
            exc_return |= 8 | (4 if on_psp else 0)
        if on_psp:
            uc.reg_write(UC_ARM_REG_SP, frame_sp)                     # PSP
            uc.reg_write(UC_ARM_REG_CONTROL, control & ~6)            # thread mode: SPSEL 0 swaps to MSP
        else:
            uc.reg_write_batch(((UC_ARM_REG_SP, frame_sp), (UC_ARM_REG_CONTROL, control & ~4)))
        uc.reg_write_batch(((UC_ARM_REG_IPSR, n), (UC_ARM_REG_LR, exc_return)))
        self.active.append(n)
        self._refresh()
        self.entries[n] = self.entries.get(n, 0) + 1
        board.cycles += ENTRY_CYCLES
        return board.read_vector(n)

    def exception_return(self, exc_return: int) -> int:
        """The handler branched to EXC_RETURN: pop the frame; returns the address to go on at."""
        board, uc = self.board, self.board.uc
        exc_return &= 0xFFFFFFFF
        if exc_return not in VALID_EXC_RETURN or not self.active:
            board.fault(USAGEFAULT, 1 << 18, f"invalid EXC_RETURN {exc_return:#010x}"
                        + ("" if self.active else " in thread mode"), pc=uc.reg_read(UC_ARM_REG_LR))
        to_thread = bool(exc_return & 8)
        n = self.active.pop()
        if to_thread and self.active:
            board.fault(USAGEFAULT, 1 << 18, f"EXC_RETURN {exc_return:#010x} returns to thread mode from "
                        f"{exc_name(n)} nested in {exc_name(self.active[-1])} (INVPC)")
        if not to_thread and not self.active:
            board.fault(USAGEFAULT, 1 << 18, f"EXC_RETURN {exc_return:#010x} returns to handler mode with no "
                        "exception active (INVPC)")
        use_psp = bool(exc_return & 4)
        fp = not exc_return & 0x10
        sp = uc.reg_read(UC_ARM_REG_PSP if use_psp else UC_ARM_REG_MSP)
        words = 26 if fp else 8
        frame = struct.unpack(f"<{words}I", uc.mem_read(sp, 4 * words))
        xpsr = frame[7]
        new_sp = (sp + 4 * words + (4 if xpsr >> 9 & 1 else 0)) & 0xFFFFFFFF
        writes = list(zip(BASIC, frame[:6]))
        if fp:
            writes += list(zip(FP_REGS, frame[8:25]))
        writes.append((UC_ARM_REG_APSR, xpsr & 0xF80F0000))
        uc.reg_write_batch(writes)
        control = uc.reg_read(UC_ARM_REG_CONTROL)
        control = (control & ~4) | (0 if not fp else 4)
        if to_thread:
            uc.reg_write(UC_ARM_REG_IPSR, 0)
            if use_psp:
                uc.reg_write(UC_ARM_REG_CONTROL, control | 2)    # thread mode: SPSEL 1 swaps to PSP
                uc.reg_write(UC_ARM_REG_SP, new_sp)
            else:
                uc.reg_write(UC_ARM_REG_CONTROL, control & ~2)
                uc.reg_write(UC_ARM_REG_SP, new_sp)
        else:
            uc.reg_write_batch(((UC_ARM_REG_IPSR, self.active[-1]), (UC_ARM_REG_SP, new_sp),
                                (UC_ARM_REG_CONTROL, control)))
        if n >= 16 and self.levels >> (n - 16) & 1:
            self.pending |= 1 << n                                # the line is still high
        self._refresh()
        board.cycles += EXIT_CYCLES
        return frame[6]

    def reset(self) -> None:
        self.__init__(self.board)   # type: ignore[misc]


class _Block(Peripheral):
    """A system-control-space block (always clocked)."""

    def __init__(self, board: "Board", base: int) -> None:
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
            return int.from_bytes(m.priority[16 + offset - 0x400:16 + offset - 0x400 + size], "little")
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
        v = (m.active[-1] if m.active else 0) | ((best[1] if best else 0) << 12)
        if m.pending >> 16:
            v |= 1 << 22
        if len(m.active) <= 1:
            v |= 1 << 11
        v |= (m.pending >> PENDSV & 1) << 28 | (m.pending >> SYSTICK & 1) << 26 | (m.pending >> NMI & 1) << 31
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
        self.board.vtor = self.value[0x08]

    def write_AIRCR(self, value: int) -> None:
        if value >> 16 != 0x05FA:
            return   # without VECTKEY the write is ignored
        self.model.prigroup = value >> 8 & 7
        self.value[0x0C] = 0xFA050000 | (value & 0x700)
        self.model.changed()
        if value & 4:
            raise FirmwareFault(f"the firmware asked for a system reset (SCB_AIRCR.SYSRESETREQ) at PC "
                                f"{self.board.pc_hex()}")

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
    name = "SysTick"
    size = 0x10
    regs = (Reg(0x0, "CSR"), Reg(0x4, "RVR"), Reg(0x8, "CVR"), Reg(0xC, "CALIB", 0x4000_0000 | 20_999))

    def __init__(self, board: "Board", base: int) -> None:
        super().__init__(board, base)
        self.zero_at: int | None = None
        self.event: Event | None = None

    def _div(self) -> int:
        return 1 if self.value[0x0] & 4 else 8

    def _arm(self, first_ticks: int) -> None:
        if self.event is not None:
            self.event.cancel()
            self.event = None
        self.zero_at = None
        if self.value[0x0] & 1 and self.value[0x4] & 0xFFFFFF:
            self.zero_at = self.board.cycles + first_ticks * self._div()
            self.event = self.board.events.schedule(self.zero_at, self._zero)

    def _zero(self) -> None:
        self.value[0x0] |= 1 << 16
        if self.value[0x0] & 2:
            self.model.pend(SYSTICK)
        assert self.zero_at is not None
        period = ((self.value[0x4] & 0xFFFFFF) + 1) * self._div()
        self.zero_at += period
        self.event = self.board.events.schedule(self.zero_at, self._zero)

    def read_CSR(self) -> int:
        v = self.value[0x0]
        self.value[0x0] &= ~(1 << 16)
        return v

    def write_CSR(self, value: int) -> None:
        was = self.value[0x0] & 1
        self.value[0x0] = (self.value[0x0] & (1 << 16)) | (value & 7)
        if value & 1 and not was:
            cvr = self.value[0x8]
            self._arm(cvr if cvr else (self.value[0x4] & 0xFFFFFF) + 1)
        elif not value & 1 and was:
            self.value[0x8] = self.read_CVR()
            self._arm(0)

    def read_CVR(self) -> int:
        if self.zero_at is None:
            return self.value[0x8]
        left = -(-(self.zero_at - self.board.cycles) // self._div())
        return min(max(left, 0), self.value[0x4] & 0xFFFFFF)

    def write_CVR(self, value: int) -> None:
        self.value[0x8] = 0
        self.value[0x0] &= ~(1 << 16)
        if self.value[0x0] & 1:
            self._arm((self.value[0x4] & 0xFFFFFF) + 1)

    def write_RVR(self, value: int) -> None:
        self.value[0x4] = value & 0xFFFFFF

    def clock_changed(self) -> None:
        if self.zero_at is not None:
            self._arm(self.read_CVR() or (self.value[0x4] & 0xFFFFFF) + 1)


class DWT(_Block):
    name = "DWT"
    size = 0x1000
    regs = (Reg(0x0, "CTRL", 0x4000_0000), Reg(0x4, "CYCCNT"), Reg(0xFB0, "LAR"), Reg(0xFB4, "LSR"))

    def __init__(self, board: "Board", base: int) -> None:
        super().__init__(board, base)
        self.base_count, self.since = 0, 0

    def running(self) -> bool:
        return bool(self.value[0x0] & 1 and self.board.scs.debug.value[0xC] >> 24 & 1)

    def read_CYCCNT(self) -> int:
        if not self.running():
            return self.base_count
        return (self.base_count + self.board.cycles - self.since) & 0xFFFFFFFF

    def write_CYCCNT(self, value: int) -> None:
        self.base_count, self.since = value, self.board.cycles

    def write_CTRL(self, value: int) -> None:
        self.base_count, self.since = self.read_CYCCNT(), self.board.cycles
        self.value[0x0] = (self.value[0x0] & 0xF000_0000) | (value & 0x0FFF_FFFF)


class DebugRegs(_Block):
    name = "CoreDebug"
    size = 0x10
    regs = (Reg(0x0, "DHCSR"), Reg(0x4, "DCRSR"), Reg(0x8, "DCRDR"), Reg(0xC, "DEMCR"))

    def write_DEMCR(self, value: int) -> None:
        dwt = self.board.scs.dwt
        count = dwt.read_CYCCNT()
        self.value[0xC] = value
        dwt.base_count, dwt.since = count, self.board.cycles

    def write_DHCSR(self, value: int) -> None:
        pass


class FPURegs(_Block):
    name = "FPU"
    size = 0x10
    regs = (Reg(0x4, "FPCCR", 0xC000_0000), Reg(0x8, "FPCAR"), Reg(0xC, "FPDSCR"))

    def lazy_frame(self, address: int) -> None:
        if self.value[0x4] >> 30 & 1:   # LSPEN: what lazy stacking would record
            self.value[0x8] = address & ~7
            self.value[0x4] |= 1        # LSPACT

    def write_FPCCR(self, value: int) -> None:
        self.value[0x4] = value & 0xC000_01FB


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

    def __init__(self, board: "Board") -> None:
        self.board = board
        self.nvic = NVICRegs(board, 0xE000E000)
        self.systick = SysTick(board, 0xE000E010)
        self.scb = SCB(board, 0xE000ED00)
        self.debug = DebugRegs(board, 0xE000EDF0)
        self.stir = STIR(board, 0xE000EF00)
        self.fpu = FPURegs(board, 0xE000EF30)
        self.dwt = DWT(board, 0xE0001000)
        self.dbgmcu = DBGMCU(board, 0xE0042000)
        self.blocks = sorted((self.systick, self.scb, self.debug, self.stir, self.fpu, self.dwt, self.dbgmcu, self.nvic),
                             key=lambda b: b.size)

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
        self.board.rules.violate(RuleId.UNMODELLED, f"unmodelled register: {size}-byte {what} of {addr:#010x} "
                                 f"(system control space, not modelled) at PC {self.board.pc_hex()}"
                                 + ("; read as 0" if what == "read" else "; ignored"))
