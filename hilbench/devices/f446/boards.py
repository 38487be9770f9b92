"""f446: the boards around the chip for `hilbench chip run` (their LEDs, user button and ST-LINK
console, from each board's user manual) and the parsing of the run's pin inputs. No unicorn here:
the command line builds its --help from these without loading the emulator."""

from __future__ import annotations

import re
from dataclasses import dataclass

from hilbench.core.errors import ConfigError

PIN_RE = re.compile(r"^P([A-K])(\d{1,2})$")
DEFAULT_SECONDS = 3.0
DEFAULT_PRESS_S = 0.1


def parse_pin(text: str, option: str) -> tuple[int, int]:
    """'PA5' -> (0, 5); bad input raises ConfigError naming the option."""
    m = PIN_RE.match(text.strip().upper())
    if not m or int(m.group(2)) > 15:
        raise ConfigError(f"{option} {text}: expected a pin name such as PA5 or PC13 (port A-K, pin 0-15)")
    return ord(m.group(1)) - ord("A"), int(m.group(2))


def pin_name(port: int, pin: int) -> str:
    return f"P{chr(ord('A') + port)}{pin}"


@dataclass(frozen=True)
class Button:
    pin: str
    pressed_high: bool          # NUCLEO-144: B1 pulls PC13 high when pressed; NUCLEO-64: low


@dataclass(frozen=True)
class BoardPreset:
    """What a board wires to the chip: its user LEDs, user button and ST-LINK console."""

    name: str
    title: str
    leds: dict[str, str]                    # LED name -> pin
    button: Button
    console_usart: str
    console_pins: str


BOARDS: dict[str, BoardPreset] = {b.name: b for b in (
    # UM1724 (STM32 Nucleo-64): LD2 on PA5 (high = on), B1 on PC13 (pull-up, pressed = low),
    # the ST-LINK virtual COM port on USART2 PA2/PA3.
    BoardPreset("nucleo-f446re", "NUCLEO-F446RE", {"LD2": "PA5"}, Button("PC13", pressed_high=False),
                "USART2", "PA2/PA3"),
    # UM1974 (STM32 Nucleo-144): LD1 PB0, LD2 PB7, LD3 PB14, B1 on PC13 (pull-down, pressed = high),
    # the ST-LINK virtual COM port on USART3 PD8/PD9.
    BoardPreset("nucleo-f446ze", "NUCLEO-F446ZE", {"LD1": "PB0", "LD2": "PB7", "LD3": "PB14"},
                Button("PC13", pressed_high=True), "USART3", "PD8/PD9"),
    # UM1902 (STM32446E-EVAL): LED1 PB11 and LED3 PB4 on the chip (LED2 and LED4 sit behind the MFX
    # I/O expander), the Tamper/Key button on PC13 (pressed = high), the RS-232 port on USART1 PA9/PA10.
    BoardPreset("stm32446e-eval", "STM32446E-EVAL", {"LED1": "PB11", "LED3": "PB4"},
                Button("PC13", pressed_high=True), "USART1", "PA9/PA10"),
)}
DEFAULT_BOARD = "nucleo-f446re"


@dataclass(frozen=True)
class Press:
    """The board's user button (or any pin) pressed at `at_s` for `duration_s` of virtual time."""

    pin: str
    at_s: float
    duration_s: float = DEFAULT_PRESS_S


def parse_press(text: str) -> Press:
    """'PC13@1.0' or 'PC13@1.0:0.2' (pressed at 1.0 s for 0.2 s)."""
    m = re.match(r"^(\w+)@([0-9.eE+-]+)(?::([0-9.eE+-]+))?$", text.strip())
    try:
        if not m:
            raise ValueError
        at, duration = float(m.group(2)), float(m.group(3)) if m.group(3) else DEFAULT_PRESS_S
        if at < 0 or duration <= 0:
            raise ValueError
    except ValueError:
        raise ConfigError(f"--press {text}: expected PIN@SECONDS[:DURATION], e.g. PC13@1.0 or PC13@1.0:0.2 "
                          "(times >= 0, duration > 0)") from None
    parse_pin(m.group(1), "--press")
    return Press(m.group(1).upper(), at, duration)


def parse_level(text: str) -> tuple[str, bool]:
    """'PA0=1' / 'PA0=high' -> ('PA0', True)."""
    name, _, level = text.partition("=")
    levels = {"1": True, "high": True, "0": False, "low": False}
    if level.strip().lower() not in levels:
        raise ConfigError(f"--pin {text}: expected NAME=LEVEL with LEVEL 0, 1, low or high, e.g. PA0=1")
    parse_pin(name, "--pin")
    return name.strip().upper(), levels[level.strip().lower()]
