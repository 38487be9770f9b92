"""A class of hand-ins for `hilbench grade`: board ELFs built from the repo's firmware with different
horizons and weights, and a few broken ones.

    .venv/bin/python tools/grade_class.py OUT_DIR [--good 17]   # OUT_DIR/student_NN.elf and the broken ones

The good ones are the lab's board firmware (`make -C firmware arm` through the build cache,
hilbench/devices/f446/build.py board_elf), each of its own design (`--set controller.horizon=...`,
`controller.Qy`, `controller.Ru`), so their bytes, flash use and compute time differ. The broken
ones are tiny hand-assembled programs (arm-none-eabi-as + ld) that boot and print like a
firmware, then:
  - hardfault:   pull PA12 low, run ~0.2 s, execute an undefined instruction (UsageFault -> HardFault);
  - never_starts: pull PA12 low, then sleep forever: no DAC write, no task line;
  - late:        pull PA12 low, then write the DAC and spin for ~19 ms at 16 MHz, never sleeping: the
                 task misses its 10 ms deadline every period.
Nothing here is committed as an ELF: tests and tools/bench_grade.py build them into a temporary
folder (the good ones' builds are cached by design hash under build/firmware/).
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
from pathlib import Path

VECTORS = 16 + 97        # the STM32F446's vector table: 16 system exceptions + 97 interrupts
SRAM_TOP = 0x2002_0000

# (horizon, Qy, Ru) of the good hand-ins, in order; more than listed cycle with longer horizons.
DESIGNS = [(20, 10.0, 0.01), (10, 10.0, 0.01), (15, 10.0, 0.01), (25, 10.0, 0.01), (30, 10.0, 0.01),
           (20, 20.0, 0.01), (20, 5.0, 0.01), (20, 10.0, 0.02), (20, 10.0, 0.005), (12, 15.0, 0.01),
           (18, 8.0, 0.015), (22, 12.0, 0.01), (40, 10.0, 0.01), (16, 10.0, 0.03), (24, 6.0, 0.008),
           (14, 10.0, 0.01), (35, 10.0, 0.01), (28, 14.0, 0.012), (8, 10.0, 0.01), (45, 10.0, 0.01)]
BROKEN = ("hardfault", "never_starts", "late")

_BOOT = """
reset:
  ldr r1, =0x40023840      @ RCC_APB1ENR: USART2EN, DACEN
  ldr r2, [r1]
  orr r2, r2, #(1 << 17)
  orr r2, r2, #(1 << 29)
  str r2, [r1]
  ldr r1, =0x40004400      @ USART2 at 115200 from the 16 MHz HSI
  movs r2, #139
  str r2, [r1, #8]
  ldr r2, =0x200C
  str r2, [r1, #12]
  movs r0, #'h'
  bl putc
  movs r0, #'i'
  bl putc
  movs r0, #10
  bl putc
  ldr r1, =0x40023830      @ RCC_AHB1ENR: GPIOA
  ldr r2, [r1]
  orr r2, r2, #1
  str r2, [r1]
  ldr r1, =0x40020000
  ldr r2, [r1]
  orr r2, r2, #(1 << 24)   @ PA12 output
  str r2, [r1]
  ldr r2, =(1 << 28)
  str r2, [r1, #0x18]      @ BSRR: PA12 low, the trigger
"""

_PUTC = """
.thumb_func
putc:
  ldr r1, =0x40004400
1:
  ldr r2, [r1]
  tst r2, #0x80            @ TXE
  beq 1b
  str r0, [r1, #4]
  bx lr
"""

PROGRAMS = {
    "hardfault": """
  ldr r3, =4000000
1:
  subs r3, r3, #1
  bne 1b
  .type boom, %function
boom:
  udf #0
""",
    "never_starts": """
sleep:
  wfi
  b sleep
""",
    "late": """
  ldr r1, =0x40007400      @ DAC_CR: EN1
  movs r2, #1
  str r2, [r1]
tick:
  ldr r1, =0x40007408      @ DAC_DHR12R1: the task's output
  ldr r2, =2048
  str r2, [r1]
  ldr r3, =100000          @ ~19 ms of work at 16 MHz, never sleeping
1:
  subs r3, r3, #1
  bne 1b
  b tick
""",
}


def have_arm_gcc() -> bool:
    return shutil.which("arm-none-eabi-gcc") is not None and shutil.which("arm-none-eabi-as") is not None


def broken_elf(folder: Path, kind: str) -> Path:
    """One of the broken hand-ins (BROKEN), assembled into folder/<kind>.elf."""
    work = folder / f".{kind}-build"
    work.mkdir(parents=True, exist_ok=True)
    lines = [".syntax unified", ".cpu cortex-m4", ".thumb", ".section .isr_vector,\"a\"", f".word {SRAM_TOP:#x}",
             ".word reset"] + [".word spin"] * (VECTORS - 2)
    lines += [".text", ".thumb_func", "spin:", "  b spin", ".thumb_func", ".global reset", _BOOT, PROGRAMS[kind], _PUTC]
    src, obj, script = work / "prog.s", work / "prog.o", work / "prog.ld"
    src.write_text("\n".join(lines) + "\n")
    script.write_text("SECTIONS { . = 0x08000000; .isr_vector : { *(.isr_vector) } .text : { *(.text) } }\n")
    elf = folder / f"{kind}.elf"
    subprocess.run(["arm-none-eabi-as", "-mcpu=cortex-m4", "-mthumb", "-o", str(obj), str(src)], check=True,
                   capture_output=True, text=True)
    subprocess.run(["arm-none-eabi-ld", "-T", str(script), "-o", str(elf), str(obj)], check=True,
                   capture_output=True, text=True)
    shutil.rmtree(work)
    return elf


def good_elf(folder: Path, index: int) -> Path:
    """The index-th good hand-in: the board firmware of DESIGNS[index], copied to folder/student_NN.elf."""
    from hilbench.config import load_config
    from hilbench.control.design import design_from_config
    from hilbench.devices.f446.build import board_elf

    horizon, qy, ru = DESIGNS[index % len(DESIGNS)]
    horizon += 5 * (index // len(DESIGNS))
    config = load_config(None, [f"controller.horizon={horizon}", f"controller.Qy={qy}", f"controller.Ru={ru}"])
    elf = folder / f"student_{index + 1:02d}.elf"
    shutil.copyfile(board_elf(config, design_from_config(config)), elf)
    return elf


def build_class(folder: Path, good: int = 17, broken: tuple[str, ...] = BROKEN) -> list[Path]:
    """`good` board ELFs and the broken ones in `folder`; their paths."""
    folder.mkdir(parents=True, exist_ok=True)
    return [good_elf(folder, i) for i in range(good)] + [broken_elf(folder, kind) for kind in broken]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path, help="the class folder to write")
    parser.add_argument("--good", type=int, default=17, help="good hand-ins (default 17; with the 3 broken: 20)")
    args = parser.parse_args()
    if not have_arm_gcc():
        print("arm-none-eabi-gcc and binutils are needed (tools/install-system-deps.sh)", file=sys.stderr)
        return 2
    for path in build_class(args.out, args.good):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
