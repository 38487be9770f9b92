"""f446: ADC1 with its common registers, and the DAC.

ADC: ADCCLK = PCLK2 / ADCPRE; a conversion of a regular channel takes its sampling time
(SMPRx) plus the resolution in ADC clocks, the pin's voltage quantised at the end of the
sampling phase; EOC (and the ADC interrupt with EOCIE), single or continuous, SWSTART, scan
over SQR1-3, right or left alignment. DAC: DHR12R1, DHR12L1, DHR8R1 (and channel 2, dual),
DOR loads one APB1 clock later (instantly here) when TEN = 0, or on SWTRIG; the output is
DOR / 4095 * VREF while the channel is enabled.
"""

from __future__ import annotations

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.events import Event
from hilbench.devices.f446.rules import RuleId

SAMPLE_CYCLES = (3, 15, 28, 56, 84, 112, 144, 480)
RES_BITS = (12, 10, 8, 6)
ADC_IRQ = 18
T_STAB_S = 3e-6
# ADC1 input channel -> pin (IN16.. are internal).
RC_SLOT = 3                      # the C read cache's slot for ADC1_SR (0-2: the USARTs' SR)
RC_STAGES = 4                    # native.RC_STAGES
NO_EXPIRY = 0xFFFF_FFFF_FFFF_FFFF
# CR2.EXTSEL -> the regular group's external trigger (RM0390 13.13.3); all but EXTI11 are modelled
# (a CCx event is the channel's compare match, so the channel must be in an output-compare or PWM
# mode or have CCxIE set for the timer to look at it).
EXTSEL = ("TIM1_CC1", "TIM1_CC2", "TIM1_CC3", "TIM2_CC2", "TIM2_CC3", "TIM2_CC4", "TIM2_TRGO", "TIM3_CC1",
          "TIM3_TRGO", "TIM4_CC4", "TIM5_CC1", "TIM5_CC2", "TIM5_CC3", "TIM8_CC1", "TIM8_TRGO", "EXTI11")
MODELLED_TRIGGERS = frozenset(EXTSEL[:15])
CR2_DMA, CR2_DDS = 1 << 8, 1 << 9
CHANNEL_PINS = {0: "PA0", 1: "PA1", 2: "PA2", 3: "PA3", 4: "PA4", 5: "PA5", 6: "PA6", 7: "PA7", 8: "PB0", 9: "PB1",
                10: "PC0", 11: "PC1", 12: "PC2", 13: "PC3", 14: "PC4", 15: "PC5"}


class ADCCommon(Peripheral):
    name = "ADC_COMMON"
    size = 0x100
    clock = ("APB2ENR", 8)
    regs = (Reg(0x00, "CSR"), Reg(0x04, "CCR"), Reg(0x08, "CDR"))

    def adcclk_hz(self) -> float:
        return self.board.rcc.tree.pclk2_hz / (2 * ((self.value[0x04] >> 16 & 3) + 1))


class ADC(Peripheral):
    name = "ADC1"
    size = 0x100
    clock = ("APB2ENR", 8)
    regs = (Reg(0x00, "SR"), Reg(0x04, "CR1"), Reg(0x08, "CR2"), Reg(0x0C, "SMPR1"), Reg(0x10, "SMPR2"),
            Reg(0x14, "JOFR1"), Reg(0x18, "JOFR2"), Reg(0x1C, "JOFR3"), Reg(0x20, "JOFR4"), Reg(0x24, "HTR", 0xFFF),
            Reg(0x28, "LTR"), Reg(0x2C, "SQR1"), Reg(0x30, "SQR2"), Reg(0x34, "SQR3"), Reg(0x38, "JSQR"),
            Reg(0x3C, "JDR1"), Reg(0x40, "JDR2"), Reg(0x44, "JDR3"), Reg(0x48, "JDR4"), Reg(0x4C, "DR"))

    def __init__(self, board, base: int, common: ADCCommon) -> None:   # type: ignore[no-untyped-def]
        super().__init__(board, base)
        self.common = common
        self.adon_cycle: int | None = None
        self.position = 0                     # index in the regular sequence
        self.sample_event: Event | None = None
        self.done_event: Event | None = None
        self.sampled_code = 0
        self._sampling: tuple[int, int, float] = (0, 12, 0.0)   # (channel, bits, cycle) of the conversion under way
        self.conversions = 0
        # Continuous conversion without interrupts or DMA runs "on paper": DR and EOC are computed
        # when read (no event every few microseconds), the same values the event-driven path gives.
        self.lazy_start: float | None = None     # cycle the stream of conversions started
        self.lazy_read = 0                       # conversions consumed by DR reads
        # SR's value handed to the C read cache (native/f446hooks.c) until Python may change it
        # (HAL_ADC_PollForConversion polls SR thousands of times a second); False: every read here.
        self.cache_sr = True
        self.injected_event: Event | None = None
        self.dma_ended = False                   # DDS = 0: the DMA took its last request (until CR2.DMA is set again)

    def _sequence(self) -> list[int]:
        v = self.value
        length = (v[0x2C] >> 20 & 15) + 1
        sq = [(v[0x34] >> 5 * i) & 31 for i in range(6)] + [(v[0x30] >> 5 * i) & 31 for i in range(6)] + \
             [(v[0x2C] >> 5 * i) & 31 for i in range(4)]
        if not v[0x04] >> 8 & 1:   # SCAN = 0: the first channel only
            length = 1
        return sq[:length]

    def _sample_cycles(self, channel: int) -> int:
        if channel < 10:
            code = self.value[0x10] >> 3 * channel & 7
        else:
            code = self.value[0x0C] >> 3 * (channel - 10) & 7
        return SAMPLE_CYCLES[code]

    def _start(self) -> None:
        board = self.board
        cr2 = self.value[0x08]
        if not cr2 & 1:
            board.rules.violate(RuleId.USAGE, f"ADC1_CR2.SWSTART with ADON = 0 at PC {board.pc_hex()}: ignored")
            return
        hclk = board.rcc.tree.hclk_hz
        if self.adon_cycle is not None and board.cycles - self.adon_cycle < T_STAB_S * hclk:
            board.rules.violate(RuleId.ADC_TSTAB, f"ADC1 conversion started {1e6 * (board.cycles - self.adon_cycle) / hclk:.2f}"
                                f" us after ADON (PC {board.pc_hex()})")
        adcclk = self.common.adcclk_hz()
        if adcclk > 36e6:
            board.rules.violate(RuleId.ADC_CLOCK, f"ADC1 conversion at ADCCLK = PCLK2 {board.rcc.tree.pclk2_hz / 1e6:g} MHz"
                                f" / {2 * ((self.common.value[0x04] >> 16 & 3) + 1)} = {adcclk / 1e6:g} MHz "
                                f"(ADC_CCR = {self.common.value[0x04]:#010x}, PC {board.pc_hex()})")
        self.value[0x00] |= 1 << 4    # STRT
        self.position = 0
        cr2 = self.value[0x08]
        if cr2 >> 1 & 1 and not cr2 & CR2_DMA and not self.value[0x04] >> 5 & 1:
            self.lazy_start, self.lazy_read = float(board.cycles), 0
            return
        self._convert()

    def _lazy_state(self) -> tuple[int, int]:
        """(conversions completed, DR code of the last one) of the on-paper continuous stream."""
        assert self.lazy_start is not None
        board = self.board
        seq = self._sequence()
        per_adc = board.rcc.tree.hclk_hz / self.common.adcclk_hz()
        bits = RES_BITS[self.value[0x04] >> 24 & 3]
        samples = [self._sample_cycles(ch) for ch in seq]
        per_seq = sum((smp + bits) * per_adc for smp in samples)
        elapsed = board.cycles - self.lazy_start
        full, rest = divmod(elapsed, per_seq)
        k = int(full) * len(seq)
        t = 0.0
        last_start = self.lazy_start + full * per_seq
        for i, smp in enumerate(samples):
            length = (smp + bits) * per_adc
            if t + length > rest:
                break
            last_start = self.lazy_start + full * per_seq + t
            t += length
            k += 1
        if k == 0:
            return 0, self.value[0x4C]
        i = (k - 1) % len(seq)
        if t == 0.0:   # the last conversion finished in the previous pass through the sequence
            last_start = self.lazy_start + full * per_seq - (samples[i] + bits) * per_adc
        channel = seq[i]
        volts = board.analog_volts(channel, CHANNEL_PINS.get(channel), last_start + samples[i] * per_adc)
        full_scale = (1 << bits) - 1
        code = min(max(round(volts / board.vref_volts * full_scale), 0), full_scale)
        if self.value[0x08] >> 11 & 1:
            code <<= 16 - bits
        return k, code

    def read_SR(self) -> int:
        if self.lazy_start is not None:
            k, _ = self._lazy_state()
            if k > self.lazy_read:
                self.value[0x00] |= 1 << 1
        elif self.cache_sr:
            self._cache_sr()
        return self.value[0x00]

    def _cache_sr(self) -> None:
        """Hand SR to the C read cache: outside the on-paper continuous stream (whose EOC runs with
        time) only Python changes it, at an event (which ends the CPU run, and with it the cache's
        generation), an access to the ADC (which the cache forgets the block at) or an RCC write
        (forget_cached_sr); until the conversion under way ends, SR reads as now."""
        wires = self.board.wires
        wires.rc_addr[RC_SLOT] = self.base - 0x4000_0000
        done = self.done_event
        wires.rc_value[RC_SLOT][0] = self.value[0x00]
        wires.rc_until[RC_SLOT][0] = (done.cycle if done is not None and done.alive and done.cycle > self.board.cycles
                                      else NO_EXPIRY)
        for stage in range(1, RC_STAGES):
            wires.rc_until[RC_SLOT][stage] = 0
        wires.rc_gen[RC_SLOT] = wires.gen

    def forget_cached_sr(self) -> None:
        wires = self.board.wires
        wires.rc_gen[RC_SLOT] = wires.gen - 1

    def _convert(self) -> None:
        """One conversion: a single event at its end, the voltage taken as it was at the end of the
        sampling phase (the inputs keep their last change's cycle, so this is exact)."""
        board = self.board
        channel = self._sequence()[self.position]
        adcclk = self.common.adcclk_hz()
        per_adc = board.rcc.tree.hclk_hz / adcclk
        sample = self._sample_cycles(channel)
        bits = RES_BITS[self.value[0x04] >> 24 & 3]
        now = board.cycles
        self._sampling = (channel, bits, now + round(sample * per_adc))
        self.done_event = board.events.schedule(now + round((sample + bits) * per_adc), self._done)

    def _sample(self, channel: int, bits: int, at_cycle: float) -> None:
        volts = self.board.analog_volts(channel, CHANNEL_PINS.get(channel), at_cycle)
        vref = self.board.vref_volts
        full = (1 << bits) - 1
        self.sampled_code = min(max(round(volts / vref * full), 0), full)

    def _done(self) -> None:
        self._sample(*self._sampling)
        self.conversions += 1
        code = self.sampled_code
        bits = RES_BITS[self.value[0x04] >> 24 & 3]
        if self.value[0x08] >> 11 & 1:   # ALIGN left
            code <<= 16 - bits
        sr = self.value[0x00]
        if sr >> 1 & 1 and (self.value[0x08] >> 10 & 1 or self.value[0x08] >> 8 & 1):
            sr |= 1 << 5                 # OVR: EOC still set (EOCS or DMA)
        self.value[0x4C] = code
        seq = self._sequence()
        last = self.position + 1 >= len(seq)
        if last or self.value[0x08] >> 10 & 1:
            sr |= 1 << 1                 # EOC
        self.value[0x00] = sr
        self._irq()
        if self.value[0x08] & CR2_DMA and (self.value[0x08] & CR2_DDS or not self.dma_ended):
            # each conversion's EOC is a request to DMA2 (stream 0 or 4, channel 0), whose DR read clears
            # it; with DDS = 0 the requests end once a stream stopped taking them (its last transfer)
            if not self.board.dma_request("ADC1"):
                self.dma_ended = True
        if not last:
            self.position += 1
            self._convert()
        elif self.value[0x08] >> 1 & 1 and self.value[0x08] & 1:   # CONT
            self.position = 0
            self._convert()
        else:
            self.value[0x00] &= ~(1 << 4)

    def _irq(self) -> None:
        sr, cr1 = self.value[0x00], self.value[0x04]
        self.board.nvic.set_level(ADC_IRQ, bool(sr >> 1 & 1 and cr1 >> 5 & 1) or bool(sr >> 5 & 1 and cr1 >> 26 & 1)
                                  or bool(sr >> 2 & 1 and cr1 >> 7 & 1))

    def _stop(self) -> None:
        if self.lazy_start is not None:
            _, self.value[0x4C] = self._lazy_state()
            self.lazy_start = None
        for e in (self.sample_event, self.done_event):
            if e is not None:
                e.cancel()
        self.value[0x00] &= ~(1 << 4)

    def read_DR(self) -> int:
        if self.lazy_start is not None:
            k, code = self._lazy_state()
            self.lazy_read = k
            self.value[0x4C] = code
        self.value[0x00] &= ~(1 << 1)    # reading DR clears EOC
        self._irq()
        return self.value[0x4C]

    def write_DR(self, value: int) -> None:
        pass

    def write_SR(self, value: int) -> None:   # rc_w0
        self.value[0x00] &= value | ~0x3F
        self._irq()

    def write_CR1(self, value: int) -> None:
        if self.lazy_start is not None and value >> 5 & 1:
            self.board.rules.violate(RuleId.UNMODELLED, "ADC1_CR1.EOCIE set while a continuous conversion runs: "
                                     "takes effect at the next SWSTART in the model")
        self.value[0x04] = value
        if value & (1 << 6 | 1 << 10 | 1 << 11 | 1 << 12 | 1 << 22 | 1 << 23):
            self.board.rules.violate(RuleId.UNMODELLED, f"ADC1_CR1 = {value:#x} at PC {self.board.pc_hex()}: the analog "
                                     "watchdog (AWDEN, JAWDEN, AWDIE), JAUTO and discontinuous mode (DISCEN, JDISCEN) "
                                     "are not modelled")
        self._irq()

    def write_CR2(self, value: int) -> None:
        old = self.value[0x08]
        self.value[0x08] = value & ~(1 << 30 | 1 << 22)
        if value & 1 and not old & 1:
            self.adon_cycle = self.board.cycles
        if not value & 1 and old & 1:
            self._stop()
            self.adon_cycle = None
        elif self.lazy_start is not None and not value >> 1 & 1:
            self._stop()   # CONT cleared: the stream ends (the conversion under way is dropped)
        if value & CR2_DMA and not old & CR2_DMA:
            self.dma_ended = False
        if value & 1 and value >> 20 & 3:
            self.board.rules.violate(RuleId.UNMODELLED, f"ADC1_CR2.JEXTEN = {value >> 20 & 3} at PC "
                                     f"{self.board.pc_hex()}: external triggers of the injected group are not "
                                     "modelled (JSWSTART is)")
        if value >> 22 & 1:
            self._start_injected()
        if value & 1 and value >> 28 & 3 and EXTSEL[value >> 24 & 15] not in MODELLED_TRIGGERS:
            # looked at with ADON (HAL_ADC_Init passes through other EXTSEL values on its way)
            self.board.rules.violate(RuleId.UNMODELLED, f"ADC1_CR2.EXTSEL = {value >> 24 & 15} "
                                     f"({EXTSEL[value >> 24 & 15]}) at PC {self.board.pc_hex()}: this external "
                                     f"trigger is not modelled (only {', '.join(sorted(MODELLED_TRIGGERS))})")
        if value >> 30 & 1:
            self._start()

    # -- the injected group (RM0390 13.3.8): JSQR, JDRx, JOFRx, JEOC --

    def _injected_sequence(self) -> list[int]:
        jsqr = self.value[0x38]
        length = (jsqr >> 20 & 3) + 1
        return [(jsqr >> 5 * i) & 31 for i in range(4 - length, 4)]   # JSQ(4-JL)..JSQ4

    def _start_injected(self) -> None:
        """JSWSTART: the injected channels one after the other, each into JDRx less its JOFRx, JEOC at
        the end (with JEOCIE the ADC interrupt). The model converts them beside a regular conversion
        under way instead of suspending it."""
        board = self.board
        if not self.value[0x08] & 1:
            board.rules.violate(RuleId.USAGE, f"ADC1_CR2.JSWSTART with ADON = 0 at PC {board.pc_hex()}: ignored")
            return
        self.value[0x00] |= 1 << 3    # JSTRT
        per_adc = board.rcc.tree.hclk_hz / self.common.adcclk_hz()
        bits = RES_BITS[self.value[0x04] >> 24 & 3]
        at = float(board.cycles)
        results = []
        for rank, channel in enumerate(self._injected_sequence()):
            sample_at = at + self._sample_cycles(channel) * per_adc
            at = sample_at + bits * per_adc
            results.append((rank, channel, sample_at))
        self.injected_event = board.events.schedule(round(at), lambda: self._injected_done(results, bits))

    def _injected_done(self, results: list[tuple[int, int, float]], bits: int) -> None:
        full = (1 << bits) - 1
        for rank, channel, sample_at in results:
            volts = self.board.analog_volts(channel, CHANNEL_PINS.get(channel), sample_at)
            code = min(max(round(volts / self.board.vref_volts * full), 0), full) - (self.value[0x14 + 4 * rank] & 0xFFF)
            if self.value[0x08] >> 11 & 1:
                code <<= 15 - bits                        # left: the sign in bit 15 (RM0390 13.8)
            self.value[0x3C + 4 * rank] = code & 0xFFFF   # negative when the offset is larger: sign-extended
        self.value[0x00] |= 1 << 2    # JEOC
        self._irq()

    def write_JDR1(self, value: int) -> None:
        pass   # read-only

    write_JDR2 = write_JDR3 = write_JDR4 = write_JDR1

    def external_trigger(self, source: str) -> None:
        """A trigger event (a timer's TRGO pulse): starts the regular group if EXTEN selects it (any edge:
        TRGO is a pulse, so rising, falling and both each start one conversion sequence)."""
        cr2 = self.value[0x08]
        if cr2 >> 28 & 3 and cr2 & 1 and EXTSEL[cr2 >> 24 & 15] == source and not (
                self.done_event is not None and self.done_event.alive):   # a trigger mid-conversion is ignored
            self._start()


# DAC_CR.TSELx -> the channel's trigger (RM0390 14.5.1); 7 is the software trigger.
DAC_IRQ = 54   # TIM6_DAC: the DAC's underrun shares TIM6's line
DAC_TSEL = ("TIM6", "TIM8", "TIM7", "TIM5", "TIM2", "TIM4", "EXTI9", "SWTRIG")
MODELLED_DAC_TRIGGERS = frozenset(("TIM6", "TIM7", "TIM5", "TIM2", "TIM4", "SWTRIG"))


class DAC(Peripheral):
    name = "DAC"
    clock = ("APB1ENR", 29)
    regs = (Reg(0x00, "CR"), Reg(0x04, "SWTRIGR"), Reg(0x08, "DHR12R1"), Reg(0x0C, "DHR12L1"), Reg(0x10, "DHR8R1"),
            Reg(0x14, "DHR12R2"), Reg(0x18, "DHR12L2"), Reg(0x1C, "DHR8R2"), Reg(0x20, "DHR12RD"),
            Reg(0x24, "DHR12LD"), Reg(0x28, "DHR8RD"), Reg(0x2C, "DOR1"), Reg(0x30, "DOR2"), Reg(0x34, "SR"))

    def __init__(self, board, base: int) -> None:   # type: ignore[no-untyped-def]
        super().__init__(board, base)
        self.dhr = [0, 0]
        self.writes = 0
        self.dma_waiting = [False, False]   # a DMA request out, its DHR write not come yet

    def write_SR(self, value: int) -> None:   # DMAUDRx: rc_w1
        self.value[0x34] &= ~(value & (1 << 13 | 1 << 29))

    def volts(self, channel: int) -> float:
        """The channel's output pin voltage (0 V while the channel is off)."""
        if not self.value[0x00] >> (16 * channel) & 1:
            return 0.0
        return self.value[0x2C + 4 * channel] / 4095.0 * self.board.vref_volts

    def _held(self, channel: int, code: int) -> None:
        self.dhr[channel] = code & 0xFFF
        self.dma_waiting[channel] = False
        self.writes += 1
        if not self.value[0x00] >> (16 * channel + 2) & 1:   # TEN = 0: DOR follows DHR
            self.value[0x2C + 4 * channel] = self.dhr[channel]
        self.board.dac_written(channel)

    def write_CR(self, value: int) -> None:
        self.value[0x00] = value & 0x3FFF_3FFF
        if value & (1 << 6 | 1 << 7 | 1 << 22 | 1 << 23):
            self.board.rules.violate(RuleId.UNMODELLED, f"DAC_CR = {value:#x} at PC {self.board.pc_hex()}: wave "
                                     "generation (WAVEx, noise and triangle) is not modelled")
        for ch in (0, 1):
            cr = self.value[0x00] >> 16 * ch
            if cr >> 2 & 1 and DAC_TSEL[cr >> 3 & 7] not in MODELLED_DAC_TRIGGERS:
                self.board.rules.violate(RuleId.UNMODELLED, f"DAC channel {ch + 1}: trigger TSEL{ch + 1} = "
                                         f"{cr >> 3 & 7} ({DAC_TSEL[cr >> 3 & 7]}) is not modelled (only the "
                                         "timers' TRGO and the software trigger)")
        self.board.dac_written(0)

    def timer_trigger(self, timer: str) -> None:
        """A timer's TRGO: each channel with TEN and TSEL selecting it loads DOR from DHR, and with
        DMAENx asks the DMA for the next value (RM0390 14.3.8: the request follows the transfer)."""
        for ch in (0, 1):
            cr = self.value[0x00] >> 16 * ch
            if cr & 1 and cr >> 2 & 1 and DAC_TSEL[cr >> 3 & 7] == timer:
                self.value[0x2C + 4 * ch] = self.dhr[ch]
                self.board.dac_written(ch)
                if cr >> 12 & 1:
                    if self.dma_waiting[ch]:
                        # the last request not served before this trigger: DMA underrun (RM0390 14.3.9)
                        self.value[0x34] |= 1 << (13 + 16 * ch)
                        if cr >> 13 & 1:
                            self.board.nvic.pend(16 + DAC_IRQ)
                    self.dma_waiting[ch] = True
                    self.board.dma_request(f"DAC{ch + 1}")

    def write_SWTRIGR(self, value: int) -> None:
        for ch in (0, 1):
            if value >> ch & 1:
                self.value[0x2C + 4 * ch] = self.dhr[ch]
        self.board.dac_written(0)

    def write_DHR12R1(self, value: int) -> None:
        self.value[0x08] = value & 0xFFF
        self._held(0, value)

    def write_DHR12L1(self, value: int) -> None:
        self.value[0x0C] = value & 0xFFF0
        self._held(0, value >> 4)

    def write_DHR8R1(self, value: int) -> None:
        self.value[0x10] = value & 0xFF
        self._held(0, (value & 0xFF) << 4)

    def write_DHR12R2(self, value: int) -> None:
        self.value[0x14] = value & 0xFFF
        self._held(1, value)

    def write_DHR12L2(self, value: int) -> None:
        self.value[0x18] = value & 0xFFF0
        self._held(1, value >> 4)

    def write_DHR8R2(self, value: int) -> None:
        self.value[0x1C] = value & 0xFF
        self._held(1, (value & 0xFF) << 4)

    def write_DHR12RD(self, value: int) -> None:
        self.value[0x20] = value & 0x0FFF_0FFF
        self._held(0, value)
        self._held(1, value >> 16)

    def write_DOR1(self, value: int) -> None:
        pass

    def write_DOR2(self, value: int) -> None:
        pass
