"""f446: the STM32F446's platform table, written once: memory map (RM0390 table 1, section 2.2)
and the interrupt numbers of the peripherals the model has (RM0390 table 38, the vector table).

Every module of the emulator takes its addresses and IRQ numbers from here (the bus names what an
access hit with F446_MAP; the board attaches each peripheral at BASE[name] with IRQ[name]).
"""

from __future__ import annotations

FLASH_BASE, FLASH_SIZE = 0x0800_0000, 512 * 1024
SRAM_BASE, SRAM_SIZE = 0x2000_0000, 128 * 1024
SYSMEM_BASE, SYSMEM_SIZE = 0x1FFF_0000, 0x1_0000
SRAM_BB, PERIPH_BB = 0x2200_0000, 0x4200_0000     # the bit-band aliases
PPB_BASE, PPB_SIZE = 0xE000_0000, 0x10_0000       # the system control space
PERIPH_BASE, PERIPH_SIZE = 0x4000_0000, 0x8_0000

# The STM32F446 memory map (RM0390 table 1), for naming what an access hit.
F446_MAP: tuple[tuple[int, int, str], ...] = (
    (0x40000000, 0x400, "TIM2"), (0x40000400, 0x400, "TIM3"), (0x40000800, 0x400, "TIM4"),
    (0x40000C00, 0x400, "TIM5"), (0x40001000, 0x400, "TIM6"), (0x40001400, 0x400, "TIM7"),
    (0x40001800, 0x400, "TIM12"), (0x40001C00, 0x400, "TIM13"), (0x40002000, 0x400, "TIM14"),
    (0x40002800, 0x400, "RTC"), (0x40002C00, 0x400, "WWDG"), (0x40003000, 0x400, "IWDG"),
    (0x40003800, 0x400, "SPI2"), (0x40003C00, 0x400, "SPI3"), (0x40004000, 0x400, "SPDIFRX"),
    (0x40004400, 0x400, "USART2"), (0x40004800, 0x400, "USART3"), (0x40004C00, 0x400, "UART4"),
    (0x40005000, 0x400, "UART5"), (0x40005400, 0x400, "I2C1"), (0x40005800, 0x400, "I2C2"),
    (0x40005C00, 0x400, "I2C3"), (0x40006000, 0x400, "FMPI2C1"), (0x40006400, 0x400, "CAN1"),
    (0x40006800, 0x400, "CAN2"), (0x40006C00, 0x400, "HDMI_CEC"), (0x40007000, 0x400, "PWR"),
    (0x40007400, 0x400, "DAC"), (0x40010000, 0x400, "TIM1"), (0x40010400, 0x400, "TIM8"),
    (0x40011000, 0x400, "USART1"), (0x40011400, 0x400, "USART6"), (0x40012000, 0x100, "ADC1"),
    (0x40012100, 0x100, "ADC2"), (0x40012200, 0x100, "ADC3"), (0x40012300, 0x100, "ADC_COMMON"),
    (0x40012C00, 0x400, "SDIO"), (0x40013000, 0x400, "SPI1"), (0x40013400, 0x400, "SPI4"),
    (0x40013800, 0x400, "SYSCFG"), (0x40013C00, 0x400, "EXTI"), (0x40014000, 0x400, "TIM9"),
    (0x40014400, 0x400, "TIM10"), (0x40014800, 0x400, "TIM11"), (0x40015800, 0x400, "SAI1"),
    (0x40015C00, 0x400, "SAI2"), (0x40020000, 0x400, "GPIOA"), (0x40020400, 0x400, "GPIOB"),
    (0x40020800, 0x400, "GPIOC"), (0x40020C00, 0x400, "GPIOD"), (0x40021000, 0x400, "GPIOE"),
    (0x40021400, 0x400, "GPIOF"), (0x40021800, 0x400, "GPIOG"), (0x40021C00, 0x400, "GPIOH"),
    (0x40023000, 0x400, "CRC"), (0x40023800, 0x400, "RCC"), (0x40023C00, 0x400, "FLASH"),
    (0x40024000, 0x1000, "BKPSRAM"), (0x40026000, 0x400, "DMA1"), (0x40026400, 0x400, "DMA2"),
    (0x40040000, 0x40000, "USB_OTG_HS"),
)


def map_name(addr: int) -> str:
    for base, size, name in F446_MAP:
        if base <= addr < base + size:
            return name
    return "reserved"


# The base address of each peripheral by name.
BASE: dict[str, int] = {name: base for base, _, name in F446_MAP}

# NVIC interrupt numbers (position in the vector table minus 16) of the modelled peripherals.
IRQ: dict[str, int] = {"TIM2": 28, "TIM3": 29, "TIM4": 30, "TIM5": 50, "TIM6": 54, "TIM7": 55,
                       "USART1": 37, "USART2": 38, "USART6": 71}
IRQ.update({"USART3": 39, "UART4": 52, "UART5": 53, "WWDG": 0, "FLASH": 4, "RTC_WKUP": 3, "RTC_ALARM": 41})

# EXTI lines wired to peripherals rather than pins (RM0390 12.2.5): the RTC alarms on 17, the
# RTC wakeup timer on 22 (16 is the PVD, 18 USB OTG FS wakeup, 21 the RTC tamper and time stamp).
EXTI_LINE: dict[str, int] = {"RTC_ALARM": 17, "RTC_WKUP": 22}

# The RCC enable bit of each peripheral added after the first ones (RM0390 6.3.10-6.3.14):
# (enable register, bit). The RTC and IWDG have none (the RTC: RCC_BDCR.RTCEN; the IWDG runs on LSI).
CLOCK: dict[str, tuple[str, int]] = {
    **{f"GPIO{p}": ("AHB1ENR", i) for i, p in enumerate("ABCDEFGH")},
    "CRC": ("AHB1ENR", 12), "WWDG": ("APB1ENR", 11), "USART3": ("APB1ENR", 18), "UART4": ("APB1ENR", 19),
    "UART5": ("APB1ENR", 20), "PWR": ("APB1ENR", 28),
}

# The low-speed oscillators (RM0390 6.2.4, 6.2.5; the datasheet's typical LSI).
LSI_HZ, LSE_HZ = 32_000, 32_768
# The DMA streams' interrupts (RM0390 table 38): DMA1 streams 0-6 are 11-17 and stream 7 is 47;
# DMA2 streams 0-4 are 56-60 and streams 5-7 are 68-70.
IRQ.update({f"DMA1_Stream{n}": 11 + n for n in range(7)})
IRQ["DMA1_Stream7"] = 47
IRQ.update({f"DMA2_Stream{n}": (56 + n if n < 5 else 63 + n) for n in range(8)})
# TIM1/TIM8: the update, capture/compare, trigger/commutation and break lines (shared with TIM9-TIM14).
IRQ.update({"TIM1_UP_TIM10": 25, "TIM1_CC": 27, "TIM1_TRG_COM_TIM11": 26, "TIM1_BRK_TIM9": 24,
            "TIM8_UP_TIM13": 44, "TIM8_CC": 46, "TIM8_TRG_COM_TIM14": 45, "TIM8_BRK_TIM12": 43})
# The DMA controllers' RCC_AHB1ENR enable bits.
DMA_CLOCK_BIT: dict[str, int] = {"DMA1": 21, "DMA2": 22}
