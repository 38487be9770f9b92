"""f446: load and check an STM32F446 ELF (pyelftools): what a flash programmer would write.

Refused as bad input (exit 2, before anything runs): not a 32-bit little-endian ARM ELF, a
loadable segment outside the F446's flash (0x0800_0000, 512 KB) and SRAM (0x2000_0000, 128 KB),
or no vector table at the start of flash (initial MSP in SRAM, reset vector a Thumb address
in flash). A segment whose contents load into SRAM (a linker script that puts a section in RAM
without a flash copy, as ST's CORTEXM_MPU example does) is what a debugger's `load` writes there:
the board starts with those bytes in SRAM.
"""

from __future__ import annotations

import bisect
import hashlib
import struct
from dataclasses import dataclass, field
from pathlib import Path

from hilbench.core.errors import ConfigError
from hilbench.core.inputs import MAX_ELF_BYTES, read_input
from hilbench.core.firmware_id import FirmwareImageId

from hilbench.devices.f446.platform import FLASH_BASE, FLASH_SIZE, SRAM_BASE, SRAM_SIZE


@dataclass(frozen=True)
class FirmwareImage:
    path: Path
    sha256: str                               # of the ELF file, as given
    flash: bytes                              # the flash contents from 0x0800_0000 (0xFF where nothing loads)
    initial_sp: int
    reset_vector: int
    symbols: dict[int, str] = field(default_factory=dict)   # function address -> name
    heap_end_var: int | None = None   # address of _sbrk's heap end pointer (newlib's heap_end, CubeIDE's __sbrk_heap_end)
    bss_end: int | None = None                # end of .bss (the MSP must not grow into it)
    image_sha256: str = ""                    # of what is flashed: see `image_digest`
    sram_segments: tuple[tuple[int, bytes], ...] = ()   # (address, bytes) loaded straight into SRAM

    @property
    def identity(self) -> FirmwareImageId:
        """The file and the loadable image's digests (what a run's verdict names)."""
        return FirmwareImageId(self.path, self.sha256, self.image_sha256)

    def function_at(self, pc: int) -> str:
        addrs = sorted(self.symbols)
        i = bisect.bisect_right(addrs, pc & ~1) - 1
        return self.symbols[addrs[i]] if i >= 0 else "?"


def _in(addr: int, size: int, base: int, length: int) -> bool:
    return base <= addr and addr + size <= base + length


def image_digest(flash: bytes, loaded_end: int, sram_segments: tuple[tuple[int, bytes], ...] = ()) -> str:
    """The sha256 of the loadable image: the flash bytes the PT_LOAD segments put there, from
    0x0800_0000 to the end of the last one, 0xFF between them (erased flash), then any segment
    loaded into SRAM (address and bytes). What a flash programmer writes, so it is the same for
    two ELFs that differ only in debug info or symbols (a stripped copy, a build in another folder)."""
    digest = hashlib.sha256(flash[:loaded_end])
    for address, data in sram_segments:
        digest.update(address.to_bytes(4, "little") + data)
    return digest.hexdigest()


def load_elf(path: str | Path, option: str = "--elf") -> FirmwareImage:
    """Load and check `path`; bad input raises ConfigError naming `option` and the file."""
    from elftools.common.exceptions import ELFError
    from elftools.elf.elffile import ELFFile

    path = Path(path)
    data = read_input(path, "file (an STM32F446 ELF)", MAX_ELF_BYTES, name=f"{option} {path}")
    digest = hashlib.sha256(data).hexdigest()
    flash = bytearray(b"\xff" * FLASH_SIZE)
    symbols: dict[int, str] = {}
    heap_end_var: int | None = None
    bss_end = None
    sram_segments: list[tuple[int, bytes]] = []
    try:
        import io
        elf = ELFFile(io.BytesIO(data))
        if elf["e_machine"] != "EM_ARM" or elf.elfclass != 32 or not elf.little_endian:
            raise ConfigError(f"{option} {path}: not an STM32F446 firmware: a {elf.elfclass}-bit "
                              f"{'little' if elf.little_endian else 'big'}-endian {elf['e_machine']} ELF (expected "
                              "32-bit little-endian ARM, Cortex-M4)")
        loaded = loaded_end = 0
        for seg in elf.iter_segments():
            if seg["p_type"] != "PT_LOAD" or seg["p_memsz"] == 0:
                continue
            lma, vma, filesz, memsz = seg["p_paddr"], seg["p_vaddr"], seg["p_filesz"], seg["p_memsz"]
            if filesz and _in(lma, filesz, SRAM_BASE, SRAM_SIZE):
                sram_segments.append((lma, seg.data()))
                continue
            if filesz and not _in(lma, filesz, FLASH_BASE, FLASH_SIZE):
                raise ConfigError(f"{option} {path}: a segment loads at {lma:#010x}-{lma + filesz:#010x}, outside the "
                                  f"STM32F446's flash ({FLASH_BASE:#010x}, 512 KB) and SRAM ({SRAM_BASE:#010x}, "
                                  "128 KB): an ELF for another chip")
            if not (_in(vma, memsz, FLASH_BASE, FLASH_SIZE) or _in(vma, memsz, SRAM_BASE, SRAM_SIZE)):
                raise ConfigError(f"{option} {path}: a segment runs at {vma:#010x}-{vma + memsz:#010x}, outside the "
                                  "STM32F446's flash and 128 KB SRAM: an ELF for another chip")
            if filesz:
                flash[lma - FLASH_BASE:lma - FLASH_BASE + filesz] = seg.data()
                loaded += filesz
                loaded_end = max(loaded_end, lma - FLASH_BASE + filesz)
        if not loaded:
            raise ConfigError(f"{option} {path}: nothing to load into flash (no PT_LOAD segment with contents)")
        symtab = elf.get_section_by_name(".symtab")
        if symtab is not None:
            for s in symtab.iter_symbols():
                if s["st_info"]["type"] == "STT_FUNC" and s["st_value"]:
                    symbols[s["st_value"] & ~1] = s.name
                elif s.name in ("_ebss", "__bss_end__", "_end", "end") and bss_end is None:
                    bss_end = s["st_value"]
                elif s.name in ("heap_end.0", "heap_end", "__sbrk_heap_end") and s["st_info"]["type"] == "STT_OBJECT":
                    heap_end_var = s["st_value"]
    except ELFError as exc:
        raise ConfigError(f"{option} {path}: not an ELF file ({exc})") from exc
    initial_sp, reset = struct.unpack_from("<II", flash, 0)
    if not (SRAM_BASE < initial_sp <= SRAM_BASE + SRAM_SIZE) or not reset & 1 or \
            not (_in(reset & ~1, 2, FLASH_BASE, FLASH_SIZE) or _in(reset & ~1, 2, 0, FLASH_SIZE)):
        raise ConfigError(f"{option} {path}: no vector table at the start of flash ({FLASH_BASE:#010x}: initial MSP "
                          f"{initial_sp:#010x}, reset vector {reset:#010x}; expected an MSP in SRAM "
                          f"{SRAM_BASE:#010x}-{SRAM_BASE + SRAM_SIZE:#010x} and an odd (Thumb) address in flash)")
    return FirmwareImage(path=path.resolve(), sha256=digest, flash=bytes(flash), initial_sp=initial_sp,
                         reset_vector=reset, symbols=symbols, bss_end=bss_end,
                         image_sha256=image_digest(bytes(flash), loaded_end, tuple(sram_segments)),
                         heap_end_var=heap_end_var, sram_segments=tuple(sram_segments))
