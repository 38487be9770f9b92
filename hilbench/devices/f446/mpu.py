"""f446: the Cortex-M4 memory protection unit (ARMv7-M ARM B3.5; PM0214 4.5), 8 regions.

Registers: MPU_TYPE (8 data regions, unified), MPU_CTRL (ENABLE, HFNMIENA, PRIVDEFENA),
MPU_RNR, MPU_RBAR (ADDR, VALID + REGION selects the region), MPU_RASR (ENABLE, SIZE, SRD, the
TEX/S/C/B attributes, AP, XN) and the aliases RBAR_A1-A3 / RASR_A1-A3.

Enforced while MPU_CTRL.ENABLE is set: the access permissions (AP: no access, privileged only,
read-only) for loads and stores, and execute-never (XN, and AP no-access for a fetch), in the
highest-numbered enabled region containing the address (subregions disabled by SRD excluded);
an address in no region is allowed to privileged code with PRIVDEFENA (the default map) and
faults otherwise. The system control space is always the default map. A violation is a
MemManage fault as the chip raises it (MMFSR.DACCVIOL with MMARVALID and MMFAR = the address,
or IACCVIOL for a fetch), which ends the run with the PC and function (escalated to HardFault
when SHCSR.MEMFAULTENA is clear), as every fault of the model does. Privileged means handler
mode or CONTROL.nPRIV = 0.

Where it stops: the memory attributes (TEX/S/C/B) change nothing (the F446 has no cache behind
the core); the exception entry's stacking and its vector read are not checked (MSTKERR,
MUNSTKERR); an unprivileged access to an address outside every region is checked only in the
ranges the regions cover (the check runs in hooks over those ranges).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hilbench.devices.f446.bus import Peripheral, Reg

if TYPE_CHECKING:
    from hilbench.devices.f446.chip import Chip

N_REGIONS = 8
ENABLE, HFNMIENA, PRIVDEFENA = 1, 2, 4
# AP -> (privileged read, privileged write, unprivileged read, unprivileged write)
AP_RIGHTS = {0: (False, False, False, False), 1: (True, True, False, False), 2: (True, True, True, False),
             3: (True, True, True, True), 4: (False, False, False, False), 5: (True, False, False, False),
             6: (True, False, True, False), 7: (True, False, True, False)}
IACCVIOL, DACCVIOL, MMARVALID = 1, 2, 1 << 7
MEMMANAGE = 4   # the exception number (system.py's MEMMANAGE)


class MPURegs(Peripheral):
    """A system-control-space block (always clocked), as system.py's others."""

    name = "MPU"
    size = 0x30
    regs = (Reg(0x00, "TYPE", N_REGIONS << 8), Reg(0x04, "CTRL"), Reg(0x08, "RNR"), Reg(0x0C, "RBAR"),
            Reg(0x10, "RASR"), Reg(0x14, "RBAR_A1"), Reg(0x18, "RASR_A1"), Reg(0x1C, "RBAR_A2"),
            Reg(0x20, "RASR_A2"), Reg(0x24, "RBAR_A3"), Reg(0x28, "RASR_A3"))

    def __init__(self, board: "Chip", base: int) -> None:
        super().__init__(board, base)
        self.rbar = [0] * N_REGIONS
        self.rasr = [0] * N_REGIONS
        self._hooks: list[int] = []
        self.violations = 0
        for i, alias in enumerate(("", "_A1", "_A2", "_A3")):
            off = 0x0C + 8 * i
            self._readers[off] = lambda: self.rbar[self._rnr()] | self._rnr()
            self._readers[off + 4] = lambda: self.rasr[self._rnr()]
            self._writers[off] = self._write_rbar
            self._writers[off + 4] = self._write_rasr

    # -- registers --

    def _rnr(self) -> int:
        return self.value[0x08] & 7

    def write_TYPE(self, value: int) -> None:
        pass   # read-only

    def write_CTRL(self, value: int) -> None:
        self.value[0x04] = value & 7
        self._changed()

    def write_RNR(self, value: int) -> None:
        self.value[0x08] = value & 0xFF

    def _write_rbar(self, value: int) -> None:
        if value & 0x10:   # VALID: REGION selects the region (and updates RNR)
            self.value[0x08] = value & 7
        self.rbar[self._rnr()] = value & ~0x1F
        self._changed()

    def _write_rasr(self, value: int) -> None:
        self.rasr[self._rnr()] = value & 0x173F_FF3F
        self._changed()

    # -- the regions --

    def regions(self) -> list[tuple[int, int, int, int]]:
        """(number, base, size, RASR) of the enabled regions, highest number first."""
        out = []
        for n in reversed(range(N_REGIONS)):
            rasr = self.rasr[n]
            if rasr & 1:
                size = 2 << (rasr >> 1 & 31)
                out.append((n, self.rbar[n] & ~(size - 1) & 0xFFFF_FFFF, size, rasr))
        return out

    def region_of(self, addr: int) -> tuple[int, int] | None:
        """(region number, its RASR) that governs `addr`, or None (the background)."""
        for n, base, size, rasr in self.regions():
            if base <= addr < base + size:
                if size >= 256 and rasr >> 8 >> ((addr - base) * 8 // size) & 1:
                    continue   # a disabled subregion: the next region down decides
                return n, rasr
        return None

    def privileged(self) -> bool:
        from unicorn.arm_const import UC_ARM_REG_CONTROL
        return bool(self.board.hook_state.n_active) or not self.board.uc.reg_read(UC_ARM_REG_CONTROL) & 1

    def allows(self, addr: int, write: bool, fetch: bool = False) -> bool:
        if addr >= 0xE000_0000:
            return True   # the PPB and the vendor space: always the default map
        found = self.region_of(addr)
        priv = self.privileged()
        if found is None:
            return bool(self.value[0x04] & PRIVDEFENA) and priv
        _, rasr = found
        if fetch and rasr >> 28 & 1:
            return False
        rights = AP_RIGHTS[rasr >> 24 & 7]
        return rights[(0 if priv else 2) + (1 if write else 0)]

    # -- enforcement --

    def _changed(self) -> None:
        self.board.between_runs(self._install)

    def _install(self) -> None:
        uc = self.board.uc
        for h in self._hooks:
            uc.hook_del(h)
        self._hooks = []
        if not self.value[0x04] & ENABLE:
            return
        from unicorn import UC_HOOK_BLOCK, UC_HOOK_MEM_READ, UC_HOOK_MEM_WRITE
        ranges = [(base, base + size - 1) for _, base, size, rasr in self.regions()
                  if rasr >> 24 & 7 != 3 or rasr >> 28 & 1 or rasr >> 8 & 0xFF]
        if not self.value[0x04] & PRIVDEFENA:
            ranges = [(0, 0xDFFF_FFFF)]   # the background faults too: every access is checked
        for lo, hi in ranges:
            self._hooks.append(uc.hook_add(UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE, self._on_access, begin=lo, end=hi))
            self._hooks.append(uc.hook_add(UC_HOOK_BLOCK, self._on_block, begin=lo, end=hi))

    def _on_access(self, uc, access: int, addr: int, size: int, value: int,   # type: ignore[no-untyped-def]
                   _: object) -> None:
        from unicorn import UC_MEM_WRITE
        write = access == UC_MEM_WRITE
        if not self.allows(addr, write):
            self._violation(addr, write=write)

    def _on_block(self, uc, addr: int, size: int, _: object) -> None:   # type: ignore[no-untyped-def]
        if not self.allows(addr, write=False, fetch=True):
            self._violation(addr, fetch=True)

    def _violation(self, addr: int, write: bool = False, fetch: bool = False) -> None:
        self.violations += 1
        board = self.board
        found = self.region_of(addr)
        where = (f"MPU region {found[0]} (RASR = {found[1]:#010x}, AP = {found[1] >> 24 & 7:03b}, "
                 f"XN = {found[1] >> 28 & 1})" if found else "no MPU region (the background, PRIVDEFENA = "
                 f"{self.value[0x04] >> 2 & 1})")
        priv = "privileged" if self.privileged() else "unprivileged"
        pc = board.pc_value()
        if fetch:
            board.fault(MEMMANAGE, IACCVIOL, f"instruction fetch from {addr:#010x} in {where} ({priv}; IACCVIOL)",
                        pc=addr)
        board.scs.scb.value[0x34] = addr   # MMFAR
        board.fault(MEMMANAGE, DACCVIOL | MMARVALID, f"{priv} {'write to' if write else 'read of'} {addr:#010x} "
                    f"in {where} (DACCVIOL; MMFAR = {addr:#010x})", pc=pc)
