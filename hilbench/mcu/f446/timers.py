"""f446: TIM2-TIM5 (general purpose, TIM2/TIM5 32-bit) and TIM6/TIM7 (basic).

Up-counting from the APB1 timer clock through the prescaler; the update event (overflow or UG)
sets UIF, loads the preloaded PSC (and ARR if ARPE) and raises the interrupt with UIE. Encoder
modes SMS = 001/010/011 count the plant's quadrature edges (x2 on one channel, x4 on both) with
direction, CCxP polarity and wrap at ARR (an over/underflow is an update event); the lines
must reach the timer (pins in AF mode with the timer's AF number). Input filters are accepted.
"""

from __future__ import annotations

from hilbench.mcu.f446.bus import Peripheral, Reg
from hilbench.mcu.f446.events import Event
from hilbench.mcu.f446.rules import RuleId

# Encoder inputs: the timer's CH1/CH2 pins and their AF number.
ENCODER_ROUTES = {"TIM2": ({"PA0": 1, "PA5": 1, "PA15": 1}, {"PA1": 1, "PB3": 1}),
                  "TIM3": ({"PA6": 2, "PB4": 2, "PC6": 2}, {"PA7": 2, "PB5": 2, "PC7": 2}),
                  "TIM4": ({"PB6": 2}, {"PB7": 2}),
                  "TIM5": ({"PA0": 2}, {"PA1": 2})}


class Timer(Peripheral):
    """TIM2-TIM7 (basic = TIM6/TIM7: no SMCR, CCMR, CCER, CCR)."""

    def __init__(self, board, base: int, name: str, irq: int, clock_bit: int, bits: int = 16,   # type: ignore[no-untyped-def]
                 basic: bool = False) -> None:
        top = (1 << bits) - 1
        regs = [Reg(0x00, "CR1"), Reg(0x04, "CR2"), Reg(0x0C, "DIER"), Reg(0x10, "SR"), Reg(0x14, "EGR"),
                Reg(0x24, "CNT"), Reg(0x28, "PSC"), Reg(0x2C, "ARR", top if not basic else 0xFFFF)]
        if not basic:
            regs += [Reg(0x08, "SMCR"), Reg(0x18, "CCMR1"), Reg(0x1C, "CCMR2"), Reg(0x20, "CCER"), Reg(0x34, "CCR1"),
                     Reg(0x38, "CCR2"), Reg(0x3C, "CCR3"), Reg(0x40, "CCR4"), Reg(0x48, "DCR"), Reg(0x4C, "DMAR")]
            if name in ("TIM2", "TIM5"):
                regs.append(Reg(0x50, "OR"))
        self.regs = tuple(regs)
        self.clock = ("APB1ENR", clock_bit)
        super().__init__(board, base, name)
        self.irq, self.bits, self.basic, self.top = irq, bits, basic, top
        self.psc_active = 0
        self.arr_active = self.value[0x2C]
        self.cnt0, self.c0 = 0, 0
        self.update_event: Event | None = None
        self.encoder_edges: int | None = None     # plant edges at the last rebase (encoder wired to this timer)
        self.enc_base = 0                         # unwrapped count at that rebase
        self.wired_pins: tuple[str, str] | None = None

    # -- modes --

    def sms(self) -> int:
        return 0 if self.basic else self.value[0x08] & 7

    def encoder_mode(self) -> bool:
        return self.sms() in (1, 2, 3)

    def enabled(self) -> bool:
        return bool(self.value[0x00] & 1)

    def counting_clock(self) -> bool:
        return self.enabled() and not self.encoder_mode()

    # -- internal counter --

    def _steps(self, now: int) -> int:
        tree = self.board.rcc.tree
        return ((now - self.c0) * tree.tim_apb1_hz // tree.hclk_hz) // (self.psc_active + 1)

    def cnt_now(self) -> int:
        if self.encoder_mode():
            return self._encoder_unwrapped() % (self.arr_active + 1) if self.enabled() else self.cnt0
        if not self.enabled():
            return self.cnt0
        return (self.cnt0 + self._steps(self.board.cycles)) % (self.arr_active + 1)

    def _rebase(self) -> None:
        """Freeze the counter at its current value and restart the arithmetic from now."""
        self.cnt0 = self.cnt_now()
        self.c0 = self.board.cycles
        if self.encoder_edges is not None:
            self.enc_base = self.cnt0
            self.encoder_edges = self.board.encoder_edges
        self._schedule()

    def _schedule(self) -> None:
        if self.update_event is not None:
            self.update_event.cancel()
            self.update_event = None
        if not self.counting_clock():
            return
        tree = self.board.rcc.tree
        steps = self.arr_active + 1 - self.cnt0
        if steps <= 0:
            steps = self.arr_active + 1
        ticks = steps * (self.psc_active + 1)
        cycle = self.c0 + -(-ticks * tree.hclk_hz // tree.tim_apb1_hz)
        self.update_event = self.board.events.schedule(cycle, self._overflow)

    def _overflow(self) -> None:
        self.update_event = None
        self.cnt0, self.c0 = 0, self.board.cycles
        self._update_event(from_ug=False)
        if self.value[0x00] >> 3 & 1:    # OPM: the counter stops at the update event
            self.value[0x00] &= ~1
        self._schedule()

    def _update_event(self, from_ug: bool) -> None:
        cr1 = self.value[0x00]
        if cr1 >> 1 & 1:                  # UDIS
            return
        self.psc_active = self.value[0x28]
        self.arr_active = self.value[0x2C]
        if not (from_ug and cr1 >> 2 & 1):   # URS: UG does not set UIF
            self.value[0x10] |= 1
            self._irq()

    def _irq(self) -> None:
        dier, sr = self.value[0x0C], self.value[0x10]
        self.board.nvic.set_level(self.irq, bool(dier & sr & 0x5F))

    def clock_changed(self) -> None:
        if self.counting_clock():
            self._rebase()

    # -- encoder --

    def wire_encoder(self, pins: tuple[str, str]) -> None:
        self.wired_pins = pins
        self.encoder_edges = self.board.encoder_edges

    def _routed(self) -> bool:
        assert self.wired_pins is not None
        from hilbench.mcu.f446.gpio import parse_pin
        routes = ENCODER_ROUTES.get(self.name, ({}, {}))
        for pin, table in zip(self.wired_pins, routes):
            port, n = parse_pin(pin)
            gpio = self.board.gpio[port]
            if table.get(pin) is None or gpio.mode(n) != 2 or gpio.af(n) != table[pin]:
                return False
        return True

    def _encoder_unwrapped(self) -> int:
        if self.encoder_edges is None:
            return self.enc_base
        delta = self.board.encoder_edges - self.encoder_edges
        sms = self.sms()
        if sms in (1, 2):
            delta = delta // 2
        ccer = self.value[0x20]
        if (ccer >> 1 ^ ccer >> 5) & 1:    # one input inverted: the direction flips
            delta = -delta
        return self.enc_base + delta

    def encoder_moved(self, old_edges: int) -> None:
        """The plant's edges changed (a new frame): wrap events, DIR."""
        if not (self.enabled() and self.encoder_mode() and self.encoder_edges is not None):
            return
        if not self._routed():
            self.board.rules.violate(RuleId.USAGE, f"{self.name} in encoder mode but the encoder lines "
                                     f"{'/'.join(self.wired_pins or ())} are not routed to it (GPIO MODER/AFR): it does "
                                     "not count")
            self.encoder_edges = self.board.encoder_edges   # edges that do not reach the timer are lost
            return
        modulus = self.arr_active + 1
        new = self._encoder_unwrapped()
        now_edges = self.board.encoder_edges
        self.board.encoder_edges = old_edges
        old = self._encoder_unwrapped()
        self.board.encoder_edges = now_edges
        if new != old:
            self.value[0x00] = (self.value[0x00] & ~(1 << 4)) | ((new < old) << 4)
        if new // modulus != old // modulus:
            self._update_event(from_ug=False)

    # -- registers --

    def read_CNT(self) -> int:
        return self.cnt_now()

    def write_CNT(self, value: int) -> None:
        self.cnt0 = value & self.top
        self.c0 = self.board.cycles
        if self.encoder_edges is not None:
            self.enc_base = self.cnt0
            self.encoder_edges = self.board.encoder_edges
        self._schedule()

    def write_CR1(self, value: int) -> None:
        self._rebase()
        self.value[0x00] = value & 0x3FF
        if value >> 5 & 3 or value >> 4 & 1 and not self.encoder_mode():
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_CR1 = {value:#x}: down or centre-aligned "
                                     "counting not modelled (up-counting only)")
        if not self.basic and self.enabled() and self.encoder_mode() and self.wired_pins is None:
            pass   # an encoder mode timer with nothing wired to it: it never counts
        self._rebase()
        if not self.basic and self.enabled() and self.encoder_mode() and self.wired_pins is not None \
                and not self._routed():
            self.board.rules.violate(RuleId.USAGE, f"{self.name} enabled in encoder mode (PC {self.board.pc_hex()}) "
                                     f"but {'/'.join(self.wired_pins)} are not in AF mode with its AF number: "
                                     "the encoder does not reach it")

    def write_SMCR(self, value: int) -> None:
        self._rebase()
        self.value[0x08] = value & 0xFFF7
        if value & 7 not in (0, 1, 2, 3):
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_SMCR.SMS = {value & 7}: slave mode not modelled")
        self._rebase()

    def write_CCER(self, value: int) -> None:
        self._rebase()
        self.value[0x20] = value
        self._rebase()

    def write_SR(self, value: int) -> None:   # rc_w0
        self.value[0x10] &= value
        self._irq()

    def write_DIER(self, value: int) -> None:
        self.value[0x0C] = value & 0x5F5F
        if value & 0x5E:
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_DIER = {value:#x}: only the update interrupt "
                                     "(UIE) is modelled")
        self._irq()

    def write_EGR(self, value: int) -> None:
        if value & 1:
            self.cnt0, self.c0 = 0, self.board.cycles
            if self.encoder_edges is not None:
                self.enc_base, self.encoder_edges = 0, self.board.encoder_edges
            self._update_event(from_ug=True)
            self._schedule()

    def write_ARR(self, value: int) -> None:
        self.value[0x2C] = value & self.top
        if not self.value[0x00] >> 7 & 1:   # ARPE = 0: takes effect at once
            self._rebase()
            self.arr_active = self.value[0x2C]
            self._schedule()

    def write_PSC(self, value: int) -> None:
        self.value[0x28] = value & 0xFFFF   # loaded at the next update event
