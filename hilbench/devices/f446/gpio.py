"""f446: GPIO ports A-H (MODER OTYPER OSPEEDR PUPDR IDR ODR BSRR LCKR AFR), EXTI and SYSCFG.

A pin's level follows from its driver: the MCU's output (push-pull drives both ways, open
drain only low), else the bench side (a line the bench pulls low, or its pull-up), else the
pin's own pull-up or pull-down. EXTI sees every level change of a pin SYSCFG routes to it.

Two pins of a port may be a quadrature output (`wire_quadrature`, the serial shim's encoder
lines): their ODR bits then live in the C hook (native/f446hooks.c), which applies the BSRR
writes to them without calling Python and logs each edge for the chip at the other end.
"""

from __future__ import annotations

from hilbench.devices.f446.bus import Peripheral, Reg
from hilbench.devices.f446.platform import EXTI_LINE, IRQ

GPIO_RESET = {"GPIOA": (0xA800_0000, 0x0C00_0000, 0x6400_0000), "GPIOB": (0x0000_0280, 0x0000_00C0, 0x0000_0100),
              **{f"GPIO{p}": (0, 0, 0) for p in "CDEFGH"}}
EXTI_IRQ = {0: 6, 1: 7, 2: 8, 3: 9, 4: 10, **{n: 23 for n in range(5, 10)}, **{n: 40 for n in range(10, 16)},
            EXTI_LINE["RTC_ALARM"]: IRQ["RTC_ALARM"], EXTI_LINE["RTC_WKUP"]: IRQ["RTC_WKUP"]}


def parse_pin(name: str) -> tuple[int, int]:
    """'PA12' -> (port index 0, pin 12)."""
    return ord(name[1]) - ord("A"), int(name[2:])


class GPIO(Peripheral):
    size = 0x400

    def __init__(self, board, base: int, name: str, clock_bit: int) -> None:   # type: ignore[no-untyped-def]
        moder, ospeedr, pupdr = GPIO_RESET[name]
        self.regs = (Reg(0x00, "MODER", moder), Reg(0x04, "OTYPER"), Reg(0x08, "OSPEEDR", ospeedr),
                     Reg(0x0C, "PUPDR", pupdr), Reg(0x10, "IDR"), Reg(0x14, "ODR"), Reg(0x18, "BSRR"),
                     Reg(0x1C, "LCKR"), Reg(0x20, "AFRL"), Reg(0x24, "AFRH"))
        self.clock = ("AHB1ENR", clock_bit)
        super().__init__(board, base, name)
        self.index = ord(name[4]) - ord("A")
        self.bench_pull_up = 0       # pins the bench side pulls up
        self.bench_low = 0           # pins the bench side drives low
        self.quad_mask = 0           # the quadrature output's pins (their ODR bits are C's)
        self.edges = [0] * 16        # level changes of each pin since reset (a PWM's or a toggle's count)
        self._levels = self.levels()

    # -- the quadrature output (C fast path) --

    def wire_quadrature(self, pin_a: int, pin_b: int) -> None:
        """Make pins A and B a quadrature output whose BSRR writes and edges the C hook handles."""
        wires = self.board.wires
        self.quad_mask = 1 << pin_a | 1 << pin_b
        wires.qw_a, wires.qw_b = 1 << pin_a, 1 << pin_b
        wires.qw_odr = self.value[0x14] & self.quad_mask
        wires.qw_bsrr = self.base + 0x18 - 0x4000_0000
        self._quad_mode()

    def _quad_mode(self) -> None:
        if self.quad_mask:
            wires = self.board.wires
            pins = [n for n in range(16) if self.quad_mask >> n & 1]
            wires.qw_enabled = int(all(self.mode(n) == 1 for n in pins))

    def _quad_odr(self, odr: int) -> None:
        """A write from Python (ODR, or BSRR through the bit-band alias) that sets the quadrature pins."""
        if self.quad_mask:
            from ctypes import byref

            from hilbench.devices.f446.native import library
            library().hb_qw_set(byref(self.board.hook_state), odr & self.quad_mask)

    def odr(self) -> int:
        odr = self.value[0x14]
        if self.quad_mask:
            odr = (odr & ~self.quad_mask) | self.board.wires.qw_odr
        return odr

    def mode(self, pin: int) -> int:
        return self.value[0x00] >> 2 * pin & 3

    def af(self, pin: int) -> int:
        return self.value[0x20 if pin < 8 else 0x24] >> 4 * (pin % 8) & 15

    def mcu_drives_low(self, pin: int) -> bool:
        return self.mode(pin) == 1 and not self.odr() >> pin & 1

    def levels(self) -> int:
        v = self.value
        moder, otyper, odr, pupdr = v[0x00], v[0x04], self.odr(), v[0x0C]
        out = 0
        for pin in range(16):
            bit = 1 << pin
            mode = moder >> 2 * pin & 3
            driven = self.board.af_level(self.index, pin, self.af(pin)) if mode == 2 else None
            if driven is not None and (not otyper & bit or not driven):
                level = driven    # a peripheral's output (a timer channel) in alternate-function mode
            elif mode == 1 and (not otyper & bit or not odr & bit):
                level = bool(odr & bit)
            elif self.bench_low & bit:
                level = False
            elif self.bench_pull_up & bit:
                level = True
            else:
                level = pupdr >> 2 * pin & 3 == 1
            out |= level << pin
        return out

    def _changed(self) -> None:
        new = self.levels()
        diff, self._levels = new ^ self._levels, new
        if diff:
            self.board.pin_changed(self.index, new)
            exti = self.board.exti
            moder = self.value[0x00]
            for pin in range(16):
                if diff >> pin & 1:
                    self.edges[pin] += 1
                    exti.pin_changed(self.index, pin, bool(new >> pin & 1))
                    if moder >> 2 * pin & 3 == 2:
                        self.board.af_edge(self.index, pin, self.af(pin), bool(new >> pin & 1))

    def set_bench(self, pull_up: int | None = None, low: int | None = None) -> None:
        if pull_up is not None:
            self.bench_pull_up = pull_up
        if low is not None:
            self.bench_low = low
        self._changed()

    def read_IDR(self) -> int:
        return self._levels

    def read_BSRR(self) -> int:
        return 0

    def write_IDR(self, value: int) -> None:
        pass   # read-only

    def read_ODR(self) -> int:
        return self.odr()

    def write_ODR(self, value: int) -> None:
        self.value[0x14] = value & 0xFFFF
        self._quad_odr(value)
        self._changed()

    def write_BSRR(self, value: int) -> None:
        if self.quad_mask & (value | value >> 16):
            self._quad_odr((self.odr() & ~(value >> 16)) | (value & 0xFFFF))
        self.value[0x14] = (self.value[0x14] | (value & 0xFFFF)) & ~(value >> 16) & 0xFFFF
        self._changed()

    def sub_word_base(self, word: int) -> int:
        return 0 if word == 0x18 else self.value[word]

    def write_MODER(self, value: int) -> None:
        self.value[0x00] = value
        self.board.gpio_version += 1
        self._quad_mode()
        self._changed()

    def write_AFRL(self, value: int) -> None:
        self.value[0x20] = value
        self.board.gpio_version += 1
        self._changed()

    def write_AFRH(self, value: int) -> None:
        self.value[0x24] = value
        self.board.gpio_version += 1
        self._changed()

    def write_OTYPER(self, value: int) -> None:
        self.value[0x04] = value & 0xFFFF
        self._changed()

    def write_PUPDR(self, value: int) -> None:
        self.value[0x0C] = value
        self._changed()


class SYSCFG(Peripheral):
    name = "SYSCFG"
    clock = ("APB2ENR", 14)
    regs = (Reg(0x00, "MEMRMP"), Reg(0x04, "PMC"), Reg(0x08, "EXTICR1"), Reg(0x0C, "EXTICR2"), Reg(0x10, "EXTICR3"),
            Reg(0x14, "EXTICR4"), Reg(0x20, "CMPCR"), Reg(0x2C, "CFGR"))

    def port_of_line(self, line: int) -> int:
        return self.value[0x08 + 4 * (line // 4)] >> 4 * (line % 4) & 15


class EXTI(Peripheral):
    name = "EXTI"
    regs = (Reg(0x00, "IMR"), Reg(0x04, "EMR"), Reg(0x08, "RTSR"), Reg(0x0C, "FTSR"), Reg(0x10, "SWIER"),
            Reg(0x14, "PR"))

    def pin_changed(self, port: int, pin: int, level: bool) -> None:
        if self.board.syscfg.port_of_line(pin) != port:
            return
        edge = self.value[0x08] if level else self.value[0x0C]
        if edge >> pin & 1:
            self._pend(1 << pin)

    def line_edge(self, line: int) -> None:
        """A peripheral's rising edge on an EXTI line (the RTC's alarm on 17, its wakeup on 22)."""
        if self.value[0x08] >> line & 1:
            self._pend(1 << line)

    def _pend(self, bits: int) -> None:
        bits &= self.value[0x00]
        if bits:
            self.value[0x14] |= bits
            self._update()

    def write_SWIER(self, value: int) -> None:
        new = value & ~self.value[0x10]
        self.value[0x10] = value & 0x7FFFFF
        self._pend(new)

    def write_PR(self, value: int) -> None:   # rc_w1
        self.value[0x14] &= ~value
        self.value[0x10] &= ~value
        self._update()

    def write_IMR(self, value: int) -> None:
        self.value[0x00] = value & 0x7FFFFF
        self._update()

    def _update(self) -> None:
        pr = self.value[0x14]
        lines: dict[int, bool] = {}
        for line, irq in EXTI_IRQ.items():
            lines[irq] = lines.get(irq, False) or bool(pr >> line & 1)
        for irq, level in lines.items():
            self.board.nvic.set_level(irq, level)
