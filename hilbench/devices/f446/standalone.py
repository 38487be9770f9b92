"""f446: the emulated STM32F446 on its own, as a board on a desk (`hilbench chip run`).

No plant and no lockstep: the firmware runs from reset for a span of virtual time, as
`qemu-system-arm -nographic` runs a board. What a person at the board would see is collected:
every USART's output (the board's console one as it comes), the level and the toggles of the
traced pins (and each change, streamed as a VCD file), the first fault, the rule-check warnings,
whether the firmware reached `main` and its Error_Handler. Inputs are the board's: the user
button pressed at given instants, pins held at a level.

Time: the board counts HCLK cycles and HCLK changes when the firmware sets its clocks, so the
runner keeps a virtual time anchored at each clock change (`seconds_at`).
"""

from __future__ import annotations

import enum
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import IO, Callable, Sequence

from hilbench.core.errors import ConfigError, FirmwareError
from hilbench.devices.f446.board import Board
from hilbench.devices.f446.clocks import ClockTree
from hilbench.devices.f446.elf import FirmwareImage, load_elf
from hilbench.devices.f446.boards import (BOARDS, DEFAULT_BOARD, DEFAULT_SECONDS, Press, parse_pin)
from hilbench.devices.f446.rules import RuleChecker, RuleViolation, UnmodelledAccess

CHUNK_S = 0.005                     # virtual time between the runner's looks (inputs, pacing, wall limit)
ERROR_HANDLERS = ("Error_Handler", "_Error_Handler", "assert_failed")


class ChipOutcome(enum.Enum):
    RAN = "ran"                          # the whole span without a fault
    FAULT = "fault"                      # the core faulted (or asked for what ends the run)
    UNMODELLED = "unmodelled"            # the firmware used what the model does not implement
    RULE = "rule"                        # --strict: a rule check ended the run
    TIMEOUT = "timeout"                  # the wall-clock limit came first
    INTERRUPTED = "interrupted"          # Ctrl-C, SIGTERM

    @property
    def exit_code(self) -> int:
        return 0 if self is ChipOutcome.RAN else 1


@dataclass
class PinTrace:
    pin: str
    label: str                           # the board's name for it ("LD2"), else the pin's
    level: int | None                    # the final level (None: its port is not in the chip model)
    toggles: int = 0
    first_change_s: float | None = None
    last_change_s: float | None = None
    note: str = ""
    mode: str = ""                       # at the end: input, output, AF<n> or analog (GPIOx_MODER, AFR)
    driver: str = ""                     # what sets its level: the MCU's output, the bench, a pull, nothing


def pin_state(gpio: object, pin: int) -> tuple[str, str]:
    """(mode, driver) of a pin: a pin in an alternate function is driven only where the model's
    peripheral drives it (a timer channel's output); otherwise its level is its pull's (said, so an
    output the model does not generate is seen)."""
    mode_bits = gpio.mode(pin)   # type: ignore[attr-defined]
    mode = ("input", "output", f"AF{gpio.af(pin)}", "analog")[mode_bits]   # type: ignore[attr-defined]
    bit = 1 << pin
    board = gpio.board   # type: ignore[attr-defined]
    if mode_bits == 2 and hasattr(board, "af_level") and \
            board.af_level(gpio.index, pin, gpio.af(pin)) is not None:   # type: ignore[attr-defined]
        return mode, "mcu"
    if mode_bits == 1:
        open_drain = gpio.value[0x04] & bit   # type: ignore[attr-defined]
        if not open_drain or not gpio.odr() & bit:   # type: ignore[attr-defined]
            return mode, "mcu"
    if gpio.bench_low & bit or gpio.bench_pull_up & bit:   # type: ignore[attr-defined]
        return mode, "bench"
    pull = gpio.value[0x0C] >> 2 * pin & 3   # type: ignore[attr-defined]
    return mode, {1: "pull-up", 2: "pull-down"}.get(pull, "floating")


@dataclass
class ChipRunResult:
    """What a standalone run of the chip did (`hilbench chip run`, `hilbench.chip_run`)."""

    elf: str
    board: str
    outcome: ChipOutcome
    seconds: float                       # asked for
    seconds_run: float                   # virtual time reached
    wall_s: float
    console_usart: str
    console: str                         # what the console USART sent (latin-1)
    usarts: dict[str, str] = field(default_factory=dict)   # every USART that sent something
    pins: dict[str, PinTrace] = field(default_factory=dict)
    message: str | None = None           # the fault, unmodelled access or rule violation, one line
    warnings: list[str] = field(default_factory=list)
    main_reached_s: float | None = None
    error_handler: str | None = None     # "Error_Handler at 0.512 s (called from main)"
    sysclk_hz: int = 0
    notes: list[str] = field(default_factory=list)         # what the bench could not do for this board

    @property
    def exit_code(self) -> int:
        return self.outcome.exit_code

    def to_json(self) -> dict[str, object]:
        data = asdict(self)
        data["outcome"] = self.outcome.value
        data["exit_code"] = self.exit_code
        return data


class _VcdWriter:
    """Value change dump (IEEE 1364 section 18) of the traced pins, streamed: 1 ns timescale."""

    def __init__(self, path: Path, pins: Sequence[tuple[str, str]], levels: dict[str, int | None]) -> None:
        self.file: IO[str] = path.open("w", encoding="ascii")
        self.ids = {pin: chr(33 + i) if i < 94 else f"p{i}" for i, (pin, _) in enumerate(pins)}
        from hilbench.core.version import __version__

        head = [f"$date {time.strftime('%Y-%m-%d %H:%M:%S')} $end", f"$version hilbench {__version__} chip run $end",
                "$timescale 1 ns $end", "$scope module stm32f446 $end"]
        for pin, label in pins:
            head.append(f"$var wire 1 {self.ids[pin]} {pin if label == pin else f'{pin}_{label}'} $end")
        head += ["$upscope $end", "$enddefinitions $end", "#0", "$dumpvars"]
        head += [f"{'x' if levels[p] is None else levels[p]}{self.ids[p]}" for p, _ in pins]
        head.append("$end")
        self.file.write("\n".join(head) + "\n")
        self._last_ns = 0

    def change(self, seconds: float, pin: str, level: int) -> None:
        ns = max(self._last_ns, round(seconds * 1e9))
        if ns != self._last_ns:
            self.file.write(f"#{ns}\n")
            self._last_ns = ns
        self.file.write(f"{level}{self.ids[pin]}\n")

    def close(self, seconds: float) -> None:
        ns = max(self._last_ns, round(seconds * 1e9))
        if ns != self._last_ns:
            self.file.write(f"#{ns}\n")
        self.file.close()


class _StandaloneBoard(Board):
    """The board with a virtual-time clock across clock changes and a pin watcher."""

    on_pins: Callable[[int, int], None] | None = None

    def __init__(self, image: FirmwareImage, rules: RuleChecker) -> None:
        self._anchor_s = 0.0
        self._anchor_cycle = 0
        self._hclk = 16_000_000
        super().__init__(image, rules=rules)
        self._hclk = max(1, self.hclk_hz)

    def seconds_at(self, cycle: int) -> float:
        return self._anchor_s + (cycle - self._anchor_cycle) / self._hclk

    def cycle_at(self, seconds: float) -> int:
        return self._anchor_cycle + round((seconds - self._anchor_s) * self._hclk)

    def clock_changed(self, old: ClockTree, new: ClockTree) -> None:
        now = self.cycles
        self._anchor_s = self.seconds_at(now)
        self._anchor_cycle = now
        self._hclk = max(1, new.hclk_hz)
        super().clock_changed(old, new)

    def pin_changed(self, port: int, levels: int) -> None:
        super().pin_changed(port, levels)
        if self.on_pins is not None:
            self.on_pins(port, levels)


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def run_chip(elf: "str | Path | FirmwareImage", *, seconds: float = DEFAULT_SECONDS, board: str = DEFAULT_BOARD,
             console: str = "-", console_usart: str | None = None, presses: Sequence[Press] = (),
             pins: dict[str, bool] | None = None, trace_pins: Sequence[str] | None = None,
             vcd: str | Path | None = None, gdb: str | None = None, gdb_wait: bool = False,
             strict: bool = False, lenient: bool = False, wall_limit_s: float | None = None,
             echo: IO[str] | None = None, announce: Callable[[str], None] = _say) -> ChipRunResult:
    """Run `elf` on the emulated STM32F446 of `board` for `seconds` of virtual time.

    console: "-" (the console USART's output goes to `echo`, default stdout, as it comes), "pty"
    (a pseudo-terminal, paced to the wall clock so a person can type), "none", or a file path.
    Bad input raises ConfigError before anything runs; what the firmware does is in the result."""
    if board not in BOARDS:
        raise ConfigError(f"--board {board}: expected one of {', '.join(BOARDS)}")
    preset = BOARDS[board]
    if not seconds > 0:
        raise ConfigError(f"--seconds {seconds}: expected a virtual time > 0")
    if wall_limit_s is not None and not wall_limit_s > 0:
        raise ConfigError(f"--timeout {wall_limit_s}: expected a wall-clock time > 0")
    if strict and lenient:
        raise ConfigError("--strict and --lenient: choose one")
    if gdb_wait and not gdb:
        raise ConfigError("--gdb-wait: only with --gdb [HOST:]PORT")
    for p in presses:
        if p.at_s >= seconds:
            raise ConfigError(f"--press {p.pin}@{p.at_s:g}: after the run ends (--seconds {seconds:g})")
    held = dict(pins or {})
    traced = [t.strip().upper() for t in trace_pins] if trace_pins else list(preset.leds.values())
    for t in traced:
        parse_pin(t, "--trace-pins")
    labels = {pin: label for label, pin in preset.leds.items()}
    vcd_path = Path(vcd) if vcd is not None else None
    if vcd_path is not None:
        from hilbench.core.outputs import check_writable

        check_writable(vcd_path, "VCD (--vcd)")
    image = elf if isinstance(elf, FirmwareImage) else load_elf(elf, option="ELF")

    rules = RuleChecker(strict=strict, lenient=lenient)
    chip = _StandaloneBoard(image, rules)
    notes: list[str] = []
    ports = len(chip.gpio)
    for name in [*traced, *held, *(p.pin for p in presses)]:
        port, _ = parse_pin(name, "--trace-pins")
        if port >= ports and name not in preset.leds.values():
            raise ConfigError(f"{name}: GPIO{name[1]} is not in this chip model (it has GPIO"
                              f"{'/'.join(chr(65 + i) for i in range(ports))}); see docs/reference/f446-model.md")

    # -- the console and the other USARTs --
    if console_usart is not None and console_usart.upper() not in chip.usarts:
        raise ConfigError(f"--console-usart {console_usart}: not a USART of this chip model (it has "
                          f"{', '.join(chip.usarts)})")
    console_file: IO[str] | None = None
    if console not in ("-", "pty", "none"):
        try:
            console_file = open(console, "w", encoding="latin-1", newline="")
        except OSError as exc:
            raise ConfigError(f"--console {console}: cannot write it ({exc.strerror or exc})") from None
    usart_name = (console_usart or preset.console_usart).upper()
    out: dict[str, bytearray] = {name: bytearray() for name in chip.usarts}
    console_stream = echo if echo is not None else sys.stdout
    if usart_name not in chip.usarts:
        modelled = ", ".join(chip.usarts)
        note = (f"console: the {preset.title}'s console is {usart_name} ({preset.console_pins}), which this chip "
                f"model does not have (it has {modelled}): nothing the firmware sends there is shown")
        if console == "pty":
            raise ConfigError(f"--console pty: {note[9:]}; choose one with --console-usart")
        notes.append(note)
        announce(note)
        console_usart_obj = None
    else:
        console_usart_obj = chip.usarts[usart_name]
        chip.console = console_usart_obj

    pty = None
    for name, usart in chip.usarts.items():
        buf = out[name]
        if usart is console_usart_obj:
            def on_console(byte: int, buf: bytearray = buf) -> None:
                buf.append(byte)
                if pty is not None:
                    pty.sent(byte)
                elif console_file is not None:
                    console_file.write(chr(byte))
                elif console == "-":
                    console_stream.write(chr(byte))
            usart.on_tx = on_console
        else:
            usart.on_tx = buf.append

    # -- inputs: held pins, the button's released level, presses --
    def drive(name: str, high: bool | None) -> None:
        """The bench side of a pin: True pulls it high, False drives it low, None lets it go."""
        port, pin = parse_pin(name, "--pin")
        gpio = chip.gpio[port]
        bit = 1 << pin
        low = gpio.bench_low & ~bit | (bit if high is False else 0)   # type: ignore[attr-defined]
        up = gpio.bench_pull_up & ~bit | (bit if high is True else 0)   # type: ignore[attr-defined]
        gpio.set_bench(pull_up=up, low=low)   # type: ignore[attr-defined]

    button = preset.button
    if button.pin not in held and parse_pin(button.pin, "--press")[0] < ports:
        drive(button.pin, not button.pressed_high)   # released: the board's pull resistor
    for name, high in held.items():
        drive(name, high)
    schedule: list[tuple[float, str, bool | None]] = []
    for p in presses:
        pressed = button.pressed_high if p.pin == button.pin else False
        released = (not button.pressed_high) if p.pin == button.pin else held.get(p.pin)
        schedule += [(p.at_s, p.pin, pressed), (p.at_s + p.duration_s, p.pin, released)]
    schedule.sort(key=lambda e: e[0])

    # -- pins --
    def level_of(port: int, pin: int) -> int | None:
        return chip.gpio[port]._levels >> pin & 1 if port < len(chip.gpio) else None   # type: ignore[attr-defined]

    traces: dict[str, PinTrace] = {}
    for name in traced:
        port, pin = parse_pin(name, "--trace-pins")
        level = level_of(port, pin)
        traces[name] = PinTrace(name, labels.get(name, name), level,
                                note="" if level is not None else f"GPIO{name[1]} is not in this chip model")
        if level is None:
            notes.append(f"{name} ({labels.get(name, name)}): GPIO{name[1]} is not in this chip model: not traced")
    vcd_writer = _VcdWriter(vcd_path, [(n, traces[n].label) for n in traced], {n: traces[n].level for n in traced}) \
        if vcd_path is not None else None
    watched: dict[int, list[tuple[int, PinTrace]]] = {}
    for name, trace in traces.items():
        if trace.level is not None:
            port, pin = parse_pin(name, "--trace-pins")
            watched.setdefault(port, []).append((pin, trace))

    def on_pins(port: int, levels: int) -> None:
        for pin, trace in watched.get(port, ()):
            level = levels >> pin & 1
            if level != trace.level:
                t = chip.seconds_at(chip.cycles_now())
                trace.level = level
                trace.toggles += 1
                if trace.first_change_s is None:
                    trace.first_change_s = t
                trace.last_change_s = t
                if vcd_writer is not None:
                    vcd_writer.change(t, trace.pin, level)
    chip.on_pins = on_pins

    # -- main and Error_Handler --
    result_main: list[float] = []
    error_at: list[str] = []
    by_name = {name: addr for addr, name in image.symbols.items()}

    def hook_at(name: str, fn: Callable[..., None]) -> None:
        from unicorn import UC_HOOK_CODE

        if name in by_name:
            chip.uc.hook_add(UC_HOOK_CODE, fn, None, by_name[name], by_name[name])

    def on_main(*_: object) -> None:
        if not result_main:
            result_main.append(chip.seconds_at(chip.cycles_now()))

    def on_error(uc: object, address: int, size: int, user: object) -> None:
        if not error_at:
            from unicorn.arm_const import UC_ARM_REG_LR

            lr = chip.uc.reg_read(UC_ARM_REG_LR)
            error_at.append(f"{image.function_at(address)} at {chip.seconds_at(chip.cycles_now()):.6f} s "
                            f"(called from {image.function_at(lr & ~1)})")
    hook_at("main", on_main)
    for name in ERROR_HANDLERS:
        hook_at(name, on_error)

    # -- debugging --
    gdb_server = None
    try:
        if console == "pty" and console_usart_obj is not None:
            from hilbench.devices.f446.console_pty import ConsolePty

            pty = ConsolePty(chip, announce=announce)
        if gdb:
            from hilbench.devices.f446.gdb_server import GdbServer, parse_gdb_address

            gdb_server = GdbServer(chip, parse_gdb_address(gdb), wait_at_reset=gdb_wait, announce=announce)
            chip.probes.append(gdb_server)
    except BaseException:
        if pty is not None:
            pty.close()
        raise

    # -- the run --
    outcome, message = ChipOutcome.RAN, None
    started = time.monotonic()
    paced = pty is not None
    try:
        while True:
            now_s = chip.seconds_at(chip.cycles)
            while schedule and schedule[0][0] <= now_s + 1e-12:
                _, name, high = schedule.pop(0)
                drive(name, high)
            if now_s >= seconds - 1e-12:
                break
            if wall_limit_s is not None and time.monotonic() - started > wall_limit_s:
                outcome = ChipOutcome.TIMEOUT
                message = (f"the wall-clock limit of {wall_limit_s:g} s came at {now_s:.3f} s of virtual time "
                           f"(PC {chip.pc_hex()})")
                break
            if paced:
                ahead = now_s - (time.monotonic() - started)
                if ahead > 0:
                    time.sleep(min(ahead, 0.05))
                pty.pump()   # type: ignore[union-attr]
            stop_s = min(seconds, now_s + CHUNK_S, schedule[0][0] if schedule else seconds)
            chip.run_until(max(chip.cycles + 1, chip.cycle_at(stop_s)))
            if console == "-" and console_file is None and pty is None:
                console_stream.flush()
    except UnmodelledAccess as exc:
        outcome, message = ChipOutcome.UNMODELLED, str(exc)
    except RuleViolation as exc:
        outcome, message = ChipOutcome.RULE, str(exc)
    except FirmwareError as exc:
        outcome, message = ChipOutcome.FAULT, str(exc)
    except KeyboardInterrupt:
        outcome, message = ChipOutcome.INTERRUPTED, f"interrupted at {chip.seconds_at(chip.cycles):.3f} s of virtual time"
    finally:
        for usart in chip.usarts.values():
            try:
                usart.drain_tx()
            except FirmwareError:
                pass
        end_s = min(seconds, chip.seconds_at(chip.cycles))
        if vcd_writer is not None:
            vcd_writer.close(end_s)
        if console_file is not None:
            console_file.close()
        if pty is not None:
            pty.close()
        if gdb_server is not None:
            gdb_server.close()
        if console == "-":
            console_stream.flush()
    for name, trace in traces.items():
        port, pin = parse_pin(name, "--trace-pins")
        if port < len(chip.gpio):
            trace.mode, trace.driver = pin_state(chip.gpio[port], pin)
    return ChipRunResult(
        elf=str(image.path), board=board, outcome=outcome, seconds=seconds, seconds_run=end_s,
        wall_s=time.monotonic() - started, console_usart=usart_name,
        console=out[usart_name].decode("latin-1") if usart_name in out else "",
        usarts={name: bytes(buf).decode("latin-1") for name, buf in out.items() if buf},
        pins=traces, message=message, warnings=rules.report_lines(limit=50),
        main_reached_s=result_main[0] if result_main else None,
        error_handler=error_at[0] if error_at else None, sysclk_hz=chip.rcc.tree.sysclk_hz, notes=notes)
