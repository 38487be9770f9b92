"""Small HAL programs in the shape of ST's STM32CubeF4 examples (tests/support/chip_programs/*.c),
built with arm-none-eabi-gcc from the HAL, CMSIS device files and startup code the repo vendors
under firmware/third_party: what `tools/st_examples.py` runs from ST's own sources, for CI, which
has no copy of STM32CubeF4.

`build_program(out_dir, "blink")` -> the ELF of chip_programs/blink.c with common.c. The HAL
objects are compiled once per `out_dir`.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PROGRAMS = Path(__file__).resolve().parent / "chip_programs"
TP = ROOT / "firmware/third_party"
HAL = TP / "stm32f4xx-hal-driver"
DEVICE = TP / "cmsis-device-f4"
CONF_DIR = ROOT / "firmware/ports/hal_freertos"        # stm32f4xx_hal_conf.h
LINKER_SCRIPT = CONF_DIR / "STM32F446RETx_FLASH.ld"
HAL_MODULES = ("", "_cortex", "_rcc", "_rcc_ex", "_gpio", "_dma", "_pwr", "_uart")
ARCH = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]
CFLAGS = ["-std=gnu11", *ARCH, "-O2", "-g", "-ffunction-sections", "-fdata-sections", "-DSTM32F446xx",
          "-DUSE_HAL_DRIVER", f"-I{PROGRAMS}", f"-I{CONF_DIR}", f"-I{HAL / 'Inc'}", f"-I{DEVICE / 'Include'}",
          f"-I{TP / 'CMSIS_5/CMSIS/Core/Include'}"]

needs_arm_gcc = pytest.mark.skipif(shutil.which("arm-none-eabi-gcc") is None, reason="arm-none-eabi-gcc missing")


def _compile(source: Path, obj: Path) -> Path:
    if not obj.exists():
        obj.parent.mkdir(parents=True, exist_ok=True)
        subprocess.run(["arm-none-eabi-gcc", *CFLAGS, "-w", "-c", "-o", str(obj), str(source)], check=True,
                       capture_output=True, text=True)
    return obj


def build_program(out_dir: Path, name: str) -> Path:
    """chip_programs/NAME.c linked with common.c, ST's HAL, system_stm32f4xx.c and the startup file."""
    objs = out_dir / "obj"
    vendor = [_compile(HAL / f"Src/stm32f4xx_hal{m}.c", objs / f"hal{m}.o") for m in HAL_MODULES]
    vendor.append(_compile(DEVICE / "Source/Templates/system_stm32f4xx.c", objs / "system.o"))
    vendor.append(_compile(DEVICE / "Source/Templates/gcc/startup_stm32f446xx.s", objs / "startup.o"))
    own = [_compile(PROGRAMS / "common.c", objs / "common.o"), _compile(PROGRAMS / f"{name}.c", objs / f"{name}.o")]
    elf = out_dir / f"{name}.elf"
    subprocess.run(["arm-none-eabi-gcc", *ARCH, "--specs=nano.specs", "--specs=nosys.specs", "-Wl,--gc-sections",
                    f"-Wl,-T,{LINKER_SCRIPT}", "-o", str(elf), *map(str, own + vendor)], check=True,
                   capture_output=True, text=True)
    return elf
