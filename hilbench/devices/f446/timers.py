"""f446: TIM1/TIM8 (advanced), TIM2-TIM5 (general purpose, TIM2/TIM5 32-bit) and TIM6/TIM7 (basic).

Up-counting from the APB1 timer clock through the prescaler; the update event (overflow or UG)
sets UIF, loads the preloaded PSC (and ARR if ARPE) and raises the interrupt with UIE. Encoder
modes SMS = 001/010/011 count the plant's quadrature edges (x2 on one channel, x4 on both) with
direction, CCxP polarity and wrap at ARR (an over/underflow is an update event); the lines
must reach the timer (pins in AF mode with the timer's AF number). Input filters are accepted.

A counting timer with a steady update period (ARR and PSC equal to their preloads, no UDIS, no
OPM, a whole number of CPU cycles per period) is handed to the C hook (native/f446hooks.c, "fast
timers", two at a time): its update events fire there every period without stopping the CPU,
C keeps SR.UIF and drives the line, and the handler's SR write is done in C. Any other access to
the timer from the firmware takes it back first, so the registers read as before. This is what
lets the serial shim's 200 kHz TIM2 interrupt run faster than real time.
"""

from __future__ import annotations

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.events import Event
from hilbench.devices.f446.rules import RuleId

MMS_RESET, MMS_UPDATE = 0, 2   # CR2.MMS: TRGO from UG, from every update event
SMS_RESET, SMS_GATED, SMS_TRIGGER, SMS_EXTERNAL = 4, 5, 6, 7   # SMCR.SMS slave modes
# SMCR.TS = ITR0..ITR3: the master timer of each slave (RM0390 table 96, "TIMx internal trigger connection")
ITR = {"TIM2": ("TIM1", "TIM8", "TIM3", "TIM4"), "TIM3": ("TIM1", "TIM2", "TIM5", "TIM4"),
       "TIM4": ("TIM1", "TIM2", "TIM3", "TIM8"), "TIM5": ("TIM2", "TIM3", "TIM4", "TIM8"),
       "TIM1": ("TIM5", "TIM2", "TIM3", "TIM4"), "TIM8": ("TIM1", "TIM2", "TIM4", "TIM5")}

UDE = 1 << 8                   # DIER: the update event is a DMA request (TIMx_UP)
FAST_RAISE_SLOTS = (3, 4)   # raise slots of the C hook for the fast timers (0-2 USARTs, 7 SysTick)

# Encoder inputs: the timer's CH1/CH2 pins and their AF number.
ENCODER_ROUTES = {"TIM2": ({"PA0": 1, "PA5": 1, "PA15": 1}, {"PA1": 1, "PB3": 1}),
                  "TIM3": ({"PA6": 2, "PB4": 2, "PC6": 2}, {"PA7": 2, "PB5": 2, "PC7": 2}),
                  "TIM4": ({"PB6": 2}, {"PB7": 2}),
                  "TIM5": ({"PA0": 2}, {"PA1": 2})}


# Each channel's pins and their AF number (datasheet DS10693 table 11), for the output compare and
# input capture (CH1..CH4).
CHANNEL_ROUTES: dict[str, tuple[dict[str, int], ...]] = {
    "TIM2": ({"PA0": 1, "PA5": 1, "PA15": 1}, {"PA1": 1, "PB3": 1}, {"PA2": 1, "PB10": 1}, {"PA3": 1, "PB11": 1}),
    "TIM3": ({"PA6": 2, "PB4": 2, "PC6": 2}, {"PA7": 2, "PB5": 2, "PC7": 2}, {"PB0": 2, "PC8": 2},
             {"PB1": 2, "PC9": 2}),
    "TIM4": ({"PB6": 2}, {"PB7": 2}, {"PB8": 2}, {"PB9": 2}),
    "TIM5": ({"PA0": 2}, {"PA1": 2}, {"PA2": 2}, {"PA3": 2}),
    "TIM1": ({"PA8": 1}, {"PA9": 1}, {"PA10": 1}, {"PA11": 1}),
    "TIM8": ({"PC6": 3}, {"PC7": 3}, {"PC8": 3}, {"PC9": 3}),
}
# TIM1/TIM8's complementary outputs CH1N-CH3N
COMPLEMENTARY_ROUTES: dict[str, tuple[dict[str, int], ...]] = {
    "TIM1": ({"PA7": 1, "PB13": 1}, {"PB0": 1, "PB14": 1}, {"PB1": 1, "PB15": 1}, {}),
    "TIM8": ({"PA5": 3, "PA7": 3}, {"PB0": 3, "PB14": 3}, {"PB1": 3, "PB15": 3}, {}),
}
# CCMRx.OCxM
OC_FROZEN, OC_ACTIVE, OC_INACTIVE, OC_TOGGLE, OC_FORCE_LOW, OC_FORCE_HIGH, OC_PWM1, OC_PWM2 = range(8)


class Timer(Peripheral):
    """TIM1-TIM8 (basic = TIM6/TIM7: no SMCR, CCMR, CCER, CCR; advanced = TIM1/TIM8: RCR, BDTR, the
    complementary outputs and four interrupt lines)."""

    def __init__(self, board, base: int, name: str, irq: int, clock_bit: int, bits: int = 16,   # type: ignore[no-untyped-def]
                 basic: bool = False, apb: int = 1, advanced_irqs: tuple[int, int, int] | None = None) -> None:
        """advanced_irqs: TIM1/TIM8's (break, trigger/commutation, capture/compare) lines; `irq` is the update's."""
        top = (1 << bits) - 1
        regs = [Reg(0x00, "CR1"), Reg(0x04, "CR2"), Reg(0x0C, "DIER"), Reg(0x10, "SR"), Reg(0x14, "EGR"),
                Reg(0x24, "CNT"), Reg(0x28, "PSC"), Reg(0x2C, "ARR", top if not basic else 0xFFFF)]
        if not basic:
            regs += [Reg(0x08, "SMCR"), Reg(0x18, "CCMR1"), Reg(0x1C, "CCMR2"), Reg(0x20, "CCER"), Reg(0x34, "CCR1"),
                     Reg(0x38, "CCR2"), Reg(0x3C, "CCR3"), Reg(0x40, "CCR4"), Reg(0x48, "DCR"), Reg(0x4C, "DMAR")]
            if name in ("TIM2", "TIM5"):
                regs.append(Reg(0x50, "OR"))
            if advanced_irqs is not None:
                regs += [Reg(0x30, "RCR"), Reg(0x44, "BDTR")]
        else:
            # reserved in TIM6/TIM7 (RM0390 19.4.9), reads 0 on the chip: HAL_TIMEx_MasterConfigSynchronization
            # reads it for every timer
            regs.append(Reg(0x08, "SMCR"))
        self.regs = tuple(regs)
        self.clock = ("APB1ENR" if apb == 1 else "APB2ENR", clock_bit)
        self.apb = apb
        self.advanced = advanced_irqs is not None
        self.brk_irq, self.trg_irq, self.cc_irq = advanced_irqs or (irq, irq, irq)
        self.repetitions_left = 0                 # TIM1/TIM8: overflows before the next update event (RCR)
        super().__init__(board, base, name)
        self.irq, self.bits, self.basic, self.top = irq, bits, basic, top
        self.psc_active = 0
        self.arr_active = self.value[0x2C]
        self.cnt0, self.c0 = 0, 0
        self.update_event: Event | None = None
        self.encoder_edges: int | None = None     # plant edges at the last rebase (encoder wired to this timer)
        self.enc_base = 0                         # unwrapped count at that rebase
        self.wired_pins: tuple[str, str] | None = None
        self._routed_at, self._routed_ok = -1, False
        self.fast: int | None = None              # index of the C fast timer slot while handed over
        self.oc_ref = [False] * 4                 # OCxREF of each channel
        self.ccr_active = [0] * 4                 # the compare values in use (CCRx, or its preload at the update)
        self.cc_events: list[Event | None] = [None] * 4
        self.toggles = [0] * 4                    # OCxREF changes per channel (a pin's edges when routed)
        self._fast_period = self._fast_updates = 0

    # -- the C fast path --

    def bus_write(self, offset: int, size: int, value: int) -> None:
        was_fast = self.fast is not None
        self._leave_fast()
        super().bus_write(offset, size, value)
        if self.fast is None and (was_fast or self.update_event is not None) and self.counting_clock():
            self._schedule()   # hand it (back) to C if it is steady now

    def read_SR(self) -> int:
        if self.fast is not None:
            return self.value[0x10] | self.board.wires.ft_uif[self.fast]
        return self.value[0x10]

    def _enter_fast(self, first_cycle: int) -> bool:
        """Hand the update events to the C hook if the period is steady; True if it took them."""
        cr1 = self.value[0x00]
        if cr1 & 0b1010 or self.value[0x28] != self.psc_active or self.value[0x2C] != self.arr_active:
            return False
        if self.value[0x04] >> 4 & 7 == MMS_UPDATE or self.value[0x0C] & UDE:
            return False   # its updates are a trigger output or a DMA request: each an event in Python
        if self.advanced and self.value[0x30]:
            return False   # a repetition counter: not every overflow is an update
        if any(self._compare_live(ch) for ch in range(4)):
            return False   # compare matches and outputs are events in Python
        tree = self.board.rcc.tree
        ticks = (self.arr_active + 1) * (self.psc_active + 1) * tree.hclk_hz
        if ticks % self._timclk_hz(tree):
            return False
        period = ticks // self._timclk_hz(tree)
        wires = self.board.wires
        used = {t.fast for t in self.board.timers.values() if t is not self}
        free = [k for k in range(len(FAST_RAISE_SLOTS)) if k not in used]
        if not free or period <= 0:
            return False
        k = self.fast = free[0]
        wires.ft_uif[k] = self.value[0x10] & 1
        self.value[0x10] &= ~1
        wires.ft_uie[k] = self.value[0x0C] & 1
        wires.ft_irq[k] = self.irq
        wires.ft_sr[k] = self.base + 0x10 - 0x4000_0000
        # CNT as cnt_now() computes it, from the anchors (they stay put while C has the timer).
        wires.ft_cnt[k] = self.base + 0x24 - 0x4000_0000
        wires.ft_cnt0[k], wires.ft_c0[k] = self.cnt0, self.c0
        wires.ft_num[k], wires.ft_den[k] = self._timclk_hz(tree), tree.hclk_hz
        wires.ft_div[k], wires.ft_mod[k] = self.psc_active + 1, self.arr_active + 1
        slot = FAST_RAISE_SLOTS[k]
        wires.raise_ft[slot] = k
        self._fast_period, self._fast_updates = period, wires.ft_updates[k]
        self.board.nvic.schedule_raise(slot, self.irq, first_cycle, period)
        return True

    def _leave_fast(self) -> None:
        """Take the timer back from C: the updates due by now fired, UIF back in SR."""
        k = self.fast
        if k is None:
            return
        board = self.board
        board.nvic.fire_raises()
        wires = board.wires
        slot = FAST_RAISE_SLOTS[k]
        if wires.ft_updates[k] != self._fast_updates:   # the counter restarted from 0 at the last update
            self.cnt0, self.c0 = 0, board.hook_state.raise_at[slot] - self._fast_period
        board.nvic.schedule_raise(slot, -1, 0)
        wires.raise_ft[slot] = -1
        wires.ft_sr[k] = 0
        self.value[0x10] |= wires.ft_uif[k]
        wires.ft_uif[k] = 0
        self.fast = None

    # -- modes --

    def sms(self) -> int:
        return 0 if self.basic else self.value[0x08] & 7

    def encoder_mode(self) -> bool:
        return self.sms() in (1, 2, 3)

    def enabled(self) -> bool:
        return bool(self.value[0x00] & 1)

    def counting_clock(self) -> bool:
        """The counter counts the timer clock (not the encoder's edges, not a master's TRGO pulses)."""
        return self.enabled() and not self.encoder_mode() and self.sms() != SMS_EXTERNAL

    def _timclk_hz(self, tree) -> int:   # type: ignore[no-untyped-def]
        return tree.tim_apb1_hz if self.apb == 1 else tree.tim_apb2_hz

    # -- internal counter --

    def _steps(self, now: int) -> int:
        tree = self.board.rcc.tree
        return ((now - self.c0) * self._timclk_hz(tree) // tree.hclk_hz) // (self.psc_active + 1)

    def cnt_now(self) -> int:
        if self.encoder_mode():
            return self._encoder_unwrapped() % (self.arr_active + 1) if self.enabled() else self.cnt0
        if not self.enabled() or self.sms() == SMS_EXTERNAL:
            return self.cnt0
        return (self.cnt0 + self._steps(self.board.cycles)) % (self.arr_active + 1)

    def _rebase(self) -> None:
        """Freeze the counter at its current value and restart the arithmetic from now."""
        self._leave_fast()
        self.cnt0 = self.cnt_now()
        self.c0 = self.board.cycles
        if self.encoder_edges is not None:
            self.enc_base = self.cnt0
            self.encoder_edges = self.board.encoder_edges
        self._schedule()

    def _schedule(self) -> None:
        self._leave_fast()
        if self.update_event is not None:
            self.update_event.cancel()
            self.update_event = None
        self._schedule_compares()
        if not self.counting_clock():
            return
        tree = self.board.rcc.tree
        steps = self.arr_active + 1 - self.cnt0
        if steps <= 0:
            steps = self.arr_active + 1
        ticks = steps * (self.psc_active + 1)
        cycle = self.c0 + -(-ticks * tree.hclk_hz // self._timclk_hz(tree))
        if self._enter_fast(cycle):
            return
        self.update_event = self.board.events.schedule(cycle, self._overflow)

    def _overflow(self) -> None:
        self.update_event = None
        self.cnt0, self.c0 = 0, self.board.cycles
        if self.advanced and self.repetitions_left > 0:
            self.repetitions_left -= 1       # RCR: this overflow is not an update event
        else:
            if self.advanced:
                self.repetitions_left = self.value[0x30] & 0xFF
            self._update_event(from_ug=False)
        self._restart_refs()
        if self.value[0x00] >> 3 & 1:    # OPM: the counter stops at the update event
            self.value[0x00] &= ~1
        self._schedule()

    def _update_event(self, from_ug: bool) -> None:
        cr1 = self.value[0x00]
        if cr1 >> 1 & 1:                  # UDIS
            return
        self.psc_active = self.value[0x28]
        self.arr_active = self.value[0x2C]
        if not self.basic:
            for ch in range(4):
                self.ccr_active[ch] = self.value[0x34 + 4 * ch]
        mms = self.value[0x04] >> 4 & 7
        if mms == MMS_UPDATE or mms == MMS_RESET and from_ug:
            self.board.timer_trgo(self.name)
        if self.value[0x0C] & UDE:
            self.board.dma_request(f"{self.name}_UP")
        if not (from_ug and cr1 >> 2 & 1):   # URS: UG does not set UIF
            self.value[0x10] |= 1
            self._irq()

    def _irq(self) -> None:
        dier, sr = self.value[0x0C], self.read_SR()
        if not self.advanced:
            self.board.nvic.set_level(self.irq, bool(dier & sr & 0x5F))
            return
        on = dier & sr
        nvic = self.board.nvic
        nvic.set_level(self.irq, bool(on & 1))            # TIMx_UP
        nvic.set_level(self.cc_irq, bool(on & 0x1E))      # TIMx_CC
        nvic.set_level(self.trg_irq, bool(on & 0x60))     # TIMx_TRG_COM
        nvic.set_level(self.brk_irq, bool(on & 0x80))     # TIMx_BRK

    def clock_changed(self) -> None:
        if self.counting_clock():
            self._rebase()

    # -- capture/compare (RM0390 18.3.7-18.3.11): output compare, PWM, input capture --

    def _ccmr(self, ch: int) -> int:
        return self.value[0x18 + 4 * (ch // 2)] >> 8 * (ch % 2) & 0xFF

    def oc_mode(self, ch: int) -> int:
        return self._ccmr(ch) >> 4 & 7

    def is_output(self, ch: int) -> bool:
        return not self.basic and self._ccmr(ch) & 3 == 0

    def _compare_live(self, ch: int) -> bool:
        """The channel's compare matches matter: an output mode that acts on them, or CCxIE/CCxDE."""
        if not self.is_output(ch):
            return False
        return self.oc_mode(ch) in (OC_ACTIVE, OC_INACTIVE, OC_TOGGLE, OC_PWM1, OC_PWM2) or bool(
            self.value[0x0C] >> (ch + 1) & 1)

    def _step_cycle(self, k: int) -> int:
        tree = self.board.rcc.tree
        return self.c0 + -(-k * (self.psc_active + 1) * tree.hclk_hz // self._timclk_hz(tree))

    def _schedule_compares(self) -> None:
        for ch in range(4):
            event = self.cc_events[ch]
            if event is not None:
                event.cancel()
                self.cc_events[ch] = None
        if self.basic or not self.counting_clock():
            return
        now = self.board.cycles
        modulus = self.arr_active + 1
        done = self._steps(now)
        for ch in range(4):
            if not self._compare_live(ch):
                continue
            target = self.ccr_active[ch]
            if target > self.arr_active:
                continue   # never matches (PWM mode 1: always active)
            k = (target - self.cnt0) % modulus   # the first step after `done` where CNT = CCRx
            if k <= done:
                k += ((done - k) // modulus + 1) * modulus
            self.cc_events[ch] = self.board.events.schedule(max(now, self._step_cycle(k)),
                                                            lambda ch=ch: self._compare_match(ch))

    def _compare_match(self, ch: int) -> None:
        """CNT reached CCRx: CCxIF, the output mode's action on OCxREF, the next match a period on."""
        self.cc_events[ch] = None
        self.value[0x10] |= 1 << (ch + 1)
        mode = self.oc_mode(ch)
        if mode == OC_ACTIVE:
            self._set_ref(ch, True)
        elif mode == OC_INACTIVE:
            self._set_ref(ch, False)
        elif mode == OC_TOGGLE:
            self._set_ref(ch, not self.oc_ref[ch])
        elif mode in (OC_PWM1, OC_PWM2):
            self._set_ref(ch, mode == OC_PWM2)   # from CNT = CCRx on: PWM1 inactive, PWM2 active
        self._irq()
        self.board.adc.external_trigger(f"{self.name}_CC{ch + 1}")
        if self.counting_clock() and self._compare_live(ch):   # the same CNT a period on (an update reschedules)
            k = self._steps(self.board.cycles) + self.arr_active + 1
            self.cc_events[ch] = self.board.events.schedule(self._step_cycle(k), lambda: self._compare_match(ch))

    def _restart_refs(self) -> None:
        """The counter restarted at 0 (an update): PWM mode 1 is active while CNT < CCRx, mode 2 inactive."""
        for ch in range(4):
            if self.is_output(ch) and self.oc_mode(ch) in (OC_PWM1, OC_PWM2):
                active = self.ccr_active[ch] > 0
                self._set_ref(ch, active if self.oc_mode(ch) == OC_PWM1 else not active)

    def _set_ref(self, ch: int, level: bool) -> None:
        if self.oc_ref[ch] == level:
            return
        self.oc_ref[ch] = level
        self.toggles[ch] += 1
        self._output_changed(ch)

    def channel_output(self, ch: int, complementary: bool = False) -> bool | None:
        """OCx's level as the pin sees it (OCxREF ^ CCxP while CCxE; TIM1/TIM8: only with BDTR.MOE, and
        OCxN = !OCxREF ^ CCxNP while CCxNE, without dead time), None while the channel drives nothing."""
        if not self.is_output(ch):
            return None
        ccer = self.value[0x20] >> 4 * ch
        if self.advanced and not self.value[0x44] >> 15 & 1:
            return None   # MOE = 0: the outputs are off (their off-state levels are not modelled)
        if complementary:
            return None if not ccer >> 2 & 1 else (not self.oc_ref[ch]) != bool(ccer >> 3 & 1)
        if not ccer & 1:
            return None
        return self.oc_ref[ch] != bool(ccer >> 1 & 1)

    def _output_changed(self, ch: int) -> None:
        from hilbench.devices.f446.gpio import parse_pin
        pins = dict(CHANNEL_ROUTES.get(self.name, ({}, {}, {}, {}))[ch])
        pins.update(COMPLEMENTARY_ROUTES.get(self.name, ({}, {}, {}, {}))[ch])
        for pin, af in pins.items():
            port, n = parse_pin(pin)
            if port < len(self.board.gpio):
                gpio = self.board.gpio[port]
                if gpio.mode(n) == 2 and gpio.af(n) == af:
                    gpio._changed()

    def af_level(self, pin: str, af: int) -> bool | None:
        """The level this timer drives on `pin` in AF mode `af` (None: not one of its outputs)."""
        for ch, routes in enumerate(CHANNEL_ROUTES.get(self.name, ())):
            if routes.get(pin) == af:
                return self.channel_output(ch)
        for ch, routes in enumerate(COMPLEMENTARY_ROUTES.get(self.name, ())):
            if routes.get(pin) == af:
                return self.channel_output(ch, complementary=True)
        return None

    def pin_edge(self, pin: str, af: int, level: bool) -> None:
        """A level change on `pin` routed to this timer in AF mode: input capture on its channel, and
        the slave mode's trigger from TI1F_ED (either edge of TI1), TI1FP1 or TI2FP2 (CCxP's edge)."""
        sms, ts = self.sms(), self.value[0x08] >> 4 & 7
        if sms in (SMS_RESET, SMS_TRIGGER, SMS_EXTERNAL) and ts in (4, 5, 6):
            ch = 1 if ts == 6 else 0
            if CHANNEL_ROUTES.get(self.name, ({}, {}))[ch].get(pin) == af:
                rising_wanted = not self.value[0x20] >> (4 * ch + 1) & 1
                if ts == 4 or level == rising_wanted:
                    self._slave_action(sms)
        for ch, routes in enumerate(CHANNEL_ROUTES.get(self.name, ())):
            if routes.get(pin) != af or self._ccmr(ch) & 3 != 1:   # CCxS = 01: ICx on TIx
                continue
            ccer = self.value[0x20] >> 4 * ch
            if not ccer & 1:
                continue
            polarity = (ccer >> 1 & 1) | (ccer >> 3 & 1) << 1      # CCxNP:CCxP
            if not (polarity == 3 or level == (polarity == 0)):
                continue
            if self.value[0x10] >> (ch + 1) & 1:
                self.value[0x10] |= 1 << (ch + 9)                  # CCxOF: the last capture was not read
            self.value[0x34 + 4 * ch] = self.cnt_now()
            self.value[0x10] |= 1 << (ch + 1)
            self._irq()

    def read_CCR1(self) -> int:
        return self._read_ccr(0)

    def read_CCR2(self) -> int:
        return self._read_ccr(1)

    def read_CCR3(self) -> int:
        return self._read_ccr(2)

    def read_CCR4(self) -> int:
        return self._read_ccr(3)

    def _read_ccr(self, ch: int) -> int:
        if not self.is_output(ch):
            self.value[0x10] &= ~(1 << (ch + 1))   # reading a capture clears CCxIF
            self._irq()
        return self.value[0x34 + 4 * ch]

    def write_CCR1(self, value: int) -> None:
        self._write_ccr(0, value)

    def write_CCR2(self, value: int) -> None:
        self._write_ccr(1, value)

    def write_CCR3(self, value: int) -> None:
        self._write_ccr(2, value)

    def write_CCR4(self, value: int) -> None:
        self._write_ccr(3, value)

    def _write_ccr(self, ch: int, value: int) -> None:
        self.value[0x34 + 4 * ch] = value & self.top
        if not self._ccmr(ch) >> 3 & 1:   # OCxPE = 0: the new value is used at once
            self.ccr_active[ch] = value & self.top
            self._schedule()

    def write_CCMR1(self, value: int) -> None:
        self._write_ccmr(0x18, value)

    def write_CCMR2(self, value: int) -> None:
        self._write_ccmr(0x1C, value)

    def _write_ccmr(self, offset: int, value: int) -> None:
        self.value[offset] = value & 0xFFFF
        for ch in ((0, 1) if offset == 0x18 else (2, 3)):
            ccmr = self._ccmr(ch)
            if ccmr & 3 == 0:
                if ccmr >> 7 & 1 or ccmr >> 2 & 1:
                    self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_CCMR{offset // 4 - 5} = {value:#x} at PC "
                                             f"{self.board.pc_hex()}: OCxCE (clear on ETRF) and OCxFE (fast enable) "
                                             "are not modelled")
                mode = ccmr >> 4 & 7
                if mode == OC_FORCE_LOW:
                    self._set_ref(ch, False)
                elif mode == OC_FORCE_HIGH:
                    self._set_ref(ch, True)
                elif mode == OC_FROZEN:
                    pass
            elif ccmr & 3 != 1:
                self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_CCMR{offset // 4 - 5} = {value:#x} at PC "
                                         f"{self.board.pc_hex()}: channel {ch + 1} captures TI{2 - ch % 2 + 2 * (ch // 2)}"
                                         " or TRC (CCxS = 10/11): only direct input capture (CCxS = 01) is modelled")
        self._schedule()

    # -- encoder --

    def wire_encoder(self, pins: tuple[str, str]) -> None:
        self.wired_pins = pins
        self.encoder_edges = self.board.encoder_edges

    def _routed(self) -> bool:
        """The encoder lines reach the timer (cached until a GPIO mode or AF changes)."""
        version = self.board.gpio_version
        if self._routed_at != version:
            self._routed_at, self._routed_ok = version, self._check_routes()
        return self._routed_ok

    def _check_routes(self) -> bool:
        assert self.wired_pins is not None
        from hilbench.devices.f446.gpio import parse_pin
        routes = ENCODER_ROUTES.get(self.name, ({}, {}))
        for pin, table in zip(self.wired_pins, routes):
            port, n = parse_pin(pin)
            gpio = self.board.gpio[port]
            if table.get(pin) is None or gpio.mode(n) != 2 or gpio.af(n) != table[pin]:
                return False
        return True

    def _encoder_unwrapped(self, edges: int | None = None) -> int:
        if self.encoder_edges is None:
            return self.enc_base
        delta = (self.board.encoder_edges if edges is None else edges) - self.encoder_edges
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
        old = self._encoder_unwrapped(old_edges)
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
        self._rebase()
        if not self.basic and self.enabled() and self.encoder_mode() and self.wired_pins is not None \
                and not self._routed():
            self.board.rules.violate(RuleId.USAGE, f"{self.name} enabled in encoder mode (PC {self.board.pc_hex()}) "
                                     f"but {'/'.join(self.wired_pins)} are not in AF mode with its AF number: "
                                     "the encoder does not reach it")

    def write_SMCR(self, value: int) -> None:
        if self.basic:
            if value:
                self.board.rules.violate(RuleId.USAGE, f"{self.name}+0x8 written ({value:#x}) at PC "
                                         f"{self.board.pc_hex()}: reserved in a basic timer (no slave mode), ignored")
            return
        self._rebase()
        self.value[0x08] = value & 0xFFF7
        sms, ts = value & 7, value >> 4 & 7
        if sms == SMS_GATED or sms in (SMS_RESET, SMS_TRIGGER, SMS_EXTERNAL) and ts == 7 or value & 0xFF00:
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_SMCR = {value:#x} (SMS = {sms}, TS = {ts}) at PC "
                                     f"{self.board.pc_hex()}: only the reset, trigger and external-clock slave "
                                     "modes on an internal trigger ITR0-3 (another timer's TRGO) and the encoder "
                                     "modes are modelled (no gated mode, TI1F_ED/TI1FP1/TI2FP2/ETRF triggers, ETR)")
        self._rebase()

    def slave_trigger(self, master: str) -> None:
        """Another timer's TRGO: the slave mode's action if TS selects it as ITRx (RM0390 18.3.14)."""
        if self.basic:
            return
        sms = self.sms()
        if sms not in (SMS_RESET, SMS_TRIGGER, SMS_EXTERNAL):
            return
        ts = self.value[0x08] >> 4 & 7
        if ts > 3 or ITR[self.name][ts] != master:
            return
        self._slave_action(sms)

    def _slave_action(self, sms: int) -> None:
        """TRGI came: reset, start or count (SMS = 100, 110, 111), and TIF."""
        self.value[0x10] |= 1 << 6        # TIF
        if sms == SMS_RESET:              # the counter restarts with an update event
            self._leave_fast()
            self.cnt0, self.c0 = 0, self.board.cycles
            self._update_event(from_ug=True)
            self._restart_refs()
            self._schedule()
        elif sms == SMS_TRIGGER:          # the counter starts (CEN set by hardware)
            if not self.enabled():
                self._rebase()
                self.value[0x00] |= 1
                self.c0 = self.board.cycles
                self._schedule()
        elif self.enabled():              # external clock mode 1: each trigger is a count
            self.cnt0 += 1
            if self.cnt0 > self.arr_active:
                self.cnt0 = 0
                self._update_event(from_ug=False)
                if self.value[0x00] >> 3 & 1:
                    self.value[0x00] &= ~1
        self._irq()

    def write_CCER(self, value: int) -> None:
        self._rebase()
        self.value[0x20] = value
        self._rebase()
        for ch in range(4):
            self._output_changed(ch)

    def write_SR(self, value: int) -> None:   # rc_w0
        self.value[0x10] &= value
        self._irq()

    def write_DIER(self, value: int) -> None:
        self.value[0x0C] = value & 0x5F5F
        if value & 0x5E00 or self.basic and value & 0x5E:
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_DIER = {value:#x} at PC {self.board.pc_hex()}: "
                                     "only the update, capture/compare and trigger interrupts and the update DMA "
                                     "request (UIE, CCxIE, TIE, UDE) are modelled (no CCxDE/TDE)")
        self._irq()

    def write_CR2(self, value: int) -> None:
        self.value[0x04] = value & (0x70 if self.basic else 0xF8)
        mms = value >> 4 & 7
        if mms not in (MMS_RESET, MMS_UPDATE) or value & 0x88:
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_CR2 = {value:#x} at PC {self.board.pc_hex()}: "
                                     "only TRGO from the reset (UG) and the update event (MMS = 000, 010) is "
                                     "modelled (no enable, compare or OCxREF trigger, CCDS, TI1S)")

    def write_EGR(self, value: int) -> None:
        if value & 0xFE:
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_EGR = {value:#x} at PC {self.board.pc_hex()}: "
                                     "only UG is modelled (no CCxG, COMG, TG, BG)")
        if value & 1 and self.advanced:
            self.repetitions_left = self.value[0x30] & 0xFF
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

    def write_RCR(self, value: int) -> None:
        self.value[0x30] = value & 0xFF   # loaded into the repetition counter at the next update event

    def write_BDTR(self, value: int) -> None:
        self.value[0x44] = value & 0xFFFF
        if value & (1 << 12 | 1 << 14) or value & 0xFF:
            self.board.rules.violate(RuleId.UNMODELLED, f"{self.name}_BDTR = {value:#x} at PC {self.board.pc_hex()}: "
                                     "the break input (BKE, AOE) and dead time (DTG) are not modelled (MOE, OSSR, "
                                     "OSSI and LOCK are accepted)")
        for ch in range(4):
            self._output_changed(ch)

    def write_PSC(self, value: int) -> None:
        self.value[0x28] = value & 0xFFFF   # loaded at the next update event
