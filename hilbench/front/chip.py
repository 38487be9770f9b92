"""`hilbench chip run ELF`: the emulated STM32F446 on its own, as a board on a desk.

The front end of hilbench/devices/f446/standalone.py: the arguments, the report and the exit
code (0 the run reached --seconds without a fault, 1 a fault, an unmodelled peripheral, a rule
check under --strict, the --timeout or an interrupt; 2 bad input, before anything runs). The
console goes to stdout as the firmware sends it (as `qemu-system-arm -nographic`); the report
(traced pins, faults, warnings) to stderr, so `hilbench chip run fw.elf > console.txt` keeps only
what the firmware printed. `hilbench.chip_run(...)` is the same run from Python.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import IO, TYPE_CHECKING, Sequence

from hilbench.core.errors import ConfigError, OutputError

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.devices.f446.standalone import ChipRunResult

EXIT_USAGE = 2

CHIP_EXAMPLES = """examples:
  hilbench chip run blink.elf                               3 s on a NUCLEO-F446RE: console, LD2's toggles
  hilbench chip run blink.elf --seconds 10 --vcd pins.vcd   every change of the traced pins (GTKWave, PulseView)
  hilbench chip run button.elf --press PC13@1.0 --press PC13@2.0:0.5
  hilbench chip run app.elf --board nucleo-f446ze --trace-pins PB0,PB7,PB14,PA8
  hilbench chip run app.elf --pin PA0=1 --json run.json     PA0 held high; the run as JSON
  hilbench chip run app.elf --console pty --seconds 600     the console on a pseudo-terminal (picocom)
  hilbench chip run app.elf --gdb 3333 --gdb-wait           arm-none-eabi-gdb: target extended-remote :3333

exit codes:
  0  the firmware ran --seconds of virtual time without a fault
  1  a fault, an unmodelled peripheral or register, a rule check (--strict), --timeout or Ctrl-C ended it
  2  bad input, found before anything runs (the ELF, an option)
"""


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    from hilbench.devices.f446.boards import BOARDS, DEFAULT_BOARD, DEFAULT_PRESS_S, DEFAULT_SECONDS

    chip = sub.add_parser("chip", help="the emulated STM32F446 on its own: run an ELF as a board on a desk")
    chip_sub = chip.add_subparsers(dest="chip_command", required=True)
    boards = ", ".join(f"{name} ({b.title}: {', '.join(f'{k} {v}' for k, v in b.leds.items())}, button "
                       f"{b.button.pin} pressed {'high' if b.button.pressed_high else 'low'}, console "
                       f"{b.console_usart} {b.console_pins})" for name, b in BOARDS.items())
    run = chip_sub.add_parser(
        "run", help="run an STM32F446 ELF for a span of virtual time: console, pins, faults",
        description="Run an STM32F446 ELF on the emulated chip from reset, with no plant, for --seconds of "
        "virtual time. The console USART's output goes to stdout as it is sent; then the report on stderr: each "
        "traced pin's final level and toggle count, whether main and Error_Handler were reached, the fault or "
        "unmodelled access that ended the run, and the rule-check warnings (docs/how-to/chip.md).",
        epilog=CHIP_EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    run.add_argument("elf", metavar="ELF", help="the firmware (an STM32F446 ELF: STM32CubeIDE's Debug/*.elf)")
    run.add_argument("--seconds", type=float, default=DEFAULT_SECONDS, metavar="S",
                     help=f"virtual time to run [s] (default {DEFAULT_SECONDS:g})")
    run.add_argument("--board", choices=sorted(BOARDS), default=DEFAULT_BOARD,
                     help=f"the board around the chip (default {DEFAULT_BOARD}): {boards}")
    run.add_argument("--console", default="-", metavar="-|pty|none|FILE",
                     help="where the console USART's output goes: - stdout (default), pty a pseudo-terminal "
                     "(its path is printed; the run is then paced to the wall clock so a person can type), none, "
                     "or a file")
    run.add_argument("--console-usart", metavar="USARTn",
                     help="the console USART (default: the board's ST-LINK one: USART2 on the NUCLEO-F446RE)")
    run.add_argument("--press", action="append", default=[], metavar="PIN@T[:D]",
                     help=f"press a button at T s of virtual time for D s (default {DEFAULT_PRESS_S:g}), e.g. "
                     "PC13@1.0: the board's user button goes to its pressed level (low on the NUCLEO-64, high on "
                     "the NUCLEO-144), any other pin is driven low (repeatable)")
    run.add_argument("--pin", action="append", default=[], metavar="NAME=LEVEL",
                     help="hold a pin at a level from reset on, e.g. PA0=1 (LEVEL 0, 1, low, high; repeatable)")
    run.add_argument("--trace-pins", metavar="PA5,PB0,...",
                     help="the pins to report and dump (default: the board's LEDs)")
    run.add_argument("--vcd", metavar="FILE", help="write every change of the traced pins as a VCD file (1 ns timescale)")
    run.add_argument("--json", metavar="FILE", help="write the run's result as JSON (- for stdout with --console "
                     "other than -)")
    run.add_argument("--gdb", metavar="[HOST:]PORT", help="serve the GDB remote protocol on HOST:PORT (default host "
                     "127.0.0.1; port 0 picks a free one, printed)")
    run.add_argument("--gdb-wait", action="store_true", help="with --gdb: hold the core at reset until a debugger "
                     "attaches and continues")
    run.add_argument("--strict", action="store_true", help="a rule-check warning ends the run (exit 1)")
    run.add_argument("--lenient", action="store_true", help="an unmodelled register reads as 0 and ignores writes, "
                     "each listed as a warning, instead of ending the run")
    run.add_argument("--timeout", type=float, metavar="S", help="wall-clock limit [s]: the run ends there (exit 1)")


def _result_lines(result: "ChipRunResult") -> list[str]:
    from hilbench.devices.f446.boards import BOARDS
    from hilbench.devices.f446.standalone import ChipOutcome

    title = BOARDS[result.board].title
    lines = [f"chip: {title}, {result.seconds_run:.3f} of {result.seconds:g} s of virtual time in "
             f"{result.wall_s:.2f} s, SYSCLK {result.sysclk_hz / 1e6:g} MHz: {result.outcome.value}"]
    if result.message:
        lines.append(f"  {result.message}")
    lines.append("  main: " + (f"reached at {result.main_reached_s:.6f} s" if result.main_reached_s is not None
                               else "not reached"))
    if result.error_handler:
        lines.append(f"  error handler: {result.error_handler}")
    for trace in result.pins.values():
        name = trace.pin if trace.label == trace.pin else f"{trace.pin} ({trace.label})"
        if trace.level is None:
            lines.append(f"  pin {name}: {trace.note}")
            continue
        span = (f", first {trace.first_change_s:.6f} s, last {trace.last_change_s:.6f} s"
                if trace.first_change_s is not None else "")
        how = f"{trace.mode}, driven by the MCU" if trace.driver == "mcu" else (
            f"{trace.mode}, {'held by the bench (the board, --pin, --press)' if trace.driver == 'bench' else trace.driver}: the chip does "
            "not drive it")
        lines.append(f"  pin {name}: level {trace.level} ({how}), {trace.toggles} toggles{span}")
    for name, text in result.usarts.items():
        if name != result.console_usart:
            lines.append(f"  {name} (not the console) sent {len(text)} bytes: {text[:60]!r}")
    for note in result.notes:
        if not note.startswith("console:"):
            lines.append(f"  note: {note}")
    if result.warnings:
        lines.append(f"  warnings ({len(result.warnings)}):")
        lines += [f"    {w}" for w in result.warnings]
    if result.outcome is ChipOutcome.RAN:
        lines.append("  ran without a fault")
    return lines


def cmd_chip(args: argparse.Namespace) -> int:
    from hilbench.devices.f446.boards import parse_level, parse_press
    from hilbench.devices.f446.standalone import run_chip
    from hilbench.devices.f446.target import require_unicorn

    require_unicorn()
    if args.json == "-" and args.console == "-":
        raise ConfigError("--json -: stdout carries the console; write the JSON to a file or use --console FILE")
    json_path: Path | None = None
    if args.json and args.json != "-":
        from hilbench.core.outputs import check_writable

        json_path = check_writable(args.json, "JSON result (--json)")
    presses = [parse_press(p) for p in args.press]
    held = dict(parse_level(p) for p in args.pin)
    trace = [t for t in args.trace_pins.split(",") if t.strip()] if args.trace_pins is not None else None
    result = run_chip(args.elf, seconds=args.seconds, board=args.board, console=args.console,
                      console_usart=args.console_usart, presses=presses, pins=held, trace_pins=trace, vcd=args.vcd,
                      gdb=args.gdb, gdb_wait=args.gdb_wait, strict=args.strict, lenient=args.lenient,
                      wall_limit_s=args.timeout)
    report: IO[str] = sys.stderr
    if result.console and not result.console.endswith("\n") and args.console == "-":
        print(flush=True)
    print("\n".join(_result_lines(result)), file=report, flush=True)
    if args.json:
        text = json.dumps(result.to_json(), indent=2)
        if args.json == "-":
            print(text)
        else:
            try:
                json_path.write_text(text + "\n")   # type: ignore[union-attr]
            except OSError as exc:
                raise OutputError(f"{args.json}: cannot write the JSON result ({exc.strerror or exc})") from None
    return result.exit_code


def chip_run(elf: "str | Path", *, seconds: float = 3.0, board: str = "nucleo-f446re", console: str = "none",
             console_usart: str | None = None, presses: Sequence[str] = (), pins: Sequence[str] = (),
             trace_pins: Sequence[str] | None = None, vcd: "str | Path | None" = None, gdb: str | None = None,
             gdb_wait: bool = False, strict: bool = False, lenient: bool = False,
             timeout_s: float | None = None) -> "ChipRunResult":
    """`hilbench chip run` from Python: run `elf` on the emulated STM32F446 and return what it did.

    presses: "PC13@1.0" or "PC13@1.0:0.2"; pins: "PA0=1"; console: "none" (default: the output
    is in the result's `console`), "-", "pty" or a file path. Raises ConfigError on bad input."""
    from hilbench.devices.f446.boards import parse_level, parse_press
    from hilbench.devices.f446.standalone import run_chip

    return run_chip(elf, seconds=seconds, board=board, console=console, console_usart=console_usart,
                    presses=[parse_press(p) for p in presses], pins=dict(parse_level(p) for p in pins),
                    trace_pins=trace_pins, vcd=vcd, gdb=gdb, gdb_wait=gdb_wait, strict=strict, lenient=lenient,
                    wall_limit_s=timeout_s)
