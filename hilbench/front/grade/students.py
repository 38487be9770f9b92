"""Grade layer: the students' ELFs (a folder of them, or the files named) and what each ELF is.

A student is named by the ELF's path under the folder without `.elf` (`alice.elf` -> alice,
`bob/firmware.elf` -> bob/firmware), or by the file's stem when files are named one by one.
Each ELF's facts are read once, in this process: its sha256s (devices/f446/elf.py, the run plan's
loader) and the flash and RAM it uses of the STM32F446's, from its segments: flash is what its
PT_LOAD segments load into flash (the image a programmer writes), RAM what they occupy in SRAM
(.data, .bss, the stack and heap the linker script reserves). An ELF the loader refuses is still
a student: its rows are errors saying why.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from hilbench.core.errors import ConfigError, HilbenchError

MAX_STUDENTS = 2000
F446_FLASH_BYTES = 512 * 1024
F446_RAM_BYTES = 128 * 1024


@dataclass(frozen=True)
class Student:
    name: str
    elf: Path
    sha256: str = ""
    image_sha256: str = ""
    flash_bytes: int = 0
    ram_bytes: int = 0
    problem: str = ""   # why the loader refused the ELF ("" it loads)

    @property
    def flash_fraction(self) -> float:
        return self.flash_bytes / F446_FLASH_BYTES

    @property
    def ram_fraction(self) -> float:
        return self.ram_bytes / F446_RAM_BYTES


def find_students(paths: Sequence[str | Path]) -> list[Student]:
    """The students of `paths`: a folder (every *.elf under it) or ELF files; sorted by name. A
    path that is neither, or no ELF at all, is a ConfigError (exit 2)."""
    found: dict[str, Path] = {}
    for given in paths:
        path = Path(given)
        # Whatever is named *.elf is a student's, a FIFO or a link to a device too: the loader
        # refuses it without reading it whole (core/inputs.py), and that student's rows say why.
        if path.is_dir():
            elfs = sorted(p for p in path.rglob("*.elf") if not p.is_dir())
            if not elfs:
                raise ConfigError(f"{path}: no *.elf file in this folder")
            items = [(str(p.relative_to(path).with_suffix("")), p) for p in elfs]
        elif path.exists() or path.is_symlink():
            items = [(path.stem, path)]
        else:
            raise ConfigError(f"{path}: no such ELF file or folder")
        for name, elf in items:
            if name in found and found[name].resolve() != elf.resolve():
                raise ConfigError(f"{elf}: a second ELF for student {name!r} (also {found[name]}); give each a name "
                                  "of its own")
            found[name] = elf
    if not found:
        raise ConfigError("no ELF given: name a folder of ELFs or the files")
    if len(found) > MAX_STUDENTS:
        raise ConfigError(f"{len(found)} ELFs; a grading takes at most {MAX_STUDENTS} (split the class)")
    return [describe(name, found[name]) for name in sorted(found)]


def memory_used(path: Path) -> tuple[int, int]:
    """(flash, RAM) bytes the ELF's loadable segments take of the STM32F446's."""
    from elftools.elf.elffile import ELFFile

    from hilbench.devices.f446.platform import FLASH_BASE, FLASH_SIZE, SRAM_BASE, SRAM_SIZE

    flash = ram = 0
    with open(path, "rb") as f:
        for seg in ELFFile(f).iter_segments():
            if seg["p_type"] != "PT_LOAD":
                continue
            if seg["p_filesz"] and FLASH_BASE <= seg["p_paddr"] < FLASH_BASE + FLASH_SIZE:
                flash += seg["p_filesz"]
            if seg["p_memsz"] and SRAM_BASE <= seg["p_vaddr"] < SRAM_BASE + SRAM_SIZE:
                ram += seg["p_memsz"]
    return flash, ram


def describe(name: str, path: Path) -> Student:
    """The student's ELF loaded as a run plan would (its checks), with its memory use."""
    from hilbench.devices.f446.elf import load_elf

    elf = path.absolute()
    try:
        image = load_elf(elf)
        flash, ram = memory_used(elf)
    except HilbenchError as exc:
        return Student(name, elf, problem=str(exc))
    except Exception as exc:   # pyelftools on a malformed file: the student's problem, never the grader's
        return Student(name, elf, problem=f"--elf {elf}: unreadable ELF ({type(exc).__name__}: {exc})")
    return Student(name, elf, image.sha256, image.image_sha256, flash, ram)
