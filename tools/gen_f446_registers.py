#!/usr/bin/env python3
"""Generate hilbench/devices/f446/register_table.py: every register of the STM32F446 by address.

The source is published and vendored with its licence: ST's CMSIS device header
`firmware/third_party/cmsis-device-f4/Include/stm32f446xx.h` (Apache-2.0) for the peripherals and
ARM's `firmware/third_party/CMSIS_5/CMSIS/Core/Include/core_cm4.h` (Apache-2.0) for the core's
system control space (SCB, MPU, NVIC, SysTick, DWT, FPU, CoreDebug, ITM, TPI). Each peripheral
instance (`#define RTC ((RTC_TypeDef *) RTC_BASE)`) is laid out by its struct, field by field, so
the table holds (address, size in bytes, instance, register) with the reference manual's names:
CMSIS arrays become numbered registers (`ISER0`..`ISER7`), 1-based where RM0390 numbers them so
(`SYSCFG_EXTICR1`..`4`), GPIO's AFR[2] is AFRL/AFRH, a DMA stream's registers are its
controller's (`DMA2_S0CR`, as RM0390 writes DMA_SxCR), and RESERVED fields are left out.

    python tools/gen_f446_registers.py           # rewrite the table
    python tools/gen_f446_registers.py --check   # exit 1 if the committed table is out of date
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEVICE_HEADER = ROOT / "firmware/third_party/cmsis-device-f4/Include/stm32f446xx.h"
CORE_HEADER = ROOT / "firmware/third_party/CMSIS_5/CMSIS/Core/Include/core_cm4.h"
OUT = ROOT / "hilbench/devices/f446/register_table.py"

TYPE_BYTES = {"uint8_t": 1, "uint16_t": 2, "uint32_t": 4, "int8_t": 1, "int16_t": 2, "int32_t": 4}
ONE_BASED_ARRAYS = {"EXTICR"}                    # RM0390 numbers these from 1
NAMED_ARRAYS = {"AFR": ("AFRL", "AFRH")}        # RM0390's names for CMSIS's array elements
# Instances CMSIS defines that are aliases or parts of another (the other's names are the ones RM0390 uses).
SKIPPED_INSTANCES = {"SCS", "FSMC_Bank1", "FSMC_Bank1E", "FSMC_Bank3", "FSMC_Bank2_3", "SCnSCB_ALIAS"}
INSTANCE_RENAMES = {"ADC123_COMMON": "ADC_COMMON", "ADC1_COMMON": "ADC_COMMON", "CEC": "HDMI_CEC", "DAC1": "DAC"}
# RM0390's names for the CAN mailboxes' and filter banks' registers (CAN_TI0R, CAN_RDT1R, CAN_F3R2).
REGISTER_RENAMES = ((r"^TxMailBox(\d+)_T(\w+)R$", r"T\2\1R"), (r"^FIFOMailBox(\d+)_R(\w+)R$", r"R\2\1R"),
                    (r"^FilterRegister(\d+)_FR(\d)$", r"F\1R\2"))


def strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def parse_structs(text: str) -> dict[str, list[tuple[str, str, int]]]:
    """typedef struct {...} NAME; -> [(type, field, count)] (unions: their first member)."""
    structs: dict[str, list[tuple[str, str, int]]] = {}
    for body, name in re.findall(r"typedef\s+struct\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
        fields: list[tuple[str, str, int]] = []
        for decl in body.split(";"):
            decl = " ".join(decl.split())
            m = re.match(r"(?:(?:__IO|__IM|__OM|__IOM|__I|__O|const|volatile)\s+)*(\w+)\s+(\w+)\s*(?:\[\s*([0-9xXa-fA-FuU]+)\s*\])?"
                         r"(?:\s*:\s*\d+)?$", decl)
            if not m:
                continue
            count = int(m.group(3).rstrip("uU"), 0) if m.group(3) else 1
            fields.append((m.group(1), m.group(2), count))
        structs[name] = fields
    return structs


def type_size(type_name: str, structs: dict[str, list[tuple[str, str, int]]]) -> int:
    if type_name in TYPE_BYTES:
        return TYPE_BYTES[type_name]
    fields = structs[type_name]
    offset = 0
    for t, _, count in fields:
        size = type_size(t, structs)
        align = min(size, 4)
        offset = (offset + align - 1) // align * align + size * count
    return (offset + 3) // 4 * 4


def layout(type_name: str, structs: dict[str, list[tuple[str, str, int]]], base: int = 0,
           prefix: str = "") -> list[tuple[int, int, str]]:
    """(offset, size, register name) of every register of a struct, nested structs flattened."""
    out: list[tuple[int, int, str]] = []
    offset = 0
    for t, field, count in structs[type_name]:
        size = type_size(t, structs)
        align = min(size, 4)
        offset = (offset + align - 1) // align * align
        for i in range(count):
            at = base + offset + i * size
            if field.upper().startswith("RESERVED"):
                continue
            if count == 1:
                name = field
            elif field in NAMED_ARRAYS and count == len(NAMED_ARRAYS[field]):
                name = NAMED_ARRAYS[field][i]
            else:
                name = f"{field}{i + 1 if field in ONE_BASED_ARRAYS else i}"
            if t in TYPE_BYTES:
                out.append((at, size, prefix + name))
            else:
                out += layout(t, structs, at, prefix + name.lstrip("s") + "_")
        offset += size * count
    return out


def parse_bases(text: str) -> dict[str, int]:
    """#define NAME_BASE expr -> its value (expressions of earlier bases, hex and UL suffixes)."""
    raw = dict(re.findall(r"#define\s+(\w+_BASE)\s+(\(?[\w\s+()xX]*\)?)\s*\n", text))
    values: dict[str, int] = {}

    def value(name: str, depth: int = 0) -> int | None:
        if name in values:
            return values[name]
        expr = raw.get(name)
        if expr is None or depth > 10:
            return None
        tokens = re.findall(r"0[xX][0-9a-fA-F]+[uUlL]*|\d+[uUlL]*|\w+|[+()]", expr)
        parts: list[str] = []
        for tok in tokens:
            if re.match(r"\d|0[xX]", tok):
                parts.append(str(int(tok.rstrip("uUlL"), 0)))
            elif tok in "+()":
                parts.append(tok)
            else:
                v = value(tok, depth + 1)
                if v is None:
                    return None
                parts.append(str(v))
        try:
            values[name] = int(eval("".join(parts), {"__builtins__": {}}))   # noqa: S307 - digits, + and ()
        except SyntaxError:
            return None
        return values[name]

    for name in raw:
        value(name)
    return values


def parse_instances(text: str, bases: dict[str, int]) -> list[tuple[str, str, int]]:
    """#define NAME ((TYPE *) NAME_BASE) -> (instance, struct type, base address)."""
    out = []
    for name, type_name, base in re.findall(r"#define\s+(\w+)\s+\(\(\s*(\w+)\s*\*\s*\)\s*(\w+)\s*\)", text):
        if base in bases and name not in SKIPPED_INSTANCES:
            out.append((name, type_name, bases[base]))
    return out


def build_table() -> list[tuple[int, int, str, str]]:
    device = strip_comments(DEVICE_HEADER.read_text(encoding="latin-1"))
    core = strip_comments(CORE_HEADER.read_text(encoding="latin-1"))
    structs = {**parse_structs(core), **parse_structs(device)}
    bases = {**parse_bases(core), **parse_bases(device)}
    instances = parse_instances(core, bases) + parse_instances(device, bases)
    rows: dict[int, tuple[int, str, str]] = {}
    for name, type_name, base in instances:
        if type_name not in structs:
            continue
        instance = INSTANCE_RENAMES.get(name, name)
        m = re.match(r"(DMA\d)_Stream(\d)$", instance)
        prefix = ""
        if m:   # RM0390: DMA_SxCR, the stream's registers in its controller's map
            instance, prefix = m.group(1), f"S{m.group(2)}"
        for offset, size, reg in layout(type_name, structs):
            for pattern, repl in REGISTER_RENAMES:
                reg = re.sub(pattern, repl, reg)
            rows.setdefault(base + offset, (size, instance, prefix + reg))
    return sorted((addr, size, inst, reg) for addr, (size, inst, reg) in rows.items())


def render(rows: list[tuple[int, int, str, str]]) -> str:
    instances = sorted({inst for _, _, inst, _ in rows})
    index = {inst: i for i, inst in enumerate(instances)}
    lines = [
        '"""f446: every register of the STM32F446 by address (GENERATED by tools/gen_f446_registers.py: do not edit).',
        "",
        "Generated from ST's CMSIS device header stm32f446xx.h and ARM's core_cm4.h (both Apache-2.0, vendored",
        "with their licences under firmware/third_party/cmsis-device-f4 and firmware/third_party/CMSIS_5);",
        "rerun the tool when they change (a test checks this file is what the tool writes).",
        "",
        "INSTANCES: the peripheral names; REGISTERS: (address, size in bytes, index into INSTANCES, register),",
        "sorted by address.",
        '"""',
        "",
        "INSTANCES: tuple[str, ...] = (",
    ]
    for i in range(0, len(instances), 8):
        lines.append("    " + " ".join(f'"{n}",' for n in instances[i:i + 8]))
    lines += [")", "", "REGISTERS: tuple[tuple[int, int, int, str], ...] = ("]
    for addr, size, inst, reg in rows:
        lines.append(f'    ({addr:#010x}, {size}, {index[inst]}, "{reg}"),')
    lines += [")", ""]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if the committed table differs from the headers")
    args = ap.parse_args()
    text = render(build_table())
    if args.check:
        if OUT.read_text() != text:
            print(f"{OUT.relative_to(ROOT)} is out of date: run python tools/gen_f446_registers.py", file=sys.stderr)
            return 1
        return 0
    OUT.write_text(text)
    print(f"wrote {OUT.relative_to(ROOT)} ({text.count(chr(10))} lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
