/* hilbench f446: the hot per-block hook of the emulated STM32F446, in C, registered through
 * unicorn's C API (the Python board keeps everything else).
 *
 * Before every translation block: the NOCP check while CPACR has the FPU off, the check that a
 * pending exception may now preempt (PRIMASK, BASEPRI and FAULTMASK read from the CPU; unicorn
 * ends a block after each MSR and CPS, so a lowered mask lets the exception in at the next
 * instruction), then the block's instruction count onto the cycle clock and the stop at the
 * deadline. Stopping "before" a block writes its start back to PC: none of it has run.
 */
#include <stdint.h>
#include <string.h>
#include <unicorn/unicorn.h>

enum { STOP_NONE = 0, STOP_DEADLINE = 1, STOP_EXCEPTION = 2, STOP_SLEEP = 3, STOP_NOCP = 4 };

#define CACHE_SLOTS 16384u   /* power of two */

typedef struct {
    uint32_t addr;     /* block start | 1 when used */
    uint16_t size;
    uint16_t count;    /* instructions */
    int16_t fp_at;     /* offset of the first FP instruction, -1: none */
    uint16_t wfi;      /* the block ends with WFI or WFE */
} block_info;

typedef struct {
    uint64_t cycles;
    uint64_t deadline;
    int32_t check_irq;      /* a pending exception outranks the active ones: check the masks */
    int32_t wait_group;     /* its group priority */
    int32_t active_prio;    /* the active exceptions' priority (256: thread mode) */
    uint32_t group_mask;    /* PRIGROUP: the bits of a priority that are its group */
    int32_t stop;
    int32_t last_wfi;
    int32_t fp_off;
    uint32_t fault_pc;
    uint64_t blocks;
    block_info cache[CACHE_SLOTS];
} hb_state;

static void decode(uc_engine *uc, uint64_t address, uint32_t size, block_info *b)
{
    uint8_t code[4096];
    uint32_t n = size < sizeof code ? size : (uint32_t)sizeof code;
    b->addr = (uint32_t)address | 1u;
    b->size = (uint16_t)size;
    b->count = 0;
    b->fp_at = -1;
    b->wfi = 0;
    if (uc_mem_read(uc, address, code, n) != UC_ERR_OK) {
        b->count = (uint16_t)(size / 2u);
        return;
    }
    uint32_t i = 0;
    uint16_t hw = 0;
    while (i + 1u < n) {
        hw = (uint16_t)(code[i] | code[i + 1] << 8);
        const uint32_t top = hw >> 11;
        if (top == 0x1Du || top == 0x1Eu || top == 0x1Fu) {
            if (b->fp_at < 0 && i + 3u < n && (hw & 0xEC00u) == 0xEC00u) {
                const uint16_t hw2 = (uint16_t)(code[i + 2] | code[i + 3] << 8);
                if (((hw2 >> 9) & 7u) == 5u) {
                    b->fp_at = (int16_t)i;
                }
            }
            i += 4u;
        } else {
            i += 2u;
        }
        b->count++;
    }
    b->wfi = (hw == 0xBF30u || hw == 0xBF20u);
}

static void stop_before(uc_engine *uc, hb_state *st, uint64_t address, int why)
{
    uint32_t pc = (uint32_t)address | 1u;
    uc_reg_write(uc, UC_ARM_REG_PC, &pc);
    st->stop = why;
    uc_emu_stop(uc);
}

static void on_block(uc_engine *uc, uint64_t address, uint32_t size, void *user)
{
    hb_state *st = (hb_state *)user;
    block_info *b = &st->cache[((uint32_t)address >> 1) & (CACHE_SLOTS - 1u)];
    if (b->addr != ((uint32_t)address | 1u) || b->size != size) {
        decode(uc, address, size, b);
    }
    if (st->fp_off && b->fp_at >= 0) {
        st->fault_pc = (uint32_t)address + (uint32_t)b->fp_at;
        stop_before(uc, st, address, STOP_NOCP);
        return;
    }
    if (st->check_irq) {
        uint32_t primask = 0, basepri = 0, faultmask = 0;
        uc_reg_read(uc, UC_ARM_REG_PRIMASK, &primask);
        uc_reg_read(uc, UC_ARM_REG_BASEPRI, &basepri);
        uc_reg_read(uc, UC_ARM_REG_FAULTMASK, &faultmask);
        int32_t prio = st->active_prio;
        if ((basepri & 0xF0u) && (int32_t)(basepri & st->group_mask & 0xF0u) < prio) {
            prio = (int32_t)(basepri & st->group_mask & 0xF0u);
        }
        if ((primask & 1u) && prio > 0) {
            prio = 0;
        }
        if ((faultmask & 1u) && prio > -1) {
            prio = -1;
        }
        if (st->wait_group < prio) {
            stop_before(uc, st, address, STOP_EXCEPTION);
            return;
        }
    }
    st->cycles += b->count;
    st->blocks++;
    st->last_wfi = b->wfi;
    if (st->cycles >= st->deadline) {
        st->stop = STOP_DEADLINE;
        uc_emu_stop(uc);
    }
}

size_t hb_state_size(void) { return sizeof(hb_state); }

int hb_attach(uc_engine *uc, hb_state *st)
{
    uc_hook hook;
    memset(st->cache, 0, sizeof st->cache);
    return (int)uc_hook_add(uc, &hook, UC_HOOK_BLOCK, (void *)on_block, st, 1, 0);
}
