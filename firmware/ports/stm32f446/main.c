/* STM32F446 port: the firmware's entry point. TIM6 fires at 100 Hz and runs the MPC task in
 * its interrupt (like the lab's osTimer callback); lines typed on USART2 are handled here, in
 * thread mode, with the task interrupt masked so a command never interleaves with a tick. */
#include "mpc_app.h"
#include "port.h"
#include "port_stm32f446.h"

static mpc_app_t app;


void TIM6_DAC_IRQHandler(void)
{
    if (stm32_task_tick_pending() && app.running) {
        (void)mpc_app_tick(&app);
    }
}

int main(void)
{
    char reply[96];
    stm32_port_init();
    mpc_app_init(&app, 0);
    static const char banner[] = "hilbench MPC firmware, design " MPC_DESIGN_HASH "\n";
    port_serial_write(0, banner, sizeof banner - 1u);   /* before the task timer can run */
    for (;;) {
        /* Check and sleep with interrupts masked (PRIMASK): a line completed by the USART2
         * interrupt between the check and WFI would otherwise wait for the next interrupt,
         * maybe forever (no task tick before `MPC start`). WFI still wakes on an interrupt that
         * is pending while PRIMASK is set; its handler runs at cpsie. */
        __asm volatile("cpsid i" ::: "memory");
        const char *line = stm32_take_line();
        if (line == 0) {
            __asm volatile("dsb\n wfi" ::: "memory");
        }
        __asm volatile("cpsie i\n isb" ::: "memory");
        if (line != 0) {
            /* The task interrupt writes the TX ring and the app state too: keep it out meanwhile. */
            stm32_task_irq_mask(1);
            const uint32_t n = mpc_app_console(&app, line, reply, sizeof reply);
            port_serial_write(0, reply, n);
            stm32_task_irq_mask(0);
            stm32_line_done();
        }
    }
}
