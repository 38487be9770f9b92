"""f446: rule checks against RM0390 (reference manual) and the STM32F446 datasheet, as data.

Each rule has an id, the document it comes from and the text of the limit. A violation is a
warning event in the run: each distinct message once (a message names its PC, so the same
warning at the same PC is one warning), with a count of how often it happened, and at most
MAX_WARNINGS distinct ones (the rest are counted, so a firmware that touches every register
cannot flood the recording). With `strict` any violation ends the run as a fault. An access to
what the model does not implement (RuleId.UNMODELLED) ends the run unless `lenient`: a value
the bench made up (a read as 0, an ignored write) would make the rest of the run wrong.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Callable

from hilbench.core.errors import FirmwareError


class RuleId(Enum):
    PLL_INPUT = "pll_input"
    PLL_VCO = "pll_vco"
    PLL_DIVIDERS = "pll_dividers"
    SYSCLK_MAX = "sysclk_max"
    OVERDRIVE = "overdrive"
    HCLK_MAX = "hclk_max"
    APB1_MAX = "apb1_max"
    APB2_MAX = "apb2_max"
    FLASH_WAIT_STATES = "flash_wait_states"
    ADC_CLOCK = "adc_clock"
    ADC_TSTAB = "adc_tstab"
    CLOCK_OFF = "clock_off"
    UNMODELLED = "unmodelled"
    USAGE = "usage"
    FAULT_TO_HANDLER = "fault_to_handler"


@dataclass(frozen=True)
class Rule:
    id: RuleId
    source: str
    text: str


RULES: dict[RuleId, Rule] = {r.id: r for r in (
    Rule(RuleId.PLL_INPUT, "RM0390 6.3.2 RCC_PLLCFGR.PLLM", "PLL input (VCO input) 0.95-2.1 MHz"),
    Rule(RuleId.PLL_VCO, "RM0390 6.3.2 RCC_PLLCFGR.PLLN", "VCO output 100-432 MHz, PLLN 50-432"),
    Rule(RuleId.PLL_DIVIDERS, "RM0390 6.3.2", "PLLP in 2/4/6/8, PLLQ 2-15, PLLR 2-7 (0 and 1 are wrong configurations)"),
    Rule(RuleId.SYSCLK_MAX, "datasheet DS10693 table 17", "SYSCLK <= 180 MHz"),
    Rule(RuleId.OVERDRIVE, "RM0390 5.1.4", "HCLK over 168 MHz needs over-drive (PWR_CR ODEN, ODSWEN, ODRDY)"),
    Rule(RuleId.HCLK_MAX, "datasheet DS10693 table 17", "HCLK <= 180 MHz"),
    Rule(RuleId.APB1_MAX, "datasheet DS10693 table 17", "APB1 (PCLK1) <= 45 MHz"),
    Rule(RuleId.APB2_MAX, "datasheet DS10693 table 17", "APB2 (PCLK2) <= 90 MHz"),
    Rule(RuleId.FLASH_WAIT_STATES, "RM0390 3.4.1 table 5", "FLASH_ACR.LATENCY enough for HCLK at the voltage range"),
    Rule(RuleId.ADC_CLOCK, "datasheet DS10693 table 74", "ADCCLK <= 36 MHz (ADC_CCR.ADCPRE)"),
    Rule(RuleId.ADC_TSTAB, "datasheet DS10693 table 74", "first conversion >= t_STAB (3 us) after ADON"),
    Rule(RuleId.CLOCK_OFF, "RM0390 6.3", "a peripheral's register is touched only with its RCC clock enabled"),
    Rule(RuleId.UNMODELLED, "hilbench f446", "every register the firmware touches is modelled"),
    Rule(RuleId.USAGE, "RM0390", "a peripheral used the way the reference manual allows"),
    Rule(RuleId.FAULT_TO_HANDLER, "ARM DDI 0403 (ARMv7-M), B1.5",
         "a fault with a watchdog running enters the firmware's own handler, as the core does: the watchdog's reset is the recovery"),
)}

# Flash wait states (RM0390 table 5): the highest HCLK for 0, 1, 2, ... WS at 2.7-3.6 V.
FLASH_WS_HCLK_MAX_HZ = (30e6, 60e6, 90e6, 120e6, 150e6, 180e6)
# The voltage scale's HCLK limit (PWR_CR.VOS: 1 = scale 3, 2 = scale 2, 3 = scale 1); over-drive adds 12 MHz.
VOS_HCLK_MAX_HZ = {1: 120e6, 2: 144e6, 3: 168e6}
OVERDRIVE_HCLK_MAX_HZ = {1: 120e6, 2: 168e6, 3: 180e6}


class RuleViolation(FirmwareError):
    """--strict: a rule-check warning ends the run."""


class UnmodelledAccess(FirmwareError):
    """The firmware used a register or feature the model does not implement (without --lenient)."""


MAX_WARNINGS = 200
LENIENT_HINT = ("the bench stops rather than make a value up; change the firmware to use what the model has "
                "(docs/reference/f446-model.md), or run with --lenient (f446.lenient = true) to go on with "
                "reads as 0 and writes ignored, each listed as a warning in the report")


Sink = Callable[[str, str], None]   # (kind, message) -> an event of the run


class RuleChecker:
    """Collects warnings (each distinct message once, with a count) and raises them under `strict`;
    an unmodelled access raises UnmodelledAccess unless `lenient`."""

    def __init__(self, strict: bool = False, sink: Sink | None = None, lenient: bool = False) -> None:
        self.strict = strict
        self.lenient = lenient
        self.sink = sink
        self.warnings: list[str] = []
        self.counts: dict[str, int] = {}
        self.suppressed = 0                      # occurrences of distinct warnings past MAX_WARNINGS
        self.where: Callable[[], str] | None = None   # the board's "PC 0x... (function)", for messages without one

    def violate(self, rule: RuleId, detail: str, count: int = 1, effect: str = "") -> None:
        """`count` occurrences of a violation; `effect`: what the bench did instead under --lenient
        ("read as 0"), said in the warning."""
        r = RULES[rule]
        if rule is RuleId.UNMODELLED and not self.lenient and not self.strict:
            raise UnmodelledAccess(f"{self._located(detail)}; {LENIENT_HINT}")
        detail = self._located(detail)
        if effect:
            detail = f"{detail}; {effect}"
        message = f"{detail} [{r.id.value}: {r.text}; {r.source}]"
        if self.strict:
            raise RuleViolation(f"rule check (--strict): {self._located(detail)} [{r.id.value}: {r.text}; {r.source}]")
        if message in self.counts:
            self.counts[message] += count
            return
        if len(self.warnings) >= MAX_WARNINGS:
            self.suppressed += count
            return
        self.counts[message] = count
        self.warnings.append(message)
        if self.sink is not None:
            self.sink("warning", message)

    def _located(self, detail: str) -> str:
        if " at PC " in detail or self.where is None:
            return detail
        return f"{detail} (at PC {self.where()})"

    def report_lines(self, limit: int = 20) -> list[str]:
        """The warnings for a run's report: each with its count, the first `limit` of them."""
        lines = [f"{m}" + (f" (x{self.counts[m]})" if self.counts[m] > 1 else "") for m in self.warnings[:limit]]
        more = len(self.warnings) - limit
        if more > 0:
            lines.append(f"... and {more} more distinct warnings (all in the run's events)")
        if self.suppressed:
            lines.append(f"... and {self.suppressed} more past the first {MAX_WARNINGS} distinct ones (counted only)")
        return lines
