#!/usr/bin/env python3
"""Benchmark: the emulated STM32F446's cycle clock against the Cortex-M4 TRM, and its speed.

1. Kernels (tools/f446_cycle_kernels.py, built with arm-none-eabi-gcc): each one's cycles by
   DWT CYCCNT on the emulator beside the TRM's typical figure worked out by hand (and RM0390's
   flash wait states for the flash-bound ones), the ratio, and what a one-cycle-per-instruction
   clock (the emulator before this model) showed.
2. CoreMark (eembc/coremark, firmware/third_party/coremark/, the F446 port in
   firmware/ports/coremark_f446/, gcc -O2) at 168 MHz with 5 flash wait states, the ART
   accelerator on and off: CoreMark's own Iterations/Sec and CoreMark/MHz.
3. Speed on compute-bound code: the same CoreMark ELF (ART on) on the emulator and on unicorn
   alone with no hooks (flash, SRAM and the peripheral space mapped as plain memory, the few
   status bits the port polls preset), taking turns R times; the median wall times and their
   ratio (unicorn alone / emulator; the aim is >= 0.60), and unicorn alone with one memory hook
   that nothing triggers (what the emulator's MMIO and flash data hooks cost before they became a
   protection hook and a virtual-TLB alias), with an empty C block hook (the floor of any
   per-block cycle accounting) and with flash data reads seen through the virtual-TLB alias the
   emulator uses (tools/bench_unicorn_probes.c). The emulator is timed both from
   the start of its run (like unicorn alone, whose mapping is not timed) and with the board's
   construction.

    .venv/bin/python tools/bench_cycles.py [--rounds 3] [--iterations 60] [--skip-speed]
"""

from __future__ import annotations

import argparse
import ctypes
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

from coremark_f446 import HCLK_HZ, build_coremark, run_coremark  # noqa: E402
from f446_cycle_kernels import kernels, measure  # noqa: E402


def kernel_table(tmp: Path) -> None:
    print(f"{'kernel':58s} {'CYCCNT':>7s} {'TRM':>7s} {'ratio':>6s} {'1/instr':>8s}")
    worst = 0.0
    for k in kernels():
        cycles = measure(tmp, k)
        ratio = cycles / k.trm_cycles
        worst = max(worst, abs(ratio - 1.0))
        print(f"{k.name:58s} {cycles:7d} {k.trm_cycles:7.0f} {ratio:6.3f} {k.today_instructions / k.trm_cycles:8.2f}")
    print(f"worst kernel off the TRM by {100 * worst:.1f} % (aim: within 10 %)")


def build_probes(tmp: Path) -> ctypes.CDLL:
    """tools/bench_unicorn_probes.c built against the unicorn wheel's libunicorn.so.2."""
    from hilbench.devices.f446.native import _unicorn_dirs

    include, lib_dir = _unicorn_dirs()
    out = tmp / "libbench_unicorn_probes.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-Wall", "-Wextra", "-Werror", f"-I{include}",
                    str(ROOT / "tools" / "bench_unicorn_probes.c"), "-o", str(out), f"-L{lib_dir}",
                    "-l:libunicorn.so.2", f"-Wl,-rpath,{lib_dir}"], check=True)
    lib = ctypes.CDLL(str(out))
    lib.probe_block_hook.argtypes = [ctypes.c_void_p]
    lib.probe_flash_alias.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    lib.probe_alias_reads.restype = lib.probe_tlb_fills.restype = ctypes.c_uint64
    return lib


def unicorn_alone(elf: Path, memory_hook: bool = False, probes: ctypes.CDLL | None = None,
                  block_hook: bool = False, flash_alias: bool = False, count_flash_reads: list[int] | None = None) -> float:
    """Wall seconds of the ELF on unicorn with no hooks, from reset to portable_fini; `memory_hook`:
    with one memory hook on an address nothing touches (what any memory hook costs by itself:
    unicorn then takes its slow path for every load and store); `block_hook`: with an empty C block
    hook; `flash_alias`: data reads from flash through the virtual-TLB alias (both from `probes`);
    `count_flash_reads`: a memory hook on the flash counts its data reads into it (slow path)."""
    import struct

    from unicorn import UC_ARCH_ARM, UC_HOOK_MEM_READ, UC_HOOK_MEM_WRITE, UC_MODE_MCLASS, UC_MODE_THUMB, UC_PROT_ALL, Uc
    from unicorn.arm_const import UC_ARM_REG_MSP, UC_ARM_REG_PC, UC_ARM_REG_SP, UC_CPU_ARM_CORTEX_M4

    from hilbench.devices.f446.elf import FLASH_BASE, FLASH_SIZE, SRAM_BASE, SRAM_SIZE, load_elf

    image = load_elf(elf)
    end = next(addr for addr, name in image.symbols.items() if name == "portable_fini")
    uc = Uc(UC_ARCH_ARM, UC_MODE_THUMB | UC_MODE_MCLASS)
    uc.ctl_set_cpu_model(UC_CPU_ARM_CORTEX_M4)
    flash = ctypes.create_string_buffer(image.flash, FLASH_SIZE)
    uc.mem_map_ptr(FLASH_BASE, FLASH_SIZE, UC_PROT_ALL, ctypes.addressof(flash))
    uc.mem_map_ptr(0, FLASH_SIZE, UC_PROT_ALL, ctypes.addressof(flash))
    uc.mem_map(SRAM_BASE, SRAM_SIZE, UC_PROT_ALL)
    uc.mem_map(0x4000_0000, 0x8_0000, UC_PROT_ALL)
    uc.mem_map(0xE000_0000, 0x10_0000, UC_PROT_ALL)
    uc.mem_write(0x4002_3800, struct.pack("<I", 1 << 25))      # RCC_CR.PLLRDY
    uc.mem_write(0x4002_3808, struct.pack("<I", 2 << 2))       # RCC_CFGR.SWS = PLL
    uc.mem_write(0x4000_4400, struct.pack("<I", 0xC0))         # USART2_SR: TXE, TC
    sp, reset = struct.unpack_from("<II", image.flash, 0)
    uc.reg_write(UC_ARM_REG_MSP, sp)
    uc.reg_write(UC_ARM_REG_SP, sp)
    if memory_hook:
        uc.hook_add(UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE, lambda *_: None, begin=0x6000_0000, end=0x6000_000F)
    if block_hook and probes is not None and probes.probe_block_hook(uc._uch) != 0:
        raise RuntimeError("unicorn: the probe's block hook failed")
    if flash_alias and probes is not None and probes.probe_flash_alias(uc._uch, ctypes.addressof(flash)) != 0:
        raise RuntimeError("unicorn: the probe's flash alias failed")
    if count_flash_reads is not None:
        def count(*_: object) -> None:
            count_flash_reads[0] += 1
        uc.hook_add(UC_HOOK_MEM_READ, count, begin=FLASH_BASE, end=FLASH_BASE + FLASH_SIZE - 1)
        uc.hook_add(UC_HOOK_MEM_READ, count, begin=0, end=FLASH_SIZE - 1)
    t0 = time.perf_counter()
    uc.emu_start(reset | 1, end & ~1)
    elapsed = time.perf_counter() - t0
    if uc.reg_read(UC_ARM_REG_PC) & ~1 != end & ~1:
        raise RuntimeError(f"{elf}: unicorn alone stopped at {uc.reg_read(UC_ARM_REG_PC):#x}, not portable_fini")
    return elapsed


def emulator(elf: Path) -> tuple[float, float]:
    """Wall seconds of the ELF on the emulated F446 until its report is out: from the start of its
    run, and with the board's construction."""
    timing: dict[str, float] = {}
    t0 = time.perf_counter()
    run_coremark(elf, timing=timing)
    return timing["run_s"], time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--iterations", type=int, default=60, help="CoreMark iterations (default 60)")
    parser.add_argument("--skip-speed", action="store_true", help="no side-by-side speed measurement")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        print("== kernels (cycles by DWT CYCCNT; TRM: ARM DDI 0439 timings, RM0390 3.5 for flash)")
        kernel_table(tmp)
        print(f"\n== CoreMark, gcc -O2, {args.iterations} iterations, HCLK {HCLK_HZ / 1e6:g} MHz, FLASH_ACR.LATENCY 5")
        figures = {}
        for art in (True, False):
            elf = build_coremark(tmp, art=art, iterations=args.iterations)
            report = run_coremark(elf)
            figures[art] = report.coremark_per_mhz
            print(f"  ART {'on ' if art else 'off'}: Iterations/Sec {report.iterations_per_sec:.2f}, "
                  f"CoreMark/MHz {report.coremark_per_mhz:.3f}, {report.cycles} cycles, "
                  f"CRCs {'validated' if report.crcs_ok else 'WRONG'}")
        print(f"  ART off / ART on: {figures[False] / figures[True]:.3f}")
        if args.skip_speed:
            return
        print(f"\n== speed on CoreMark (ART on), {args.rounds} rounds taking turns")
        elf = build_coremark(tmp, art=True, iterations=args.iterations)
        probes = build_probes(tmp)
        flash_reads = [0]
        unicorn_alone(elf, count_flash_reads=flash_reads)
        unicorn_alone(elf, probes=probes, flash_alias=True)
        aliased = probes.probe_alias_reads()
        print(f"  CoreMark's data reads from flash: {flash_reads[0]} by a memory hook, {aliased} through the "
              f"virtual-TLB alias ({probes.probe_tlb_fills()} TLB fills)")
        times: dict[str, list[float]] = {k: [] for k in ("alone", "hooked", "block", "alias", "run", "built")}
        for _ in range(args.rounds):
            times["alone"].append(unicorn_alone(elf))
            times["hooked"].append(unicorn_alone(elf, memory_hook=True))
            times["block"].append(unicorn_alone(elf, probes=probes, block_hook=True))
            times["alias"].append(unicorn_alone(elf, probes=probes, flash_alias=True, block_hook=True))
            run_s, built_s = emulator(elf)
            times["run"].append(run_s)
            times["built"].append(built_s)
        m = {k: statistics.median(v) for k, v in times.items()}
        a = m["alone"]
        print(f"  load average {os.getloadavg()[0]:.1f}; medians of {args.rounds} rounds, wall s (unicorn alone / it):")
        for key, label in (("alone", "unicorn alone, no hooks"),
                           ("hooked", "unicorn + one idle memory hook"),
                           ("block", "unicorn + an empty C block hook"),
                           ("alias", "unicorn + empty block hook + flash data reads by virtual-TLB alias"),
                           ("run", "emulated F446, from the start of its run"),
                           ("built", "emulated F446, with the board's construction")):
            print(f"  {label:70s} {m[key]:6.3f} s  {a / m[key]:5.2f}")
        print(f"  emulator speed / unicorn's own: {a / m['run']:.2f} from the run's start, {a / m['built']:.2f} "
              f"with construction (aim: >= 0.60)")

if __name__ == "__main__":
    main()
