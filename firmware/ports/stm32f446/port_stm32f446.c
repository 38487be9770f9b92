/* STM32F446 port: register-level drivers behind app/port.h.
 *
 * Clock: HSI 16 MHz -> PLL 168 MHz (scale 1, 5 flash wait states), APB1 42 MHz, APB2 84 MHz.
 * TIM3 encoder mode x4 on PA6/PA7 (16-bit counter, the app unwraps it), ADC1 continuous on PA0,
 * DAC1 on PA4, PA12 open drain (active-low trigger, the bench pulls it up), USART2 115200 8N1
 * on PA2/PA3 with RX and TX interrupts, TIM6 update interrupt at 100 Hz for the MPC task.
 * Compute time from the DWT cycle counter.
 */
#include "port_stm32f446.h"

#include "mpc_params.h"
#include "port.h"
#include "stm32f446.h"

/* What this port's peripherals can be, checked against the design's sensor config. */
#if MPC_ENCODER_COUNTER_BITS != 16
#error "sensors.encoder_counter_bits: this port counts with TIM3, a 16-bit timer (a 32-bit design needs TIM2/TIM5)"
#endif
#if MPC_ADC_BITS != 12 || MPC_DAC_BITS != 12
#error "sensors.adc_bits / dac_bits: this port runs ADC1 and DAC1 at 12 bits"
#endif

#define TX_BYTES 1024u

static volatile uint32_t tx_head, tx_tail;
static char tx_buf[TX_BYTES];
static volatile uint32_t rx_len;
static volatile int rx_overrun;   /* a byte of the current line was lost (ORE) */
static char rx_buf[STM32_LINE_BYTES];
static volatile int line_ready;
static char line_buf[STM32_LINE_BYTES];

static void clock_init(void)
{
    RCC_APB1ENR |= 1u << 28;                         /* PWREN */
    PWR_CR = (PWR_CR & ~(3u << 14)) | (3u << 14);    /* VOS scale 1 */
    FLASH_ACR = (1u << 8) | (1u << 9) | (1u << 10) | 5u;   /* prefetch, I/D cache, 5 WS */
    /* PLL from HSI: M = 16 (1 MHz), N = 336, P = 2 -> 168 MHz, Q = 7, R = 2 (unused, kept valid). */
    RCC_PLLCFGR = 16u | (336u << 6) | (0u << 16) | (7u << 24) | (2u << 28);
    RCC_CR |= 1u << 24;                              /* PLLON */
    while ((RCC_CR & (1u << 25)) == 0u) {
    }
    /* Bus prescalers first (AHB /1, APB1 /4 = 42 MHz, APB2 /2 = 84 MHz), then switch to the PLL. */
    RCC_CFGR = (RCC_CFGR & ~0xFCF0u) | (5u << 10) | (4u << 13);
    RCC_CFGR = (RCC_CFGR & ~3u) | 2u;
    while (((RCC_CFGR >> 2) & 3u) != 2u) {
    }
}

static void gpio_mode(uint32_t pin, uint32_t mode)
{
    GPIOA_MODER = (GPIOA_MODER & ~(3u << (2u * pin))) | (mode << (2u * pin));
}

static void gpio_af(uint32_t pin, uint32_t af)
{
    gpio_mode(pin, 2u);
    GPIOA_AFRL = (GPIOA_AFRL & ~(0xFu << (4u * pin))) | (af << (4u * pin));
}

void stm32_port_init(void)
{
    clock_init();
    RCC_AHB1ENR |= 1u << 0;                               /* GPIOA */
    RCC_APB1ENR |= (1u << 1) | (1u << 4) | (1u << 17) | (1u << 29);   /* TIM3, TIM6, USART2, DAC */
    RCC_APB2ENR |= 1u << 8;                               /* ADC1 */

    /* Cycle counter for the compute time. */
    DEMCR |= 1u << 24;
    DWT_CYCCNT = 0u;
    DWT_CTRL |= 1u;

    /* PA12: open drain output, released (the bench's pull-up holds it high). */
    GPIOA_BSRR = 1u << 12;
    GPIOA_OTYPER |= 1u << 12;
    gpio_mode(12u, 1u);

    /* TIM3 encoder mode 3 (both edges of both channels: 4 events per line), filter 4 samples. */
    gpio_af(6u, 2u);
    gpio_af(7u, 2u);
    TIM3_CCMR1 = 1u | (3u << 4) | (1u << 8) | (3u << 12);
    TIM3_CCER = 0u;
    TIM3_SMCR = 3u;
    TIM3_ARR = 0xFFFFu;
    TIM3_CR1 = 1u;

    /* ADC1: PA0 analog, 12 bit, 84-cycle sampling, continuous conversion of IN0. */
    gpio_mode(0u, 3u);
    ADC_CCR = (ADC_CCR & ~(3u << 16)) | (1u << 16);      /* ADCCLK = APB2 / 4 = 21 MHz */
    ADC1_SMPR2 = 4u;
    ADC1_SQR1 = 0u;
    ADC1_SQR3 = 0u;
    ADC1_CR1 = 0u;
    ADC1_CR2 = (1u << 0) | (1u << 1);                     /* ADON, CONT */
    for (volatile uint32_t i = 0; i < 1000u; ++i) {      /* t_STAB (3 us) before the first start */
    }
    ADC1_CR2 |= 1u << 30;                                 /* SWSTART */

    /* DAC1 on PA4. */
    gpio_mode(4u, 3u);
    DAC_CR = 1u;

    /* USART2: 115200 8N1 (BRR = 42 MHz / 115200), RX interrupt; TX interrupt while sending. */
    gpio_af(2u, 7u);
    gpio_af(3u, 7u);
    USART2_BRR = (APB1_HZ + 57600u) / 115200u;
    USART2_CR1 = (1u << 13) | (1u << 5) | (1u << 3) | (1u << 2);
    /* USART2 above the task: a received byte must be taken within one character time (87 us),
     * and a constrained tick can take longer than that. */
    NVIC_IPR8(IRQ_USART2) = 0x40u;
    NVIC_IPR8(IRQ_TIM6_DAC) = 0x80u;
    NVIC_ISER(IRQ_USART2 / 32u) = 1u << (IRQ_USART2 % 32u);

    /* TIM6: 84 MHz / 8400 = 10 kHz, / 100 = 100 Hz update interrupt; started by the app. */
    TIM6_PSC = 8400u - 1u;
    TIM6_ARR = 100u - 1u;
    TIM6_EGR = 1u;          /* load the prescaler now */
    TIM6_SR = 0u;
    TIM6_DIER = 1u;
    NVIC_ISER(IRQ_TIM6_DAC / 32u) = 1u << (IRQ_TIM6_DAC % 32u);
}

void stm32_task_irq_mask(int masked)
{
    if (masked) {
        NVIC_ICER(IRQ_TIM6_DAC / 32u) = 1u << (IRQ_TIM6_DAC % 32u);
        __asm volatile("dsb\n isb" ::: "memory");
    } else {
        NVIC_ISER(IRQ_TIM6_DAC / 32u) = 1u << (IRQ_TIM6_DAC % 32u);
    }
}

int stm32_task_tick_pending(void)
{
    if (TIM6_SR & 1u) {
        TIM6_SR = 0u;
        return 1;
    }
    return 0;
}

const char *stm32_take_line(void)
{
    return line_ready ? line_buf : 0;
}

void stm32_line_done(void)
{
    line_ready = 0;
}

void USART2_IRQHandler(void)
{
    const uint32_t sr = USART2_SR;
    if (sr & USART_SR_RXNE) {
        const char ch = (char)(USART2_DR & 0xFFu);
        if (ch == '\r' || ch == '\n') {
            if (rx_overrun) {
                rx_overrun = 0;                   /* the corrupt line is dropped */
            } else if (rx_len > 0u && !line_ready) {     /* a line typed while one is pending is dropped */
                for (uint32_t i = 0; i < rx_len; ++i) {
                    line_buf[i] = rx_buf[i];
                }
                line_buf[rx_len] = '\0';
                line_ready = 1;
            }
            rx_len = 0u;
        } else if (rx_len + 1u < STM32_LINE_BYTES) {
            rx_buf[rx_len++] = ch;
        }
    } else if (sr & USART_SR_ORE) {
        (void)USART2_DR;
    }
    if (sr & USART_SR_ORE) {
        /* Overrun: the byte after the one in DR was lost, so the line being typed is corrupt
         * and is dropped at its end. ORE raises this interrupt too (RXNEIE) and is cleared only
         * by the SR read above followed by a DR read (RM0390, USART_SR), also when RXNE is 0:
         * without that read the interrupt would re-enter forever and starve the task. */
        rx_overrun = 1;
    }
    if ((sr & USART_SR_TXE) && (USART2_CR1 & (1u << 7))) {   /* TXE with TXEIE */
        if (tx_tail != tx_head) {
            USART2_DR = (uint32_t)(unsigned char)tx_buf[tx_tail];
            tx_tail = (tx_tail + 1u) % TX_BYTES;
        } else {
            USART2_CR1 &= ~(1u << 7);
        }
    }
}

/* --- port.h --- */

uint32_t port_encoder_count(void *ctx) { (void)ctx; return TIM3_CNT & 0xFFFFu; }
uint32_t port_adc_code(void *ctx) { (void)ctx; return ADC1_DR & 0xFFFu; }
void port_dac_write(void *ctx, uint32_t code) { (void)ctx; DAC_DHR12R1 = code & 0xFFFu; }
uint32_t port_cycles(void *ctx) { (void)ctx; return DWT_CYCCNT; }
uint32_t port_cycles_per_second(void *ctx) { (void)ctx; return SYSCLK_HZ; }

void port_trigger_drive_low(void *ctx, int low)
{
    (void)ctx;
    GPIOA_BSRR = low ? (1u << (12u + 16u)) : (1u << 12);
}

void port_task_timer_enable(void *ctx, int on)
{
    (void)ctx;
    if (on) {
        TIM6_CNT = 0u;       /* first tick one period after `MPC start` */
        TIM6_SR = 0u;
        TIM6_CR1 = 1u;
    } else {
        TIM6_CR1 = 0u;
        TIM6_SR = 0u;
    }
}

void port_serial_write(void *ctx, const char *text, uint32_t length)
{
    (void)ctx;
    for (uint32_t i = 0; i < length; ++i) {
        const uint32_t next = (tx_head + 1u) % TX_BYTES;
        if (next == tx_tail) {
            break;           /* full: drop the rest rather than block the task */
        }
        tx_buf[tx_head] = text[i];
        tx_head = next;
    }
    USART2_CR1 |= 1u << 7;   /* TXEIE */
}
