"""CoreMark on the emulated STM32F446: build it (arm-none-eabi-gcc, the unmodified eembc/coremark
sources in firmware/third_party/coremark/ and the F446 port in firmware/ports/coremark_f446/),
run it, and read its report from USART2.

    from coremark_f446 import build_coremark, run_coremark
    elf = build_coremark(out_dir, art=True, iterations=60)
    report = run_coremark(elf)          # report.coremark_per_mhz, report.cycles, report.text

The port times the run with DWT CYCCNT at HCLK 168 MHz (5 flash wait states, the ART accelerator
on or off by `art`), so CoreMark's own "Iterations/Sec" is the score at 168 MHz and
CoreMark/MHz = Iterations/Sec / 168. CoreMark asks for 10 s of run for a reportable score; a
few dozen iterations (a few tenths of a second at 168 MHz) give the same per-iteration figure,
and the report then carries CoreMark's own "ERROR! Must execute for at least 10 secs" line.
"""

from __future__ import annotations

import re
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FIRMWARE = ROOT / "firmware"
COREMARK = FIRMWARE / "third_party" / "coremark"
PORT = FIRMWARE / "ports" / "coremark_f446"
HCLK_HZ = 168_000_000
SOURCES = [COREMARK / f for f in ("core_list_join.c", "core_main.c", "core_matrix.c", "core_state.c", "core_util.c")]
PORT_SOURCES = [PORT / "core_portme.c", PORT / "startup.c", FIRMWARE / "ports" / "cortex_m4f" / "reset.c"]
# core_main.c's known CRCs for the 2K performance run (seeds 0, 0, 0x66)
PERFORMANCE_CRCS = {"crclist": 0xE714, "crcmatrix": 0x1FD7, "crcstate": 0x8E3A}
CFLAGS = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard", "-O2", "-ffunction-sections",
          "-fdata-sections", "-w"]


@dataclass(frozen=True)
class CoreMarkReport:
    text: str
    iterations: int
    cycles: int
    iterations_per_sec: float
    crcs_ok: bool        # the list, matrix and state CRCs CoreMark's 2K performance run must give

    @property
    def coremark_per_mhz(self) -> float:
        return self.iterations_per_sec / (HCLK_HZ / 1e6)


def build_coremark(out_dir: Path, art: bool = True, iterations: int = 60) -> Path:
    """The CoreMark ELF for the F446 at -O2, ART on or off; its path."""
    out_dir.mkdir(parents=True, exist_ok=True)
    elf = out_dir / f"coremark_{'art' if art else 'noart'}_{iterations}.elf"
    flags_str = " ".join(CFLAGS[:-1])
    command = ["arm-none-eabi-gcc", *CFLAGS, f"-DITERATIONS={iterations}", f"-DCOREMARK_ART={int(art)}",
               "-DPERFORMANCE_RUN=1", f'-DFLAGS_STR="{flags_str}"', f"-I{COREMARK}", f"-I{PORT}",
               f"-I{FIRMWARE / 'ports' / 'stm32f446'}", *map(str, SOURCES + PORT_SOURCES), "-nostartfiles",
               "--specs=nano.specs", "--specs=nosys.specs", "-Wl,--gc-sections",
               f"-Wl,-T,{FIRMWARE / 'ports' / 'stm32f446' / 'linker.ld'}", "-o", str(elf)]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        raise RuntimeError(f"building CoreMark failed:\n{done.stderr[-3000:]}")
    return elf


def parse_report(text: str) -> CoreMarkReport:
    def number(label: str) -> float:
        found = re.search(rf"^{re.escape(label)}\s*:\s*([0-9.]+)", text, re.MULTILINE)
        if found is None:
            raise RuntimeError(f"CoreMark's report has no {label!r} line:\n{text}")
        return float(found.group(1))

    crcs = {name: re.search(rf"^\[0\]{name}\s*:\s*(0x[0-9a-f]+)", text, re.MULTILINE)
            for name in ("crclist", "crcmatrix", "crcstate")}
    crcs_ok = all(m is not None and int(m.group(1), 16) == PERFORMANCE_CRCS[name] for name, m in crcs.items())
    return CoreMarkReport(text, int(number("Iterations")), int(number("Total cycles")),
                          number("Iterations/Sec"), crcs_ok)


def run_coremark(elf: Path, max_seconds: float = 5.0, timing: dict[str, float] | None = None) -> CoreMarkReport:
    """Run the ELF on the emulated F446 until it prints `CoreMark done` (at most `max_seconds` of
    virtual time); its report. `timing` gets "run_s": the wall seconds from the start of the run
    (the board built) to the report."""
    from hilbench.devices.f446.board import Board
    from hilbench.devices.f446.elf import load_elf
    from hilbench.devices.f446.rules import RuleChecker

    board = Board(load_elf(elf), rules=RuleChecker())
    out = bytearray()
    board.on_console = out.append
    step = HCLK_HZ // 20
    t0 = time.perf_counter()
    while b"CoreMark done" not in out and board.cycles < max_seconds * HCLK_HZ:
        board.run_until(board.cycles + step)
    if timing is not None:
        timing["run_s"] = time.perf_counter() - t0
    text = out.decode(errors="replace")
    if "CoreMark done" not in text:
        raise RuntimeError(f"{elf}: CoreMark did not finish within {max_seconds} s of virtual time:\n{text}")
    return parse_report(text)
