/* HAL + FreeRTOS port: app/port.h on ST's HAL, the MPC task as a FreeRTOS software timer.
 *
 * Every call into the app (the 100 Hz tick and the console commands) runs in the kernel's timer
 * service task: the tick is the timer's callback, and a line completed by the USART2 receive
 * interrupt is handed over with xTimerPendFunctionCallFromISR. So a command never interleaves
 * with a tick, and no lock is needed around the app's state.
 *
 * Console: HAL_UART_Receive_IT one byte at a time (re-armed in the callbacks; after an overrun
 * or framing error HAL aborts the reception, HAL_UART_ErrorCallback re-arms it and drops the
 * line), HAL_UART_Transmit_IT from a ring buffer that never blocks the task.
 */
#include "FreeRTOS.h"
#include "task.h"
#include "timers.h"

#include "hal_app.h"
#include "mpc_app.h"
#include "port.h"

#if MPC_ENCODER_COUNTER_BITS != 16
#error "sensors.encoder_counter_bits: this port counts with TIM3, a 16-bit timer"
#endif
#if MPC_ADC_BITS != 12 || MPC_DAC_BITS != 12
#error "sensors.adc_bits / dac_bits: this port runs ADC1 and DAC channel 1 at 12 bits"
#endif

#define TASK_PERIOD_MS 10u     /* 100 Hz */
#define ADC_TIMEOUT_MS 2u
#define TX_BYTES 1024u

static mpc_app_t app;
static TimerHandle_t task_timer;

static uint8_t rx_byte;
static char rx_buf[HAL_APP_LINE_BYTES];
static uint32_t rx_len;
static int rx_error;                 /* a byte of the current line was lost: drop the line */
static char line_buf[HAL_APP_LINE_BYTES];
static volatile int line_pending;    /* line_buf is waiting for the timer service task */

static char tx_buf[TX_BYTES];
static volatile uint32_t tx_head, tx_tail;   /* the ring: [tail, head) waits to be sent */
static volatile uint32_t tx_sending;         /* bytes from tail handed to HAL_UART_Transmit_IT */

static void mpc_timer_callback(TimerHandle_t timer)
{
    (void)timer;
    if (app.running) {
        (void)mpc_app_tick(&app);
    }
}

static void console_line(void *unused, uint32_t unused2)
{
    (void)unused;
    (void)unused2;
    char reply[96];
    const uint32_t n = mpc_app_console(&app, line_buf, reply, sizeof reply);
    port_serial_write(0, reply, n);
    line_pending = 0;
}

void hal_app_start(void)
{
    task_timer = xTimerCreate("mpc", pdMS_TO_TICKS(TASK_PERIOD_MS), pdTRUE, 0, mpc_timer_callback);
    if (task_timer == 0) {
        Error_Handler();
    }
    mpc_app_init(&app, 0);
    static const char banner[] = "hilbench MPC firmware (HAL + FreeRTOS), design " MPC_DESIGN_HASH "\n";
    port_serial_write(0, banner, sizeof banner - 1u);
    if (HAL_UART_Receive_IT(&huart2, &rx_byte, 1) != HAL_OK) {
        Error_Handler();
    }
}

/* --- console reception (USART2 interrupt) --- */

void HAL_UART_RxCpltCallback(UART_HandleTypeDef *huart)
{
    if (huart != &huart2) {
        return;
    }
    const char ch = (char)rx_byte;
    if (ch == '\r' || ch == '\n') {
        if (rx_error) {
            rx_error = 0;
        } else if (rx_len > 0u && !line_pending) {   /* a line typed while one is pending is dropped */
            for (uint32_t i = 0; i < rx_len; ++i) {
                line_buf[i] = rx_buf[i];
            }
            line_buf[rx_len] = '\0';
            line_pending = 1;
            BaseType_t woken = pdFALSE;
            if (xTimerPendFunctionCallFromISR(console_line, 0, 0, &woken) != pdPASS) {
                line_pending = 0;                    /* the timer queue is full: the line is lost */
            }
            portYIELD_FROM_ISR(woken);
        }
        rx_len = 0u;
    } else if (rx_len + 1u < HAL_APP_LINE_BYTES) {
        rx_buf[rx_len++] = ch;
    }
    (void)HAL_UART_Receive_IT(&huart2, &rx_byte, 1);
}

void HAL_UART_ErrorCallback(UART_HandleTypeDef *huart)
{
    if (huart != &huart2) {
        return;
    }
    /* HAL cleared the flag (overrun, framing, noise) and stopped receiving; a byte is lost. */
    rx_error = 1;
    (void)HAL_UART_Receive_IT(&huart2, &rx_byte, 1);
}

/* --- console transmission --- */

/* Hand the next contiguous part of the ring to the UART (with the ring's owner excluded:
 * the transmit-complete interrupt, or a task in a critical section). */
static void tx_kick(void)
{
    if (tx_sending != 0u || tx_tail == tx_head) {
        return;
    }
    const uint32_t end = tx_head > tx_tail ? tx_head : TX_BYTES;
    const uint32_t n = end - tx_tail;
    if (HAL_UART_Transmit_IT(&huart2, (const uint8_t *)&tx_buf[tx_tail], (uint16_t)n) == HAL_OK) {
        tx_sending = n;
    }
}

void HAL_UART_TxCpltCallback(UART_HandleTypeDef *huart)
{
    if (huart != &huart2) {
        return;
    }
    tx_tail = (tx_tail + tx_sending) % TX_BYTES;
    tx_sending = 0u;
    tx_kick();
}

void port_serial_write(void *ctx, const char *text, uint32_t length)
{
    (void)ctx;
    /* USART2's priority (5) is masked by the kernel's critical section (BASEPRI). */
    taskENTER_CRITICAL();
    for (uint32_t i = 0; i < length; ++i) {
        const uint32_t next = (tx_head + 1u) % TX_BYTES;
        if (next == tx_tail) {
            break;           /* full: drop the rest rather than block the task */
        }
        tx_buf[tx_head] = text[i];
        tx_head = next;
    }
    tx_kick();
    taskEXIT_CRITICAL();
}

/* --- the rest of port.h --- */

uint32_t port_encoder_count(void *ctx)
{
    (void)ctx;
    return __HAL_TIM_GET_COUNTER(&htim3) & 0xFFFFu;
}

uint32_t port_adc_code(void *ctx)
{
    (void)ctx;
    /* One conversion per tick, polled (84 + 12 ADC clocks at 21 MHz: about 4.6 us); after a
     * timeout DR still holds the last conversion. */
    (void)HAL_ADC_Start(&hadc1);
    (void)HAL_ADC_PollForConversion(&hadc1, ADC_TIMEOUT_MS);
    return HAL_ADC_GetValue(&hadc1) & 0xFFFu;
}

void port_dac_write(void *ctx, uint32_t code)
{
    (void)ctx;
    (void)HAL_DAC_SetValue(&hdac, DAC_CHANNEL_1, DAC_ALIGN_12B_R, code & 0xFFFu);
}

void port_trigger_drive_low(void *ctx, int low)
{
    (void)ctx;
    HAL_GPIO_WritePin(GPIOA, GPIO_PIN_12, low ? GPIO_PIN_RESET : GPIO_PIN_SET);
}

void port_task_timer_enable(void *ctx, int on)
{
    (void)ctx;
    /* From the timer service task itself (console_line) or before the scheduler: never block.
     * Reset (re)starts the period: the first tick is one period after `MPC start`. */
    if (on) {
        (void)xTimerReset(task_timer, 0);
    } else {
        (void)xTimerStop(task_timer, 0);
    }
}

uint32_t port_cycles(void *ctx)
{
    (void)ctx;
    return DWT->CYCCNT;
}

uint32_t port_cycles_per_second(void *ctx)
{
    (void)ctx;
    return SystemCoreClock;
}
