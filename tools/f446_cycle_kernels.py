"""Hand-written Cortex-M4 kernels timed with DWT CYCCNT on the emulated STM32F446, each with the
cycles the Cortex-M4 TRM (ARM DDI 0439, "Instruction timings", and its FPU chapter) and RM0390
3.5 (flash wait states, ART accelerator) give for it, worked out by hand below.

Used by tests/test_f446_cycles.py and tools/bench_cycles.py. A kernel's program (built with
arm-none-eabi-gcc) turns the FPU and the cycle counter on, sets FLASH_ACR, runs `setup`, reads
CYCCNT, runs `body`, reads CYCCNT again and stores the difference at 0x2000_0000; the same
program with an empty body gives the two reads' own cost, which `measure` subtracts.

The TRM's figures used: data processing and MUL 1; a single LDR/STR 2, or 1 when it pipelines
behind a load/store before it (an LDR whose result is not its address); LDM/STM 1+N; a taken
branch 1+P with P = 2 (the refill, for a word-aligned target: the loop heads here are aligned);
SDIV/UDIV 2-12 by the quotient's size; VLDM/VSTM 1+N, VLDR/VSTR 2; VADD/VMUL 1; VMLA 3; VDIV and
VSQRT 14. With LATENCY = 5 a flash line (128 bits) read costs 5 wait states; the ART data cache
keeps 8 lines, so a word loop reading flash misses once every 4 words.
"""

from __future__ import annotations

import shutil
import struct
import subprocess
from dataclasses import dataclass
from pathlib import Path

ACR_ART_ON_5WS = (1 << 8) | (1 << 9) | (1 << 10) | 5    # PRFTEN, ICEN, DCEN, LATENCY 5
ACR_ART_OFF_5WS = 5
ACR_0WS = 0
RESULT_AT = 0x2000_0000


@dataclass(frozen=True)
class Kernel:
    name: str
    body: str              # the instructions timed
    trm_cycles: float      # what the TRM (and RM0390 for flash) gives for the body
    setup: str = ""
    acr: int = ACR_0WS
    today_instructions: int = 0   # the body's instruction count (what a 1-cycle-per-instruction clock shows)


def _loop(*lines: str) -> str:
    """A counted loop around `lines` (r7 iterations, set in the setup: `_count(n)`); its head is the
    16-bit SUBS, so the taken branch's refill is the same at any alignment."""
    body = "\n".join(f"  {line}" for line in lines)
    return f"1:\n  subs r7, r7, #1\n{body}\n  bne 1b\n"


def _count(n: int, line_aligned: bool = False) -> str:
    """The loop count; `line_aligned`: the loop then starts a 128-bit flash line (the setup's
    padding runs before the first CYCCNT read, and the two reads' 8 bytes follow it)."""
    pad = "\n  .p2align 4\n  nop.w\n  nop.w" if line_aligned else ""
    return f"movs r7, #{n}{pad}"


def kernels() -> list[Kernel]:
    n = 100
    rows = 20
    per_iteration = 1 + 1 + 2   # SUBS, BNE taken (1 + P); the body's cycles added below
    return [
        Kernel("MUL loop x100 (subs; mul; bne)", _loop("mul r2, r3, r4"), n * (per_iteration + 1) - 2,
               setup=f"movs r3, #3\n  movs r4, #5\n  {_count(n)}", today_instructions=3 * n),
        Kernel("MLA x8", "\n".join(["  mla r2, r3, r4, r2"] * 8), 8 * 2, today_instructions=8),
        Kernel("SDIV 16-bit quotient x8", "\n".join(["  sdiv r2, r3, r4"] * 8), 8 * 7,
               setup="ldr r3, =1000000\n  movs r4, #17", today_instructions=8),
        Kernel("UDIV 32-bit quotient x8", "\n".join(["  udiv r2, r3, r4"] * 8), 8 * 12,
               setup="mvn r3, #0\n  movs r4, #1", today_instructions=8),
        Kernel("UDIV quotient 0 x8", "\n".join(["  udiv r2, r3, r4"] * 8), 8 * 2,
               setup="movs r3, #3\n  movs r4, #7", today_instructions=8),
        # Each LDR pipelines behind the load before it (the first behind the CYCCNT read).
        Kernel("LDR independent x8", "\n".join(f"  ldr r{2 + i % 6}, [r1, #{4 * i}]" for i in range(8)), 8,
               setup="ldr r1, =0x20001000", today_instructions=8),
        # A load whose base is the load before's result does not pipeline: 2 each, the first 1.
        Kernel("LDR dependent chain x8", "\n".join(["  ldr r1, [r1]"] * 8), 1 + 7 * 2,
               setup="ldr r1, =0x20001000\n  str r1, [r1]", today_instructions=8),
        Kernel("LDM/STM 8 registers", "  ldmia r1, {r2-r8, r10}\n  stmia r0, {r2-r8, r10}", 2 * (1 + 8),
               setup="ldr r1, =0x20001000\n  ldr r0, =0x20002000", today_instructions=2),
        Kernel("memcpy SRAM->SRAM 64 words", _loop("ldr r3, [r1], #4", "str r3, [r0], #4"),
               64 * (per_iteration + 2 + 1) - 2, setup=f"ldr r1, =0x20001000\n  ldr r0, =0x20002000\n  {_count(64)}",
               today_instructions=4 * 64),
        Kernel("float32 20x5 matrix-vector product (VLDM, VMUL, VMLA)",
               "  vldmia r2, {s0-s4}\n" + _loop("vldmia r1!, {s8-s12}", "vmul.f32 s5, s8, s0",
                                                "vmla.f32 s5, s9, s1", "vmla.f32 s5, s10, s2",
                                                "vmla.f32 s5, s11, s3", "vmla.f32 s5, s12, s4",
                                                "vstmia r0!, {s5}"),
               (1 + 5) + rows * (per_iteration + (1 + 5) + 1 + 4 * 3 + (1 + 1)) - 2,
               setup=f"ldr r1, =0x20001000\n  ldr r0, =0x20002000\n  ldr r2, =0x20003000\n  {_count(rows)}",
               today_instructions=1 + rows * 9),
        Kernel("VDIV x4", "\n".join(["  vdiv.f32 s0, s1, s2"] * 4), 4 * 14,
               setup="vmov.f32 s1, #3.0\n  vmov.f32 s2, #1.5", today_instructions=4),
        Kernel("VSQRT x4", "\n".join(["  vsqrt.f32 s0, s1"] * 4), 4 * 14, setup="vmov.f32 s1, #3.0",
               today_instructions=4),
        Kernel("VADD/VMUL x8", "\n".join(["  vadd.f32 s0, s1, s2", "  vmul.f32 s3, s4, s5"] * 4), 8,
               today_instructions=8),
        # Flash at LATENCY 5: a line miss (5 wait states) every 4 words with the data cache on...
        Kernel("memcpy flash->SRAM 64 words, 5 WS, ART on", _loop("ldr r3, [r1], #4", "str r3, [r0], #4"),
               64 * (per_iteration + 2 + 1) - 2 + 16 * 5,
               setup=f"ldr r1, =0x08004000\n  ldr r0, =0x20002000\n  {_count(64, line_aligned=True)}",
               acr=ACR_ART_ON_5WS, today_instructions=4 * 64),
        # ...and at every word with the ART off (the loop's code, one line, stays in the line buffer).
        Kernel("memcpy flash->SRAM 64 words, 5 WS, ART off", _loop("ldr r3, [r1], #4", "str r3, [r0], #4"),
               64 * (per_iteration + 2 + 1) - 2 + 64 * 5,
               setup=f"ldr r1, =0x08004000\n  ldr r0, =0x20002000\n  {_count(64, line_aligned=True)}",
               acr=ACR_ART_OFF_5WS, today_instructions=4 * 64),
    ]


def _program(body: str, setup: str, acr: int) -> str:
    return f"""
.syntax unified
.cpu cortex-m4
.fpu fpv4-sp-d16
.thumb
.section .isr_vector,"a"
.word 0x20020000
.word reset
.text
.thumb_func
.global reset
reset:
  ldr r0, =0xE000ED88      @ CPACR: CP10, CP11 full access
  ldr r1, [r0]
  orr r1, r1, #0xF00000
  str r1, [r0]
  ldr r0, =0xE000EDFC      @ DEMCR.TRCENA
  ldr r1, [r0]
  orr r1, r1, #(1 << 24)
  str r1, [r0]
  ldr r0, =0xE0001000      @ DWT_CTRL.CYCCNTENA
  ldr r1, [r0]
  orr r1, r1, #1
  str r1, [r0]
  ldr r0, =0x40023C00      @ FLASH_ACR
  ldr r1, ={acr:#x}
  str r1, [r0]
  dsb
  isb
  {setup}
  ldr r11, =0xE0001004     @ DWT_CYCCNT
  ldr r9, [r11]
{body}
  ldr r10, [r11]
  sub r10, r10, r9
  ldr r0, ={RESULT_AT:#x}
  str r10, [r0]
done:
  b done
.ltorg
"""


def have_arm_gcc() -> bool:
    return shutil.which("arm-none-eabi-gcc") is not None


def build(tmp: Path, name: str, source: str) -> Path:
    """Assemble and link `source` with arm-none-eabi-gcc at 0x0800_0000; the ELF's path."""
    src, elf, script = tmp / f"{name}.s", tmp / f"{name}.elf", tmp / f"{name}.ld"
    src.write_text(source)
    script.write_text("SECTIONS { . = 0x08000000; .isr_vector : { *(.isr_vector) } .text : { *(.text) } }\n")
    subprocess.run(["arm-none-eabi-gcc", "-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-nostdlib",
                    "-nostartfiles", "-T", str(script), "-o", str(elf), str(src)],
                   check=True, capture_output=True, text=True)
    return elf


def run_program(elf: Path, cycles: int = 200_000) -> int:
    """Run a kernel program on the emulated F446; the CYCCNT difference it stored."""
    from hilbench.mcu.f446.board import Board
    from hilbench.mcu.f446.elf import load_elf

    board = Board(load_elf(elf))
    board.run_until(cycles)
    return int(struct.unpack("<I", board.uc.mem_read(RESULT_AT, 4))[0])


def measure(tmp: Path, kernel: Kernel) -> int:
    """The kernel body's cycles by CYCCNT, less the two reads' own cost (the same program, empty)."""
    slug = "".join(c if c.isalnum() else "_" for c in kernel.name)[:40]
    timed = run_program(build(tmp, slug, _program(kernel.body, kernel.setup, kernel.acr)))
    empty = run_program(build(tmp, slug + "_empty", _program("", kernel.setup, kernel.acr)))
    return timed - empty


def program(body: str, setup: str = "", acr: int = ACR_0WS) -> str:
    """A kernel program's source (for tests that time their own sequences)."""
    return _program(body, setup, acr)
