"""f446: rule checks against RM0390 (reference manual) and the STM32F446 datasheet, as data.

Each rule has an id, the document it comes from and the text of the limit. A violation is a
warning event in the run (once per distinct message); with `strict` it ends the run as a fault.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Callable

from hilbench.errors import FirmwareError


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
)}

# Flash wait states (RM0390 table 5): the highest HCLK for 0, 1, 2, ... WS at 2.7-3.6 V.
FLASH_WS_HCLK_MAX_HZ = (30e6, 60e6, 90e6, 120e6, 150e6, 180e6)
# The voltage scale's HCLK limit (PWR_CR.VOS: 1 = scale 3, 2 = scale 2, 3 = scale 1); over-drive adds 12 MHz.
VOS_HCLK_MAX_HZ = {1: 120e6, 2: 144e6, 3: 168e6}
OVERDRIVE_HCLK_MAX_HZ = {1: 120e6, 2: 168e6, 3: 180e6}


class RuleViolation(FirmwareError):
    """--strict: a rule-check warning ends the run."""


Sink = Callable[[str, str], None]   # (kind, message) -> an event of the run


class RuleChecker:
    """Collects warnings (each distinct message once) and raises them under `strict`."""

    def __init__(self, strict: bool = False, sink: Sink | None = None) -> None:
        self.strict = strict
        self.sink = sink
        self.warnings: list[str] = []
        self._seen: set[str] = set()

    def violate(self, rule: RuleId, detail: str) -> None:
        r = RULES[rule]
        message = f"{detail} [{r.id.value}: {r.text}; {r.source}]"
        if self.strict:
            raise RuleViolation(f"rule check (--strict): {message}")
        if message in self._seen:
            return
        self._seen.add(message)
        self.warnings.append(message)
        if self.sink is not None:
            self.sink("warning", message)
