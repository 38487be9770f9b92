"""The C and Python sides of the wire agree (issue 11 item 5): every message type, flag, error bit,
capability, length and rate of the serial shim protocol (protocol/shim.py, protocol/frame.py vs
firmware/shim/src/shim_proto.h) and of its QEMU subset (mcu/qemu_firmware.py vs
firmware/ports/qemu/main.c). shim_proto.h is compiled into a probe that prints its values (enums
and expressions included); main.c's own #defines are read from the source."""

from __future__ import annotations

import ast
import operator
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from hilbench.mcu import qemu_firmware as qf
from hilbench.protocol import frame, shim
from hilbench.scenario.verdict import INSTRUCTION_RATE_HZ

REPO = Path(__file__).resolve().parents[1]
SHIM_PROTO_H = REPO / "firmware" / "shim" / "src" / "shim_proto.h"
QEMU_MAIN_C = REPO / "firmware" / "ports" / "qemu" / "main.c"

# Python value -> the C constant that must equal it.
SHIM_PAIRS = {
    "SHIM_PROTO_MAJOR": shim.PROTOCOL_MAJOR, "SHIM_PROTO_MINOR": shim.PROTOCOL_MINOR,
    "SHIM_MAX_PAYLOAD": frame.MAX_PAYLOAD, "SHIM_MAX_ENCODED": frame.MAX_ENCODED,
    "SHIM_HELLO": shim.HELLO, "SHIM_TICK": shim.TICK, "SHIM_CONSOLE": shim.CONSOLE, "SHIM_SAFE": shim.SAFE,
    "SHIM_REPLY": shim.REPLY, "SHIM_ERROR": shim.ERROR,
    "SHIM_CAP_CONSOLE": shim.CAP_CONSOLE, "SHIM_CAP_TRIGGER_DRIVE": shim.CAP_TRIGGER_DRIVE,
    "SHIM_CAP_TELEMETRY": shim.CAP_TELEMETRY,
    "SHIM_DRIVE_PA12_LOW": shim.DRIVE_PA12_LOW,
    "SHIM_PA12_HIGH": shim.PA12_HIGH, "SHIM_PA12_DRIVEN": shim.PA12_DRIVEN, "SHIM_HAS_TELEMETRY": shim.HAS_TELEMETRY,
    "SHIM_ERR_ENCODER_RATE": shim.ERR_ENCODER_RATE, "SHIM_ERR_RX_CORRUPT": shim.ERR_RX_CORRUPT,
    "SHIM_ERR_RX_OVERFLOW": shim.ERR_RX_OVERFLOW, "SHIM_ERR_WATCHDOG": shim.ERR_WATCHDOG,
    "SHIM_ERR_ADC_STALE": shim.ERR_ADC_STALE, "SHIM_ERR_SEQ_GAP": shim.ERR_SEQ_GAP,
    "SHIM_E_UNKNOWN_TYPE": shim.E_UNKNOWN_TYPE, "SHIM_E_BAD_LENGTH": shim.E_BAD_LENGTH,
    "SHIM_E_NO_HELLO": shim.E_NO_HELLO, "SHIM_E_VERSION": shim.E_VERSION,
    "SHIM_HEAD_LEN": shim._HEAD.size,
    "SHIM_HELLO_LEN": shim._HEAD.size + shim._HELLO.size,
    "SHIM_TICK_LEN": shim._HEAD.size + shim._TICK.size,
    "SHIM_TICK_REPLY_LEN": shim._HEAD.size + shim._TICK_REPLY.size,
}
QEMU_PAIRS = {
    "QEMU_RUN_TASK": qf.RUN_TASK, "QEMU_BOARD_PA12_LOW": qf.BOARD_PA12_LOW, "QEMU_TASK_TIMER_ON": qf.TASK_TIMER_ON,
    "QEMU_CAP_LOCKSTEP": qf.CAP_LOCKSTEP, "QEMU_E_FAULT": qf.E_FAULT,
    "QEMU_TELEMETRY_LEN": shim._TELEMETRY.size,
    "QEMU_INSTRUCTIONS_PER_SECOND": INSTRUCTION_RATE_HZ,
}

_OPS = {ast.LShift: operator.lshift, ast.RShift: operator.rshift, ast.Add: operator.add, ast.Sub: operator.sub,
        ast.Mult: operator.mul, ast.FloorDiv: operator.floordiv, ast.BitOr: operator.or_}


def c_integer(expr: str, known: dict[str, int]) -> int:
    """A #define's integer expression (literals with u suffixes, << + - * /, names defined earlier)."""
    text = re.sub(r"\b(0x[0-9A-Fa-f]+|\d+)[uUlL]+\b", r"\1", expr.split("/*")[0].strip()).replace("/", "//")

    def value(node: ast.AST) -> int:
        if isinstance(node, ast.Constant) and isinstance(node.value, int):
            return node.value
        if isinstance(node, ast.Name) and node.id in known:
            return known[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](value(node.left), value(node.right))
        raise ValueError(f"not a constant integer expression: {expr!r}")

    return value(ast.parse(text, mode="eval").body)


def defines_of(path: Path) -> dict[str, int]:
    found: dict[str, int] = {}
    for name, expr in re.findall(r"^#define\s+(\w+)\s+(.+)$", path.read_text(), flags=re.M):
        try:
            found[name] = c_integer(expr, found)
        except (ValueError, SyntaxError):
            pass   # a macro with arguments or a non-integer: not a protocol constant
    return found


def test_qemu_port_constants_match_the_bench():
    defines = defines_of(QEMU_MAIN_C)
    for name, python_value in QEMU_PAIRS.items():
        assert name in defines, f"{QEMU_MAIN_C.name} defines no {name}"
        assert defines[name] == python_value, f"{name}: C {defines[name]}, Python {python_value}"


def test_there_is_one_instruction_rate():
    assert not hasattr(qf, "INSTRUCTION_RATE_HZ") or qf.INSTRUCTION_RATE_HZ is INSTRUCTION_RATE_HZ


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc to read shim_proto.h's enums")
def test_shim_header_constants_match_the_python_protocol(tmp_path):
    probe = tmp_path / "probe.c"
    probe.write_text('#include <stdio.h>\n#include "shim_proto.h"\nint main(void) {\n'
                     + "".join(f'    printf("{name} %lld\\n", (long long)({name}));\n' for name in SHIM_PAIRS)
                     + "    return 0;\n}\n")
    exe = tmp_path / "probe"
    subprocess.run(["gcc", "-std=c11", "-I", str(SHIM_PROTO_H.parent), str(probe), "-o", str(exe)], check=True,
                   capture_output=True, text=True)
    printed = dict(line.split() for line in subprocess.run([str(exe)], check=True, capture_output=True,
                                                            text=True).stdout.splitlines())
    for name, python_value in SHIM_PAIRS.items():
        assert int(printed[name]) == python_value, f"{name}: C {printed[name]}, Python {python_value}"


def test_a_changed_constant_would_be_caught(tmp_path):
    """The reader sees through the header's expressions: a flag moved by one bit is a different value."""
    source = tmp_path / "main.c"
    source.write_text(QEMU_MAIN_C.read_text().replace("#define QEMU_RUN_TASK (1u << 1)", "#define QEMU_RUN_TASK (1u << 2)"))
    assert defines_of(source)["QEMU_RUN_TASK"] != qf.RUN_TASK
