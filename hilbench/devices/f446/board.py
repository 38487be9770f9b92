"""f446: the emulated STM32F446 board: unicorn's Cortex-M4, the memory map, the peripherals,
the virtual clock and the run loop.

Time is one virtual clock in CPU (HCLK) cycles as the Cortex-M4 spends them: each instruction
priced by the TRM's timing tables when its block is translated (loads and stores 2 or 1 when
pipelined, LDM/STM 1+N, MLA 2, VMLA 3, VDIV/VSQRT 14, SDIV/UDIV 2-12 by their operands, a taken
branch's refill), the flash wait states FLASH_ACR's LATENCY sets less what the ART accelerator's
prefetch and caches hide, exception entry 12, return 10, tail-chain 6 (native/f446hooks.c). Bus
contention between the core and DMA and the write buffer's stalls are not modelled. Peripheral
events share one queue; WFI and WFE sleep to the next event (or interrupt).

Memory map as on the chip: flash at 0x0800_0000 and aliased at 0x0000_0000, SRAM at
0x2000_0000 with its bit-band alias at 0x2200_0000, the peripherals at 0x4000_0000 with their
bit-band alias at 0x4200_0000, system memory (flash size, unique ID) at 0x1FFF_0000, and the
system control space at 0xE000_0000. Any other address faults (BusFault).
"""

from __future__ import annotations

import ctypes
import struct
from typing import Callable

from unicorn import (UC_ARCH_ARM, UC_ERR_INSN_INVALID, UC_HOOK_MEM_INVALID, UC_MEM_FETCH_UNMAPPED,
                     UC_MEM_WRITE_PROT, UC_MEM_WRITE_UNMAPPED, UC_MODE_MCLASS, UC_MODE_THUMB, UC_PROT_ALL,
                     UC_PROT_EXEC, UC_PROT_READ, UC_PROT_WRITE, Uc, UcError)
from unicorn.arm_const import UC_ARM_REG_LR, UC_ARM_REG_MSP, UC_ARM_REG_PC, UC_ARM_REG_SP, UC_CPU_ARM_CORTEX_M4

from hilbench.core.errors import FirmwareError
from hilbench.devices.f446.analog import ADC, DAC, ADCCommon
from hilbench.devices.f446.bus import Bus, Peripheral
from hilbench.devices.f446.crc import CRC
from hilbench.devices.f446.clocks import FLASH, PWR, RCC, ClockTree
from hilbench.devices.f446.dma import DMA
from hilbench.devices.f446.elf import FirmwareImage
from hilbench.devices.f446.events import EventQueue
from hilbench.devices.f446.gpio import EXTI, GPIO, SYSCFG, parse_pin
from hilbench.devices.f446.probe import BoardProbe
from hilbench.devices.f446.platform import (BASE, DMA_CLOCK_BIT, FLASH_BASE, FLASH_SIZE, IRQ, PERIPH_BASE, PERIPH_BB, PERIPH_SIZE,
                                        PPB_BASE, PPB_SIZE, SRAM_BASE, SRAM_BB, SRAM_SIZE, SYSMEM_BASE,
                                        SYSMEM_SIZE)
from hilbench.devices.f446.rtc import RTC
from hilbench.devices.f446.rules import RuleChecker, RuleId
from hilbench.devices.f446.system import (BUSFAULT, HARDFAULT, MEMMANAGE, USAGEFAULT, ExceptionModel, FirmwareFault,
                                      SystemSpace, decode_cfsr, exc_name)
from hilbench.devices.f446.timers import Timer
from hilbench.devices.f446.usart import USART
from hilbench.devices.f446.watchdog import IWDG, WWDG

NO_RAISE = 0xFFFF_FFFF_FFFF_FFFF
HEAP_FUNCTIONS = frozenset(("_sbrk", "_sbrk_r", "sbrk", "malloc", "_malloc_r"))


def bss_end_ok(image: FirmwareImage) -> bool:
    return image.bss_end is not None and SRAM_BASE <= image.bss_end < SRAM_BASE + SRAM_SIZE


FAULT_ENABLE_BIT = {MEMMANAGE: 16, BUSFAULT: 17, USAGEFAULT: 18}


class StopReason:
    """Why emu_start returned (the values of f446hooks.c)."""
    NONE, DEADLINE, EXCEPTION, SLEEP, NOCP, FAULT = range(6)


class HookFault:
    """st.fault codes of f446hooks.c."""
    NONE, EXC_RETURN, STACK, SVC, INTR, DIV0 = range(6)


class FaultTaken(Exception):
    """Inside `run_until`: a fault was pended for the firmware's own handler (`Board.fault`)."""


class Board:
    """An STM32F446 with the lab's wiring, running one firmware image."""

    fast_usarts = True   # the USARTs' character paths in the C hook (usart.py hand_over); False: all in Python

    def __init__(self, image: FirmwareImage, *, hse_hz: float = 8e6, vref_volts: float = 3.3,
                 rules: RuleChecker | None = None, encoder_timer: str = "TIM3",
                 encoder_pins: tuple[str, str] = ("PA6", "PA7"), pot_pin: str = "PA0", dac_pin: str = "PA4",
                 trigger_pin: str = "PA12", console_usart: str = "USART2") -> None:
        self.image = image
        self.rules = rules or RuleChecker()
        self.rules.where = self.pc_hex   # a rule message without its own PC gets the instruction's
        self.vref_volts = vref_volts
        self.events = EventQueue(on_schedule=self._event_scheduled)
        self.encoder_edges = 0
        self.pot_volts = self._pot_before = 0.0
        self._pot_changed_at = 0
        self.sleeping = False
        self.fault_message: str | None = None
        self.on_console: Callable[[int], None] | None = None
        self.on_trigger_fell: Callable[[], None] | None = None
        self.on_dac_written: Callable[[int], None] | None = None   # (cycle): the wired DAC channel was written
        self.dac_pin, self.pot_pin = dac_pin, pot_pin
        self._trigger_low = False
        self.trigger_fell_at: int | None = None
        self.gpio_version = 0              # bumped by GPIO MODER/AFR writes (the encoder's routing cache)
        self.dac_channel = 0 if dac_pin == "PA4" else 1
        self.trigger_port, self.trigger_bit = parse_pin(trigger_pin)
        self._blocks: dict[int, tuple[int, int, int, bool]] = {}
        self._unwired_warned: set[int] = set()
        self.probes: list[BoardProbe] = []   # a debugger, a profiler: called around every CPU run (probe.py)
        self._setup_cpu()
        self.nvic = ExceptionModel(self)
        self.scs = SystemSpace(self)
        self.bus = Bus(self)
        self._wiring = {"encoder_timer": encoder_timer, "encoder_pins": encoder_pins, "console_usart": console_usart}
        self.resets = 0                       # system resets taken (watchdog, SYSRESETREQ)
        self._reset_request: tuple[int, str] | None = None
        self._after_run: list[Callable[[], None]] = []
        self._attach_peripherals(hse_hz, self._wiring)
        self._reset_cpu()

    def _attach_peripherals(self, hse_hz: float, wiring: dict[str, object], rtc: RTC | None = None) -> None:
        """The chip's peripherals at their reset values, on the bus (at power-on and at a system
        reset; `rtc`: the backup domain's RTC, kept over a system reset)."""
        attach = self.bus.attach
        self.rcc: RCC = attach(RCC(self, BASE["RCC"], hse_hz))   # type: ignore[assignment]
        self.pwr: PWR = attach(PWR(self, BASE["PWR"]))   # type: ignore[assignment]
        self.flash: FLASH = attach(FLASH(self, BASE["FLASH"]))   # type: ignore[assignment]
        self._cc_timers: list[Timer] = []   # the pins ask for timer levels as soon as they exist (set below)
        self.gpio = [attach(GPIO(self, BASE[f"GPIO{p}"], f"GPIO{p}", i)) for i, p in enumerate("ABCDEFGH")]
        self.syscfg: SYSCFG = attach(SYSCFG(self, BASE["SYSCFG"]))   # type: ignore[assignment]
        self.exti: EXTI = attach(EXTI(self, BASE["EXTI"]))   # type: ignore[assignment]
        # (name, RCC enable bit, counter bits, basic timer)
        self.timers = {name: attach(Timer(self, BASE[name], name, IRQ[name], bit, bits, basic))
                       for name, bit, bits, basic in (
                           ("TIM2", 0, 32, False), ("TIM3", 1, 16, False), ("TIM4", 2, 16, False),
                           ("TIM5", 3, 32, False), ("TIM6", 4, 16, True), ("TIM7", 5, 16, True))}
        for name, bit in (("TIM1", 0), ("TIM8", 1)):   # the advanced timers on APB2
            self.timers[name] = attach(Timer(self, BASE[name], name, IRQ[f"{name}_UP_TIM{10 if name == 'TIM1' else 13}"],
                                             bit, 16, False, apb=2, advanced_irqs=(
                                                 IRQ[f"{name}_BRK_TIM{9 if name == 'TIM1' else 12}"],
                                                 IRQ[f"{name}_TRG_COM_TIM{11 if name == 'TIM1' else 14}"],
                                                 IRQ[f"{name}_CC"])))
        self._cc_timers = [t for t in self.timers.values() if not t.basic]   # type: ignore[attr-defined]
        adc_common = attach(ADCCommon(self, BASE["ADC_COMMON"]))
        self.adc: ADC = attach(ADC(self, BASE["ADC1"], adc_common))   # type: ignore[arg-type,assignment]
        self.dac: DAC = attach(DAC(self, BASE["DAC"]))   # type: ignore[assignment]
        self.crc: CRC = attach(CRC(self, BASE["CRC"]))   # type: ignore[assignment]
        self.rtc: RTC = attach(rtc) if rtc is not None else attach(RTC(self, BASE["RTC"]))   # type: ignore[assignment]
        self.iwdg: IWDG = attach(IWDG(self, BASE["IWDG"]))   # type: ignore[assignment]
        self.wwdg: WWDG = attach(WWDG(self, BASE["WWDG"]))   # type: ignore[assignment]
        # (name, APB bus, RCC enable bit); the C hook's three fast slots go to USART1/2/6, or to the
        # console in USART6's place when the console is USART3 or UART4/5 (the others run in Python).
        slots: dict[str, int] = {"USART1": 0, "USART2": 1, "USART6": 2}
        if wiring["console_usart"] not in slots:
            slots[wiring["console_usart"]] = slots.pop("USART6")
        self.usarts = {name: attach(USART(self, BASE[name], name, IRQ[name], apb, bit, slots.get(name)))
                       for name, apb, bit in (("USART1", 2, 4), ("USART2", 1, 17), ("USART6", 2, 5),
                                              ("USART3", 1, 18), ("UART4", 1, 19), ("UART5", 1, 20))}
        self._usart_list = list(self.usarts.values())
        self.dmas = [attach(DMA(self, BASE[name], name, DMA_CLOCK_BIT[name])) for name in ("DMA1", "DMA2")]
        self.console = self.usarts[wiring["console_usart"]]
        self.console.on_tx = self._console_tx
        self.encoder_timer: Timer = self.timers[wiring["encoder_timer"]]   # type: ignore[assignment]
        self.encoder_timer.wire_encoder(wiring["encoder_pins"])
        trig = self.gpio[self.trigger_port]
        trig.set_bench(pull_up=trig.bench_pull_up | 1 << self.trigger_bit)   # type: ignore[attr-defined]

    # -- CPU and memory --

    def _setup_cpu(self) -> None:
        uc = self.uc = Uc(UC_ARCH_ARM, UC_MODE_THUMB | UC_MODE_MCLASS)
        uc.ctl_set_cpu_model(UC_CPU_ARM_CORTEX_M4)
        self._flash = ctypes.create_string_buffer(self.image.flash, FLASH_SIZE)
        self._sram = ctypes.create_string_buffer(SRAM_SIZE)
        for address, data in self.image.sram_segments:   # what a debugger's load writes into SRAM
            ctypes.memmove(ctypes.addressof(self._sram) + address - SRAM_BASE, data, len(data))
        sysmem = bytearray(SYSMEM_SIZE)
        struct.pack_into("<III", sysmem, 0x7A10, 0x0033_0021, 0x3335_4711, 0x2036_3038)   # unique ID
        struct.pack_into("<H", sysmem, 0x7A22, FLASH_SIZE // 1024)                       # flash size in KB
        self._sysmem = ctypes.create_string_buffer(bytes(sysmem), SYSMEM_SIZE)
        flash_ptr = ctypes.addressof(self._flash)
        uc.mem_map_ptr(FLASH_BASE, FLASH_SIZE, UC_PROT_READ | UC_PROT_EXEC, flash_ptr)
        uc.mem_map_ptr(0, FLASH_SIZE, UC_PROT_READ | UC_PROT_EXEC, flash_ptr)            # the boot alias
        uc.mem_map_ptr(SRAM_BASE, SRAM_SIZE, UC_PROT_ALL, ctypes.addressof(self._sram))
        uc.mem_map_ptr(SYSMEM_BASE, SYSMEM_SIZE, UC_PROT_READ, ctypes.addressof(self._sysmem))
        self._mmio_keep: list[object] = []
        self._callback_error: BaseException | None = None
        self._mmio_map(PERIPH_BB, PERIPH_SIZE * 32, self._pbb_read, self._pbb_write, exact_pc=True)
        self._mmio_map(SRAM_BB, SRAM_SIZE * 32, self._sbb_read, self._sbb_write)
        from hilbench.devices.f446.native import attach
        st = self.hook_state = attach(uc)   # the C block and interrupt hooks (native/f446hooks.c)
        self._mmio_map(PPB_BASE, PPB_SIZE, self._ppb_read, self._ppb_write, ppb=True, exact_pc=True)   # SCB_ICSR in C
        from hilbench.devices.f446.native import Wires
        self.wires = Wires()   # the peripheral fast paths in C (fast timers, a quadrature output)
        self._mmio_map(PERIPH_BASE, PERIPH_SIZE, self._periph_read, self._periph_write, wired=True, exact_pc=True)
        heap_end = self.image.heap_end_var
        if bss_end_ok(self.image) and heap_end is not None and SRAM_BASE <= heap_end < self.image.bss_end:
            # newlib's (or CubeIDE's sysmem.c) _sbrk: .bss, the heap up to its pointer and the stack live
            self.wires.ram_live_end = self.image.bss_end - SRAM_BASE
            self.wires.heap_end_var = heap_end - SRAM_BASE
        elif bss_end_ok(self.image) and not any(name in HEAP_FUNCTIONS for name in self.image.symbols.values()):
            self.wires.ram_live_end = self.image.bss_end - SRAM_BASE   # no heap: .bss and the stack are all that lives
        st.fp_off = 1
        st.sram_lo, st.sram_hi = SRAM_BASE, SRAM_BASE + SRAM_SIZE
        self._sram_copy = ctypes.create_string_buffer(SRAM_SIZE)   # the busy-wait check's copy of SRAM
        st.sram, st.sram_copy, st.sram_size = ctypes.addressof(self._sram), ctypes.addressof(self._sram_copy), SRAM_SIZE
        st.flash, st.flash_size = flash_ptr, FLASH_SIZE   # the exception entry's vector reads
        bss_end = self.image.bss_end
        st.msp_floor = bss_end if bss_end is not None and SRAM_BASE <= bss_end < SRAM_BASE + SRAM_SIZE else SRAM_BASE
        uc.hook_add(UC_HOOK_MEM_INVALID, self._on_invalid)

    def _event_scheduled(self, cycle: int) -> None:
        """An event scheduled while the CPU runs (a timer started, a conversion begun) must stop it in time."""
        st = self.hook_state
        if cycle < st.deadline:
            st.deadline = max(cycle, st.cycles)

    def _mmio_map(self, base: int, size: int, read: Callable[..., int], write: Callable[..., None],
                  wired: bool = False, ppb: bool = False, exact_pc: bool = False) -> None:
        """uc_mmio_map through unicorn's C API with plain ctypes callbacks (the binding's wrappers cost
        two Python calls per access); an exception in a model stops the CPU and is raised after it.
        `exact_pc`: the region gets no permissions, so that every access calls the C protection hook
        first (native/f446hooks.c on_mmio_access), which makes unicorn set PC to the accessing
        instruction without slowing the program's other loads and stores."""
        from hilbench.devices.f446.native import MMIO_READ, MMIO_WRITE, unicorn_library

        lib = unicorn_library()
        uch = self.uc._uch

        def on_read(_uc: int, offset: int, size: int, _user: int) -> int:
            try:
                return read(None, offset, size, None)
            except BaseException as exc:   # noqa: BLE001 - handed to run_until, nothing may cross into C
                if self._callback_error is None:
                    self._callback_error = exc
                lib.uc_emu_stop(uch)
                return 0

        def on_write(_uc: int, offset: int, size: int, value: int, _user: int) -> None:
            try:
                write(None, offset, size, value, None)
            except BaseException as exc:   # noqa: BLE001
                if self._callback_error is None:
                    self._callback_error = exc
                lib.uc_emu_stop(uch)

        read_fn, write_fn = MMIO_READ(on_read), MMIO_WRITE(on_write)
        self._mmio_keep += [read_fn, write_fn]
        if wired:   # through the C fast paths (native/f446hooks.c hb_map_wired), which call these for the rest
            from hilbench.devices.f446.native import library
            err = library().hb_map_wired(uch, ctypes.byref(self.hook_state), ctypes.byref(self.wires), base, size,
                                         ctypes.cast(read_fn, ctypes.c_void_p), ctypes.cast(write_fn, ctypes.c_void_p))
        elif ppb:   # through native/f446hooks.c hb_map_ppb: SCB_ICSR there, the rest to these
            from hilbench.devices.f446.native import library
            err = library().hb_map_ppb(uch, ctypes.byref(self.hook_state), base, size,
                                       ctypes.cast(read_fn, ctypes.c_void_p), ctypes.cast(write_fn, ctypes.c_void_p))
        else:
            err = lib.uc_mmio_map(uch, base, size, read_fn, None, write_fn, None)
        if err != 0:
            raise FirmwareError(f"unicorn: uc_mmio_map({base:#010x}, {size:#x}) failed (error {err})")
        if exact_pc and lib.uc_mem_protect(uch, base, size, 0) != 0:
            raise FirmwareError(f"unicorn: uc_mem_protect({base:#010x}, {size:#x}) failed")

    def _reset_cpu(self) -> None:
        sp, reset = struct.unpack_from("<II", self.image.flash, 0)
        self.uc.reg_write(UC_ARM_REG_MSP, sp)
        self.uc.reg_write(UC_ARM_REG_SP, sp)
        self.pc = reset & ~1
        self.uc.reg_write(UC_ARM_REG_PC, reset | 1)

    def read_vector(self, n: int) -> int:
        return struct.unpack("<I", self.uc.mem_read(self.hook_state.vtor + 4 * n, 4))[0] & ~1

    def pc_hex(self) -> str:
        pc = self.uc.reg_read(UC_ARM_REG_PC)
        return f"{pc:#010x} ({self.image.function_at(pc)})"

    # -- MMIO callbacks --

    def _periph_read(self, uc: Uc, offset: int, size: int, _: object) -> int:
        p = self.bus.table[offset >> 8]
        if p is None:
            return self.bus.read(offset, size)
        return p.bus_read(PERIPH_BASE + offset - p.base, size)

    def _periph_write(self, uc: Uc, offset: int, size: int, value: int, _: object) -> None:
        p = self.bus.table[offset >> 8]
        if p is None:
            self.bus.write(offset, size, value)
        else:
            p.bus_write(PERIPH_BASE + offset - p.base, size, value)

    def _ppb_read(self, uc: Uc, offset: int, size: int, _: object) -> int:
        return self.scs.read(offset, size)

    def _ppb_write(self, uc: Uc, offset: int, size: int, value: int, _: object) -> None:
        self.scs.write(offset, size, value)

    def _pbb_bit(self, offset: int) -> tuple[int, int]:
        """Peripheral bit-band alias offset -> (peripheral word offset, bit in it)."""
        byte = offset >> 5
        return byte & ~3, (byte & 3) * 8 + (offset >> 2 & 7)

    def _pbb_read(self, uc: Uc, offset: int, size: int, _: object) -> int:
        word, bit = self._pbb_bit(offset)
        if word >= PERIPH_SIZE:
            self.bus.outside("read", word)
            return 0
        return self.bus.read(word, 4) >> bit & 1

    def _pbb_write(self, uc: Uc, offset: int, size: int, value: int, _: object) -> None:
        word, bit = self._pbb_bit(offset)
        if word >= PERIPH_SIZE:
            self.bus.outside("write", word)
            return
        old = self.bus.read(word, 4)
        self.bus.write(word, 4, (old & ~(1 << bit)) | (value & 1) << bit)

    def _sbb_read(self, uc: Uc, offset: int, size: int, _: object) -> int:
        return self._sram.raw[offset >> 5] >> (offset >> 2 & 7) & 1

    def _sbb_write(self, uc: Uc, offset: int, size: int, value: int, _: object) -> None:
        i, bit = offset >> 5, offset >> 2 & 7
        byte = self._sram.raw[i]
        self._sram[i] = bytes([(byte & ~(1 << bit)) | (value & 1) << bit])

    # -- hooks --

    @property
    def cycles(self) -> int:
        """The virtual clock: CPU cycles since reset."""
        return self.hook_state.cycles

    @cycles.setter
    def cycles(self, value: int) -> None:
        self.hook_state.cycles = value

    def cycles_now(self) -> int:
        """The clock as the running instruction sees it (a register read mid-block, DWT CYCCNT): the
        block's start plus the cycles of its instructions before PC; between CPU runs, `cycles`."""
        if not self.hook_state.blk_valid:
            return self.hook_state.cycles
        return self.nvic.lib.hb_cycles_now(self.uc._uch, self.nvic._st)

    def flash_access_changed(self, latency: int, prefetch: bool, icache: bool, dcache: bool) -> None:
        """FLASH_ACR: the wait states and the ART accelerator's prefetch and caches the C hook prices."""
        st = self.hook_state
        st.flash_ws, st.acr_prften, st.acr_icen, st.acr_dcen = latency, int(prefetch), int(icache), int(dcache)

    def between_runs(self, action: Callable[[], None]) -> None:
        """Do `action` with the CPU stopped: now between runs, else at the end of the running block
        (the C hook stops at the next block's start; unicorn's memory map and translation cache
        must not change under a running block)."""
        if not self._in_cpu:
            action()
            return
        self._after_run.append(action)
        st = self.hook_state
        st.deadline = st.cycles

    _in_cpu = False

    def _flash_write(self, addr: int, size: int, value: int) -> bool:
        """A store into flash (either alias) while FLASH_CR.PG is set programs it: checked as the
        FLASH interface does (FLASH.programmed) and written into the image here (unicorn skips a
        write-protected store its invalid-memory hook handled). False: not programming (a BusFault)."""
        if not self.flash.value[0x10] & 1:
            return False
        offset = addr - FLASH_BASE if addr >= FLASH_BASE else addr
        self.flash.programmed(offset, size, bytes(self._flash.raw[offset:offset + size]), value)
        self._flash[offset:offset + size] = (value & ((1 << 8 * size) - 1)).to_bytes(size, "little")
        self.between_runs(lambda: self._flush_code(offset & ~0xFFF, 0x1000))
        return True

    def stall_until(self, cycle: int) -> None:
        """The core waits for the bus (a flash erase or program) until `cycle`: time passes, no
        instruction runs; interrupts that came meanwhile are taken after it."""
        def stall() -> None:
            st = self.hook_state
            st.cycles = max(st.cycles, cycle)
        self.between_runs(stall)

    def _flush_code(self, offset: int, size: int) -> None:
        """Blocks translated from flash bytes that changed are translated again."""
        self.uc.ctl_remove_cache(FLASH_BASE + offset, FLASH_BASE + offset + size)
        self.uc.ctl_remove_cache(offset, offset + size)

    def flash_erase(self, offset: int, size: int) -> None:
        """A sector or mass erase: the bytes read 0xFF from now on, for data reads and code alike."""
        ctypes.memset(ctypes.addressof(self._flash) + offset, 0xFF, size)
        self.between_runs(lambda: self._flush_code(offset, size))

    def flash_caches_reset(self, icache: bool, dcache: bool) -> None:
        """FLASH_ACR ICRST / DCRST: the ART caches emptied."""
        self.nvic.lib.hb_flash_caches_reset(self.nvic._st, int(icache), int(dcache))

    def _on_invalid(self, uc: Uc, access: int, addr: int, size: int, value: int, _: object) -> bool:
        if access == UC_MEM_WRITE_PROT and (FLASH_BASE <= addr < FLASH_BASE + FLASH_SIZE or addr < FLASH_SIZE):
            try:
                if self._flash_write(addr, size, value):
                    return True
            except BaseException as exc:   # noqa: BLE001 - raised after the CPU stops
                if self._callback_error is None:
                    self._callback_error = exc
                from hilbench.devices.f446.native import unicorn_library
                unicorn_library().uc_emu_stop(uc._uch)
                return True
        pc = uc.reg_read(UC_ARM_REG_PC)
        sp = uc.reg_read(UC_ARM_REG_SP)
        if access == UC_MEM_FETCH_UNMAPPED:
            self._pending_fault = (BUSFAULT, 1 << 8, f"instruction fetch from {addr:#010x}, where nothing is mapped", pc)
        else:
            what = "write to" if access in (UC_MEM_WRITE_UNMAPPED, UC_MEM_WRITE_PROT) else "read of"
            note = ""
            if SRAM_BASE - 0x1000 <= addr < SRAM_BASE + 0x100 and sp < SRAM_BASE + 0x100:
                note = f"; SP = {sp:#010x}: a stack overflow below SRAM"
            elif FLASH_BASE <= addr < FLASH_BASE + FLASH_SIZE or addr < FLASH_SIZE:
                note = " (flash is written only while FLASH_CR.PG is set, after the FLASH_KEYR unlock)"
            self._pending_fault = (BUSFAULT, 1 << 9 | 1 << 15, f"{size}-byte {what} {addr:#010x} (BFAR){note}", pc)
        return False

    # -- faults --

    def fault(self, kind: int, cfsr_bits: int, detail: str, pc: int, forced: bool = False) -> None:
        """The core takes a fault: the run ends here with the stacked PC and the decoded CFSR."""
        scb = self.scs.scb
        scb.value[0x28] |= cfsr_bits
        name = exc_name(kind)
        escalated = kind != HARDFAULT and not (scb.value[0x24] >> FAULT_ENABLE_BIT[kind] & 1)
        if escalated or forced:
            scb.value[0x2C] |= 1 << 30
        head = f"HardFault (escalated from {name}: not enabled in SCB_SHCSR)" if escalated else name
        cfsr = scb.value[0x28]
        hfsr = scb.value[0x2C]
        msg = (f"{head} at PC {pc:#010x} ({self.image.function_at(pc)}): {detail}; CFSR = {cfsr:#010x} "
               f"({decode_cfsr(cfsr)})" + (f", HFSR = {hfsr:#010x} (FORCED)" if hfsr >> 30 & 1 else ""))
        taken = HARDFAULT if escalated or forced else kind
        if (self.iwdg.running or self.wwdg.running) and taken not in self.nvic.active:   # not a lockup
            # A watchdog runs: the firmware's recovery is its reset (ST's IWDG and WWDG examples fault
            # on purpose), so the core enters the firmware's handler, as it does, and the run goes on.
            self.rules.violate(RuleId.FAULT_TO_HANDLER, f"{msg}; taken by the firmware's {exc_name(taken)} handler")
            self.nvic.pend(taken)
            self.pc = pc   # the stacked return address: the faulting instruction
            raise FaultTaken(msg)
        self.fault_message = msg
        raise FirmwareFault(f"firmware fault: {msg}")

    def _hook_fault(self) -> None:
        """The C hook stopped the CPU on a fault: say what it was."""
        st = self.hook_state
        code, info = st.fault, st.fault_info
        if code == HookFault.STACK:
            frame_sp, n, on_psp, sp = info[0], info[1], info[2], info[3]
            where = "below SRAM" if frame_sp < SRAM_BASE else (
                f"into .bss (it ends at {st.msp_floor:#010x})" if frame_sp < st.msp_floor else "outside SRAM")
            self.fault(BUSFAULT, 1 << 12, f"stack overflow: the {exc_name(n)} entry stacks its frame at "
                       f"{frame_sp:#010x}, {where} ({'PSP' if on_psp else 'MSP'} = {sp:#010x}; STKERR)",
                       pc=self.pc_value())
        if code == HookFault.EXC_RETURN:
            value, depth, current = info[0], info[1], info[2]
            self.fault(USAGEFAULT, 1 << 18, f"EXC_RETURN {value:#010x} is invalid here ({exc_name(current)} active, "
                       f"{depth} nested; INVPC)", pc=self.uc.reg_read(UC_ARM_REG_LR))
        if code == HookFault.DIV0:
            self.fault(USAGEFAULT, 1 << 25, "integer division by zero (UDIV/SDIV with SCB_CCR.DIV_0_TRP set; "
                       "DIVBYZERO)", pc=st.fault_pc)
        if code == HookFault.SVC:
            self.fault(HARDFAULT, 0, "SVC with SVCall's priority not above the running one (escalated)",
                       pc=st.fault_pc, forced=True)
        intno = info[0]
        pc = st.fault_pc
        if intno == 1:
            self.fault(USAGEFAULT, 1 << 16, "undefined instruction", pc=pc)
        if intno == 7:
            self.fault(HARDFAULT, 0, "BKPT with no debugger attached (HFSR.DEBUGEVT)", pc=pc)
        if intno == 18:
            self.fault(USAGEFAULT, 1 << 17, "invalid state (a branch to an address with bit 0 clear)", pc=pc)
        if intno == 22:
            self.fault(USAGEFAULT, 1 << 24, "unaligned access", pc=pc)
        if intno == 17:
            self.fault(USAGEFAULT, 1 << 19, "coprocessor instruction with no coprocessor", pc=pc)
        self.fault(HARDFAULT, 0, f"CPU exception {intno} raised by unicorn", pc=pc)

    def pc_value(self) -> int:
        return self.uc.reg_read(UC_ARM_REG_PC)

    def fp_access_changed(self) -> None:
        self.hook_state.fp_off = int(not self.scs.scb.cpacr_fp_on())

    # -- the world --

    def clock_changed(self, old: ClockTree, new: ClockTree) -> None:
        for t in self.timers.values():
            t.clock_changed()   # type: ignore[attr-defined]
        self.scs.systick.clock_changed()
        for counter in (getattr(self, "iwdg", None), getattr(self, "wwdg", None)):
            if counter is not None:
                counter.clock_changed()

    # -- the system reset --

    def request_reset(self, cause: int, why: str) -> None:
        """A watchdog or SCB_AIRCR.SYSRESETREQ resets the chip: the CPU stops now and the board
        resets between runs (`_system_reset`); `cause` is RCC_CSR's flag bit (watchdog.ResetCause)."""
        if self._reset_request is None:
            self._reset_request = (cause, why)
        st = self.hook_state
        st.deadline = st.cycles
        from hilbench.devices.f446.native import unicorn_library
        unicorn_library().uc_emu_stop(self.uc._uch)

    def _system_reset(self) -> None:
        """The chip's system reset (RM0390 6.1.2): the core restarts from the vector table with SRAM
        and flash as they are; every peripheral, the NVIC, SCB, SysTick and the core's registers
        back to their reset values; the backup domain (RCC_BDCR, the RTC, BKPxR) and RCC_CSR's
        reset flags kept, with the cause's flag and PINRSTF set."""
        assert self._reset_request is not None
        cause, _ = self._reset_request
        self._reset_request = None
        self.resets += 1
        for usart in self._usart_list:
            usart.take_back()
        old_events = self.events
        self.events = EventQueue(on_schedule=self._event_scheduled)
        for cycle, _, event in list(old_events._heap):   # the bench's own events (typed input) survive
            if event.alive and not isinstance(getattr(event.action, "__self__", None), Peripheral):
                self.events.schedule(cycle, event.action)
        st, wires = self.hook_state, self.wires
        for i in range(8):
            st.raise_irq[i] = -1
        for i in range(4):
            st.enabled[i] = st.pending[i] = st.levels[i] = 0
        st.pending[4] = 0
        for n in range(len(st.priority)):
            st.priority[n] = 0
        st.n_active, st.prigroup, st.vtor, st.scr, st.fpcar, st.fault, st.waiting = 0, 0, 0, 0, 0, 0, 0
        st.div0_trap = 0
        for k in range(len(wires.raise_ft)):
            wires.raise_ft[k] = -1
        for k in range(len(wires.ft_sr)):   # the fast timers are Python's again (new, stopped)
            wires.ft_sr[k] = wires.ft_uif[k] = wires.ft_uie[k] = 0
        quadrature = [(g.index, g.quad_mask) for g in self.gpio if g.quad_mask]   # type: ignore[attr-defined]
        for k in range(len(wires.us)):
            wires.us[k].handed = 0
        self.scs.mpu.value[0x04] = 0
        self.scs.mpu._install()   # its hooks off: the MPU is disabled at reset
        listeners = {name: (u.on_tx, u.on_tx_block) for name, u in self.usarts.items()}
        rtc, csr, bdcr, lse_ready_at = self.rtc, self.rcc.value[0x74], self.rcc.value[0x70], self.rcc.lse_ready_at
        self.nvic = ExceptionModel(self)
        self.scs = SystemSpace(self)
        self.bus = Bus(self)
        self._attach_peripherals(self.rcc.hse_hz, self._wiring, rtc=rtc)
        self.rcc.value[0x70], self.rcc.lse_ready_at = bdcr, lse_ready_at
        self.rcc.value[0x74] = (csr & 0xFE00_0000) | 1 << 26 | 1 << cause
        if lse_ready_at is not None and lse_ready_at > self.cycles:
            self.events.schedule(lse_ready_at, rtc.clock_changed)
        for name, (on_tx, on_tx_block) in listeners.items():
            self.usarts[name].on_tx, self.usarts[name].on_tx_block = on_tx, on_tx_block
        self.console.on_tx = self._console_tx
        for port, mask in quadrature:   # the bench's wiring of a quadrature output stays
            pins = [n for n in range(16) if mask >> n & 1]
            self.gpio[port].wire_quadrature(pins[0], pins[1])   # type: ignore[attr-defined]
        self.flash_access_changed(0, False, False, False)
        self.fp_access_changed()
        rtc.clock_changed()
        uc = self.uc
        from unicorn.arm_const import (UC_ARM_REG_BASEPRI, UC_ARM_REG_CONTROL, UC_ARM_REG_FAULTMASK,
                                       UC_ARM_REG_PRIMASK, UC_ARM_REG_PSP, UC_ARM_REG_XPSR)
        for reg, value in ((UC_ARM_REG_CONTROL, 0), (UC_ARM_REG_PRIMASK, 0), (UC_ARM_REG_BASEPRI, 0),
                           (UC_ARM_REG_FAULTMASK, 0), (UC_ARM_REG_PSP, 0), (UC_ARM_REG_LR, 0xFFFF_FFFF),
                           (UC_ARM_REG_XPSR, 0x0100_0000)):
            uc.reg_write(reg, value)
        self.nvic.changed()
        self.sleeping = False
        self._reset_cpu()

    def analog_volts(self, channel: int, pin: str | None, at_cycle: float) -> float:
        """The pin's voltage at a cycle (the pot's last value before `at_cycle`; the inputs change per frame)."""
        if pin == self.pot_pin:
            return self.pot_volts if at_cycle >= self._pot_changed_at else self._pot_before
        if pin == self.dac_pin:
            return self.dac.volts(self.dac_channel)
        if channel not in self._unwired_warned:
            self._unwired_warned.add(channel)
            self.rules.violate(RuleId.USAGE, f"ADC1 converts IN{channel}" + (f" ({pin})" if pin else " (internal)")
                               + ": nothing is wired to it in the bench; it reads 0 V")
        return 0.0

    # -- the wiring between peripherals: DMA requests and timer triggers --

    def dma_request(self, source: str) -> bool:
        """A peripheral's DMA request (`USART2_TX`, `ADC1`, `DAC1`, `TIM6_UP`, ...): True if an enabled
        stream of DMA1 or DMA2 selects it."""
        taken = False
        for dma in self.dmas:
            taken = dma.request(source) or taken
        return taken

    def dma_stream_enabled(self, source: str) -> None:
        """A stream selecting `source` was enabled: a request that is a level (a USART's TXE) is seen now."""
        usart = self.usarts.get(source.rsplit("_", 1)[0])
        if usart is not None and source.endswith("_TX"):
            usart.dma_tx_check()

    def af_level(self, port: int, pin: int, af: int) -> bool | None:
        """The level a peripheral drives on a pin in alternate-function mode (a timer's OCx), None if none does."""
        name = f"P{'ABCDEFGH'[port]}{pin}"
        for timer in self._cc_timers:
            if timer.value[0x20]:   # some CCxE set
                level = timer.af_level(name, af)
                if level is not None:
                    return level
        return None

    def af_edge(self, port: int, pin: int, af: int, level: bool) -> None:
        """A level change on a pin in alternate-function mode: a timer's input capture."""
        name = f"P{'ABCDEFGH'[port]}{pin}"
        for timer in self._cc_timers:
            if timer.value[0x20]:
                timer.pin_edge(name, af, level)

    def timer_trgo(self, timer: str) -> None:
        """A timer's TRGO pulse (CR2.MMS): to the ADC's and the DAC's external triggers."""
        self.adc.external_trigger(f"{timer}_TRGO")
        self.dac.timer_trigger(timer)
        for slave in self._cc_timers:
            slave.slave_trigger(timer)

    def dac_written(self, channel: int) -> None:
        if channel == self.dac_channel and self.on_dac_written is not None:
            self.on_dac_written(self.cycles)

    def _went_to_sleep(self) -> None:
        """WFI/WFE or sleep-on-exit stopped the CPU: the first sleep since idle_at was cleared ends a
        task tick's busy time (the C hook notes the sleeps and idle loops it handles itself)."""
        self.sleeping = True
        st = self.hook_state
        if not st.idle_at:
            st.idle_at = st.cycles

    def set_inputs(self, encoder_edges: int, pot_volts: float, bench_pulls_trigger_low: bool) -> None:
        if encoder_edges != self.encoder_edges:
            old, self.encoder_edges = self.encoder_edges, encoder_edges
            self.encoder_timer.encoder_moved(old)
        if pot_volts != self.pot_volts:
            self._pot_before, self.pot_volts, self._pot_changed_at = self.pot_volts, pot_volts, self.cycles
        trig = self.gpio[self.trigger_port]
        bit = 1 << self.trigger_bit
        low = trig.bench_low | bit if bench_pulls_trigger_low else trig.bench_low & ~bit   # type: ignore[attr-defined]
        if low != trig.bench_low:   # type: ignore[attr-defined]
            trig.set_bench(low=low)   # type: ignore[attr-defined]

    def pin_changed(self, port: int, levels: int) -> None:
        """A GPIO port's pin levels changed (from either side): note the trigger's falling edge."""
        if port == self.trigger_port:
            self._note_trigger()

    def mcu_pulls_trigger_low(self) -> bool:
        return self.gpio[self.trigger_port].mcu_drives_low(self.trigger_bit)   # type: ignore[attr-defined]

    def trigger_level_low(self) -> bool:
        return not self.gpio[self.trigger_port]._levels >> self.trigger_bit & 1   # type: ignore[attr-defined]

    def _note_trigger(self) -> None:
        low = self.trigger_level_low()
        if low and not self._trigger_low and self.trigger_fell_at is None:
            self.trigger_fell_at = self.cycles
            if self.on_trigger_fell is not None:
                self.on_trigger_fell()
        self._trigger_low = low

    def dac_volts(self) -> float:
        return self.dac.volts(self.dac_channel)

    def _console_tx(self, byte: int) -> None:
        if self.on_console is not None:
            self.on_console(byte)

    # -- running --

    def run_until(self, target: int) -> None:
        """Run the firmware until the virtual clock reaches `target` cycles."""
        while True:
            try:
                self._run_until(target)
                return
            except FaultTaken:
                continue   # the fault is pending: the loop enters its handler

    def _run_until(self, target: int) -> None:
        uc, nvic, events, st, wires, probes = self.uc, self.nvic, self.events, self.hook_state, self.wires, self.probes
        lib, uch = nvic.lib, uc._uch
        while st.cycles < target:
            events.fire_due(st.cycles)
            if self._reset_request is not None:
                self._system_reset()
                nvic, events = self.nvic, self.events
                continue
            if st.cycles >= st.raise_next:
                lib.hb_fire_raises(nvic._st)
            if st.waiting:
                handler = nvic.take(self.pc)
                if handler:
                    self.pc = handler
                    self.sleeping = False
                    continue
                if st.fault:
                    self._hook_fault()
            if self.sleeping:
                if st.waiting and nvic.wakes_from_sleep():
                    self.sleeping = False
                    continue
                nxt = events.next_cycle()
                raise_at = st.raise_next
                if raise_at != NO_RAISE and (nxt is None or raise_at < nxt):
                    nxt = raise_at
                st.cycles = target if nxt is None else max(st.cycles, min(nxt, target))
                continue
            for probe in probes:
                probe.before_run()
            nxt = events.next_cycle()
            st.deadline = target if nxt is None else min(nxt, target)
            st.stop = StopReason.NONE
            st.last_wfi = 0
            self._pending_fault = None
            wires.gen += 1   # the read cache starts empty: Python may have changed anything
            self._in_cpu = True
            try:
                uc.emu_start(self.pc | 1, 0xFFFFFFFE)
                if self._callback_error is not None:
                    error, self._callback_error = self._callback_error, None
                    raise error
            except UcError as exc:
                pending = getattr(self, "_pending_fault", None)
                if pending is not None:
                    self.fault(pending[0], pending[1], pending[2], pc=pending[3])
                if exc.errno == UC_ERR_INSN_INVALID:
                    self.fault(USAGEFAULT, 1 << 16, "undefined instruction", pc=self.pc_value())
                self.fault(HARDFAULT, 0, f"unicorn stopped: {exc}", pc=self.pc_value())
            finally:
                self._in_cpu = False
            self.pc = lib.hb_run_ended(uch, nvic._st) & ~1
            if self._after_run:
                actions, self._after_run = self._after_run, []
                for action in actions:
                    action()
                if st.stop == StopReason.NONE and not st.last_wfi:
                    continue   # stopped for the action (a memory map change), not by the firmware
            if self._reset_request is not None:
                self._system_reset()
                nvic, events = self.nvic, self.events
                continue
            if wires.us_tx_full:   # a USART's log of sent characters is nearly full: to their listeners now
                for usart in self._usart_list:
                    usart.drain_tx()
            if probes and st.stop == StopReason.NONE and any([probe.after_run() for probe in probes]):
                continue   # stopped by a debugger (a breakpoint, a step, a watchpoint), not by the firmware
            stop = st.stop
            if stop == StopReason.DEADLINE or stop == StopReason.NONE:
                if st.last_wfi:
                    self._went_to_sleep()
                elif stop == StopReason.NONE:
                    self.fault(HARDFAULT, 0, "the CPU stopped for no reason the bench knows (not WFI, not a "
                               "deadline)", pc=self.pc)
            elif stop == StopReason.FAULT:
                self._hook_fault()
            elif stop == StopReason.NOCP:
                self.fault(USAGEFAULT, 1 << 19, "an FP instruction with the FPU off (SCB_CPACR CP10/CP11 not "
                           "enabled)", pc=st.fault_pc)
            elif stop == StopReason.SLEEP:
                self._went_to_sleep()
        pending = lib.hb_usarts_settle(nvic._st)   # the handed-over USARTs; the others in Python
        for usart in self._usart_list:
            if not usart.handed:
                usart.settle()
            elif usart.slot is not None and pending >> usart.slot & 1:
                usart.drain_tx()

    @property
    def hclk_hz(self) -> int:
        return self.rcc.tree.hclk_hz
