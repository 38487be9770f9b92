"""Small C programs on ST's HAL for the emulated STM32F446, built in the test from the HAL
sources the repository vendors (firmware/third_party), the way STM32CubeIDE builds a project:
the startup file, SystemInit, the HAL modules, the HAL configuration of firmware/ports/hal_freertos
and one C file of the test's own.

`hal_elf(tmp_path, source)` compiles `source` (a whole main.c: it includes "stm32f4xx_hal.h") and
links it with the HAL objects, which are compiled once per source tree into
build/test-hal/<hash>/ (git-ignored) and shared by every test and benchmark. `HalRun(elf)` runs
it on an emulated board: its console text and the firmware's globals.

In tools/ because a benchmark (tools/bench_f446_periph.py) builds these programs too, and tools
do not import the tests; the tests put tools/ on their path, as for tools/f446_cycle_kernels.py.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path


REPO = Path(__file__).resolve().parents[1]
FW = REPO / "firmware"
TP = FW / "third_party"
HAL_DIR = TP / "stm32f4xx-hal-driver"
DEV_DIR = TP / "cmsis-device-f4"
CONF_DIR = FW / "ports" / "hal_freertos"
HAL_MODULES = ("", "_cortex", "_rcc", "_rcc_ex", "_gpio", "_dma", "_dma_ex", "_pwr", "_tim", "_tim_ex", "_adc",
               "_adc_ex", "_dac", "_dac_ex", "_uart")
ARCH = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]
CFLAGS = ARCH + ["-std=gnu11", "-O2", "-g", "-ffunction-sections", "-fdata-sections", "-DSTM32F446xx",
                 "-DUSE_HAL_DRIVER", f"-I{CONF_DIR}", f"-I{HAL_DIR / 'Inc'}", f"-I{DEV_DIR / 'Include'}",
                 f"-I{TP / 'CMSIS_5' / 'CMSIS' / 'Core' / 'Include'}"]

# What every test program shares: the HAL's tick from SysTick, an Error_Handler that says so on
# the console's pin-less flag (a global the test reads), the console on USART2 at 115200.
PRELUDE = r"""
#include "stm32f4xx_hal.h"
#include <string.h>
volatile int error_seen;
void Error_Handler(void) { error_seen = 1; __disable_irq(); for (;;) { } }
void SysTick_Handler(void) { HAL_IncTick(); }
UART_HandleTypeDef huart2;
static void console_init(void)
{
    GPIO_InitTypeDef g = {0};
    __HAL_RCC_GPIOA_CLK_ENABLE();
    __HAL_RCC_USART2_CLK_ENABLE();
    g.Pin = GPIO_PIN_2 | GPIO_PIN_3; g.Mode = GPIO_MODE_AF_PP; g.Pull = GPIO_PULLUP;
    g.Speed = GPIO_SPEED_FREQ_VERY_HIGH; g.Alternate = GPIO_AF7_USART2;
    HAL_GPIO_Init(GPIOA, &g);
    huart2.Instance = USART2; huart2.Init.BaudRate = 115200; huart2.Init.WordLength = UART_WORDLENGTH_8B;
    huart2.Init.StopBits = UART_STOPBITS_1; huart2.Init.Parity = UART_PARITY_NONE; huart2.Init.Mode = UART_MODE_TX_RX;
    huart2.Init.HwFlowCtl = UART_HWCONTROL_NONE; huart2.Init.OverSampling = UART_OVERSAMPLING_16;
    if (HAL_UART_Init(&huart2) != HAL_OK) Error_Handler();
}
static void say(const char *s) { HAL_UART_Transmit(&huart2, (uint8_t *)s, strlen(s), 100); }
"""


def _tree_hash() -> str:
    h = hashlib.sha256()
    for p in [*(HAL_DIR / "Src" / f"stm32f4xx_hal{m}.c" for m in HAL_MODULES), CONF_DIR / "stm32f4xx_hal_conf.h",
              DEV_DIR / "Source" / "Templates" / "system_stm32f4xx.c",
              DEV_DIR / "Source" / "Templates" / "gcc" / "startup_stm32f446xx.s"]:
        h.update(p.name.encode())
        h.update(p.read_bytes())
    h.update(" ".join(CFLAGS).encode())
    return h.hexdigest()[:16]


def hal_objects() -> list[Path]:
    """The HAL, SystemInit and startup objects, compiled once per source tree (in parallel)."""
    out = REPO / "build" / "test-hal" / _tree_hash()
    sources = [HAL_DIR / "Src" / f"stm32f4xx_hal{m}.c" for m in HAL_MODULES] + \
        [DEV_DIR / "Source" / "Templates" / "system_stm32f4xx.c"]
    startup = DEV_DIR / "Source" / "Templates" / "gcc" / "startup_stm32f446xx.s"
    objs = [out / (s.stem + ".o") for s in sources] + [out / "startup_stm32f446xx.o"]
    if all(o.exists() for o in objs):
        return objs
    out.mkdir(parents=True, exist_ok=True)

    def compile_one(pair: tuple[Path, Path]) -> None:
        src, obj = pair
        tmp = obj.with_suffix(f".{os.getpid()}.tmp")
        flags = ARCH if src.suffix == ".s" else CFLAGS + ["-w"]
        subprocess.run(["arm-none-eabi-gcc", *flags, "-c", "-o", str(tmp), str(src)], check=True,
                       capture_output=True, text=True)
        tmp.replace(obj)

    with ThreadPoolExecutor(max_workers=2) as pool:
        list(pool.map(compile_one, zip([*sources, startup], objs)))
    return objs


def hal_elf(tmp_path: Path, source: str, name: str = "prog") -> Path:
    """Compile the test's main.c (PRELUDE first) and link it with the HAL: the ELF's path."""
    src = tmp_path / f"{name}.c"
    src.write_text(PRELUDE + source)
    elf = tmp_path / f"{name}.elf"
    result = subprocess.run(["arm-none-eabi-gcc", *CFLAGS, "-Wall", "--specs=nano.specs", "--specs=nosys.specs",
                             "-Wl,--gc-sections", f"-Wl,-T,{CONF_DIR / 'STM32F446RETx_FLASH.ld'}", "-o", str(elf),
                             str(src), *map(str, hal_objects()), "-lm"], capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError(f"the test program did not build:\n{result.stderr}")
    return elf


class HalRun:
    """A HAL program on an emulated board: the board, its console and the firmware's globals."""

    def __init__(self, elf: Path, **board_args: object) -> None:
        from elftools.elf.elffile import ELFFile

        from hilbench.devices.f446.board import Board
        from hilbench.devices.f446.elf import load_elf
        from hilbench.devices.f446.rules import RuleChecker

        self.board = Board(load_elf(elf), rules=RuleChecker(), **board_args)   # type: ignore[arg-type]
        self.console = bytearray()
        self.board.on_console = self.console.append
        with open(elf, "rb") as f:
            symtab = ELFFile(f).get_section_by_name(".symtab")
            self.globals = {s.name: s["st_value"] for s in symtab.iter_symbols() if s["st_info"]["type"] == "STT_OBJECT"}

    def run(self, seconds: float) -> "HalRun":
        """Advance `seconds` of virtual time in 1 ms steps (HCLK may change on the way)."""
        board = self.board
        target_s = board.cycles / board.hclk_hz + seconds
        while board.cycles / board.hclk_hz < target_s:
            board.run_until(board.cycles + max(1, board.hclk_hz // 1000))
        return self

    def seconds(self) -> float:
        return self.board.cycles / self.board.hclk_hz

    def text(self) -> str:
        return self.console.decode(errors="replace")

    def words(self, name: str, count: int = 1, size: int = 4) -> list[int]:
        data = bytes(self.board.uc.mem_read(self.globals[name], size * count))
        return [int.from_bytes(data[i:i + size], "little") for i in range(0, len(data), size)]

    def word(self, name: str) -> int:
        return self.words(name)[0]
