"""Small C programs against ST's HAL (the sources firmware/third_party vendors) for the f446 tests.

`build_hal_elf(tmp_path, main_c, modules)` compiles `main_c` with ST's startup file,
system_stm32f4xx.c and the HAL modules named (`"rtc"` -> stm32f4xx_hal_rtc.c and
stm32f4xx_hal_rtc_ex.c if it exists), with a stm32f4xx_hal_conf.h enabling exactly those, and
links them with the HAL port's linker script. `main_c` defines `main`; `SysTick_Handler` calling
`HAL_IncTick` is provided, and `report(code)` stores a result word the test reads at the symbol
`result` (0 while running). The ELF runs on `Board` like any other (see `run_hal`).
"""

from __future__ import annotations

import subprocess
from pathlib import Path

from tests.support.f446_programs import needs_arm_gcc  # noqa: F401 (re-exported for the tests)

ROOT = Path(__file__).resolve().parents[2]
FIRMWARE = ROOT / "firmware"
TP = FIRMWARE / "third_party"
HAL = TP / "stm32f4xx-hal-driver"
DEVICE = TP / "cmsis-device-f4"
LINKER = FIRMWARE / "ports" / "hal_freertos" / "STM32F446RETx_FLASH.ld"
ALWAYS = ("", "cortex", "rcc", "rcc_ex", "gpio", "pwr", "pwr_ex", "flash", "flash_ex", "dma")

CONF = """#ifndef STM32F4XX_HAL_CONF_H
#define STM32F4XX_HAL_CONF_H
#define HAL_MODULE_ENABLED
{enables}
#define HSE_VALUE 8000000U
#define HSE_STARTUP_TIMEOUT 100U
#define HSI_VALUE 16000000U
#define LSI_VALUE 32000U
#define LSE_VALUE 32768U
#define LSE_STARTUP_TIMEOUT 5000U
#define EXTERNAL_CLOCK_VALUE 12288000U
#define VDD_VALUE 3300U
#define TICK_INT_PRIORITY 0x0FU
#define USE_RTOS 0U
#define PREFETCH_ENABLE 1U
#define INSTRUCTION_CACHE_ENABLE 1U
#define DATA_CACHE_ENABLE 1U
#define USE_SPI_CRC 0U
{includes}
#define assert_param(expr) ((void)0U)
#endif
"""

PRELUDE = """#include "stm32f4xx_hal.h"
volatile uint32_t result;
static void report(uint32_t code) { result = code; for (;;) { __WFI(); } }
void SysTick_Handler(void) { HAL_IncTick(); }
"""


def _sources(module: str) -> list[Path]:
    stem = "stm32f4xx_hal" + (f"_{module}" if module else "")
    out = [HAL / "Src" / f"{stem}.c"]
    ex = HAL / "Src" / f"{stem}_ex.c"
    if module and ex.is_file() and not module.endswith("_ex"):
        out.append(ex)
    return [p for p in out if p.is_file()]


def build_hal_elf(tmp_path: Path, main_c: str, modules: tuple[str, ...] = (), name: str = "hal_prog",
                  ldflags: tuple[str, ...] = ()) -> Path:
    mods = tuple(dict.fromkeys(ALWAYS + modules))
    enables = "\n".join(f"#define HAL_{m.upper()}_MODULE_ENABLED" for m in mods if m and not m.endswith("_ex"))
    includes = "\n".join(f'#include "stm32f4xx_hal_{m}.h"' for m in mods if m and not m.endswith("_ex")
                         and (HAL / "Inc" / f"stm32f4xx_hal_{m}.h").is_file())
    inc = tmp_path / f"{name}_inc"
    inc.mkdir(exist_ok=True)
    (inc / "stm32f4xx_hal_conf.h").write_text(CONF.format(enables=enables, includes=includes))
    main = tmp_path / f"{name}.c"
    main.write_text(PRELUDE + main_c)
    sources = sorted({p for m in mods for p in _sources(m)})
    arch = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]
    elf = tmp_path / f"{name}.elf"
    cmd = ["arm-none-eabi-gcc", *arch, "-std=gnu11", "-O1", "-g", "-w", "-ffunction-sections", "-fdata-sections",
           "-DSTM32F446xx", "-DUSE_HAL_DRIVER", f"-I{inc}", f"-I{HAL / 'Inc'}", f"-I{DEVICE / 'Include'}",
           f"-I{TP / 'CMSIS_5' / 'CMSIS' / 'Core' / 'Include'}",
           str(DEVICE / "Source" / "Templates" / "gcc" / "startup_stm32f446xx.s"),
           str(DEVICE / "Source" / "Templates" / "system_stm32f4xx.c"), *map(str, sources), str(main),
           "--specs=nano.specs", "--specs=nosys.specs", "-Wl,--gc-sections", f"-Wl,-T,{LINKER}", *ldflags, "-o", str(elf)]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    return elf


def run_hal(elf: Path, seconds: float, prepare=None, **board_args):   # type: ignore[no-untyped-def]
    """Run the ELF on a Board for `seconds` of virtual time at 16 MHz HSI (the HAL's reset clock,
    unless the program changes it), until `result` is set: (board, the value of `result`).
    `prepare(board)` is called before the firmware runs (to attach listeners)."""
    import struct

    from elftools.elf.elffile import ELFFile

    from hilbench.devices.f446.board import Board
    from hilbench.devices.f446.elf import load_elf

    board = Board(load_elf(elf), **board_args)
    if prepare is not None:
        prepare(board)
    step = int(0.01 * 16e6)
    end = int(seconds * 16e6)
    with open(elf, "rb") as f:
        symtab = ELFFile(f).get_section_by_name(".symtab")
        addr = symtab.get_symbol_by_name("result")[0]["st_value"]
    while board.cycles < end:
        board.run_until(min(end, board.cycles + step))
        value = struct.unpack("<I", board.uc.mem_read(addr, 4))[0]
        if value:
            return board, value
    return board, struct.unpack("<I", board.uc.mem_read(addr, 4))[0]
