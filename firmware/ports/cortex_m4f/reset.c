/* Cortex-M4F reset, shared by every ARM port (stm32f446, qemu): each port's startup.c keeps
 * only its vector table and fault handlers.
 *
 * The FPU is enabled (CPACR CP10/CP11 full access) in the first instructions of the reset
 * handler, in assembly, before any C runs: with -mfloat-abi=hard the compiler may use the FPU
 * in any function, and an FPU instruction with the coprocessor off is a NOCP UsageFault. Then
 * .data is copied from flash, .bss zeroed, and main() called.
 */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
extern int main(void);

void Reset_Handler(void);
void startup_c(void);

__attribute__((naked, noreturn)) void Reset_Handler(void)
{
    __asm volatile(
        "ldr r0, =0xE000ED88\n"      /* SCB->CPACR */
        "ldr r1, [r0]\n"
        "orr r1, r1, #0x00F00000\n"  /* CP10, CP11: full access */
        "str r1, [r0]\n"
        "dsb\n"
        "isb\n"
        "b startup_c\n");
}

__attribute__((noreturn, used)) void startup_c(void)
{
    uint32_t *src = &_sidata;
    for (uint32_t *dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (uint32_t *dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0u;
    }
    (void)main();
    for (;;) {
    }
}
