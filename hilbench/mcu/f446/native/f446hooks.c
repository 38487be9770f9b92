/* hilbench f446: the hot paths of the emulated STM32F446 in C, registered through unicorn's C
 * API; the Python board keeps the peripherals and everything else.
 *
 * Before every translation block (on_block): the NOCP check while CPACR has the FPU off; then,
 * if a pending exception outranks the active ones, the execution priority with PRIMASK,
 * BASEPRI and FAULTMASK read from the CPU, and the exception entry right there (unicorn ends a
 * block after each MSR and CPS, so a lowered mask lets the exception in at the next
 * instruction); then the block's instruction count onto the cycle clock and the stop at the
 * deadline. Exception entry pushes the 8-word frame (26 with the FP context when CONTROL.FPCA
 * is set: the FP registers are written at entry, which is what lazy stacking leaves in the frame
 * whenever anything looks), on MSP or PSP, with the alignment bit; a branch to EXC_RETURN
 * (F1 F9 FD E1 E9 ED) arrives as interrupt 8 (on_intr) and pops it, tail-chaining to the next
 * pending exception; SVC (interrupt 2) enters SVCall. Faults and anything else stop the CPU
 * with a code the Python board turns into the run's fault message.
 */
#include <stdint.h>
#include <string.h>
#include <unicorn/unicorn.h>

enum { STOP_NONE = 0, STOP_DEADLINE = 1, STOP_EXCEPTION = 2, STOP_SLEEP = 3, STOP_NOCP = 4, STOP_FAULT = 5 };
enum { FAULT_NONE = 0, FAULT_EXC_RETURN = 1, FAULT_STACK = 2, FAULT_SVC = 3, FAULT_INTR = 4 };

#define CACHE_SLOTS 16384u   /* power of two */
#define NUM_EXC 160
#define ENTRY_CYCLES 12
#define EXIT_CYCLES 10
#define TAILCHAIN_CYCLES 6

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
    int32_t stop;
    int32_t last_wfi;
    int32_t fp_off;
    uint32_t fault_pc;
    uint64_t blocks;
    /* exception model */
    uint32_t enabled[4];          /* IRQ bits */
    uint32_t pending[5];          /* exception-number bits */
    uint32_t levels[4];           /* IRQ lines held high */
    uint8_t priority[NUM_EXC];    /* by exception number (4..15 from SHPR, 16.. from IPR) */
    int32_t active[64];
    int32_t n_active;
    int32_t prigroup;
    uint32_t vtor;
    uint32_t scr;
    uint32_t fpccr;
    uint32_t fpcar;
    uint32_t msp_floor;           /* the MSP must not stack below this (end of .bss) */
    uint32_t sram_lo, sram_hi;
    int32_t fault;
    uint32_t fault_info[4];
    int32_t best_n, best_group, active_prio, waiting;
    uint32_t entries[NUM_EXC];
    uint64_t tail_chains;
    block_info cache[CACHE_SLOTS];
} hb_state;

static int prio_of(const hb_state *st, int n)
{
    if (n == 3) return -1;
    if (n == 2) return -2;
    return st->priority[n];
}

static int group_of(const hb_state *st, int p)
{
    if (p < 0) return p;
    return p & ~((2 << st->prigroup) - 1) & 0xFF;
}

void hb_refresh(hb_state *st)
{
    int best = -1, best_key_g = 0, best_key_p = 0;
    for (int w = 0; w < 5; ++w) {
        uint32_t bits = st->pending[w];
        while (bits) {
            const int b = __builtin_ctz(bits);
            bits &= bits - 1u;
            const int n = 32 * w + b;
            if (n >= 16 && !(st->enabled[(n - 16) >> 5] >> ((n - 16) & 31) & 1u)) continue;
            const int p = prio_of(st, n), g = group_of(st, p);
            if (best < 0 || g < best_key_g || (g == best_key_g && p < best_key_p)) {
                best = n; best_key_g = g; best_key_p = p;
            }
        }
    }
    int active = 256;
    for (int i = 0; i < st->n_active; ++i) {
        const int g = group_of(st, prio_of(st, st->active[i]));
        if (g < active) active = g;
    }
    st->best_n = best;
    st->best_group = best >= 0 ? best_key_g : 1 << 20;
    st->active_prio = active;
    st->waiting = best >= 0 && best_key_g < active;
}

static int is_active(const hb_state *st, int n)
{
    for (int i = 0; i < st->n_active; ++i) {
        if (st->active[i] == n) return 1;
    }
    return 0;
}

void hb_pend(hb_state *st, int n, int on)
{
    if (on) st->pending[n >> 5] |= 1u << (n & 31);
    else st->pending[n >> 5] &= ~(1u << (n & 31));
    hb_refresh(st);
}

void hb_set_level(hb_state *st, int irq, int level)
{
    const uint32_t bit = 1u << (irq & 31);
    if (level) {
        if (!(st->levels[irq >> 5] & bit)) {
            st->levels[irq >> 5] |= bit;
            if (!is_active(st, 16 + irq)) hb_pend(st, 16 + irq, 1);
        }
    } else {
        st->levels[irq >> 5] &= ~bit;
    }
}

int hb_execution_priority(uc_engine *uc, const hb_state *st)
{
    uint32_t primask = 0, basepri = 0, faultmask = 0;
    uc_reg_read(uc, UC_ARM_REG_PRIMASK, &primask);
    uc_reg_read(uc, UC_ARM_REG_BASEPRI, &basepri);
    uc_reg_read(uc, UC_ARM_REG_FAULTMASK, &faultmask);
    int prio = st->active_prio;
    if (basepri & 0xF0u) {
        const int g = group_of(st, (int)(basepri & 0xF0u));
        if (g < prio) prio = g;
    }
    if ((primask & 1u) && prio > 0) prio = 0;
    if ((faultmask & 1u) && prio > -1) prio = -1;
    return prio;
}

static int takeable(uc_engine *uc, const hb_state *st)
{
    return st->waiting && st->best_group < hb_execution_priority(uc, st);
}

int hb_wakes(uc_engine *uc, const hb_state *st)
{
    /* WFI wakes on an interrupt that would preempt, PRIMASK aside. */
    if (!st->waiting) return 0;
    uint32_t basepri = 0;
    uc_reg_read(uc, UC_ARM_REG_BASEPRI, &basepri);
    basepri &= 0xF0u;
    return !basepri || st->best_group < group_of(st, (int)basepri);
}

static const int basic_regs[8] = {UC_ARM_REG_R0, UC_ARM_REG_R1, UC_ARM_REG_R2, UC_ARM_REG_R3, UC_ARM_REG_R12,
                                  UC_ARM_REG_LR, UC_ARM_REG_SP, UC_ARM_REG_CONTROL};

/* Exception entry; returns the handler's address, or 0 with st->fault set. */
uint32_t hb_enter(uc_engine *uc, hb_state *st, int n, uint32_t return_addr)
{
    uint32_t v[9];
    void *ptrs[8];
    for (int i = 0; i < 8; ++i) ptrs[i] = &v[i];
    uc_reg_read_batch(uc, (int *)basic_regs, ptrs, 8);
    uc_reg_read(uc, UC_ARM_REG_XPSR, &v[8]);
    const uint32_t sp = v[6], control = v[7], xpsr = v[8];
    const int thread = st->n_active == 0;
    const int fpca = (control & 4u) != 0;
    const int on_psp = thread && (control & 2u);
    const uint32_t words = fpca ? 26u : 8u;
    const uint32_t align = (sp >> 2) & 1u;
    const uint32_t frame_sp = (sp - 4u * words) & ~4u;
    const uint32_t floor = on_psp ? st->sram_lo : st->msp_floor;
    if (frame_sp < floor || frame_sp + 4u * words > st->sram_hi || frame_sp > sp) {
        st->fault = FAULT_STACK;
        st->fault_info[0] = frame_sp; st->fault_info[1] = (uint32_t)n; st->fault_info[2] = (uint32_t)on_psp;
        st->fault_info[3] = sp;
        return 0;
    }
    uint32_t frame[26];
    const uint32_t current = st->n_active ? (uint32_t)st->active[st->n_active - 1] : 0u;
    memcpy(frame, v, 6 * sizeof(uint32_t));
    frame[6] = return_addr & ~1u;
    frame[7] = (xpsr & ~(1u << 9) & ~0x1FFu) | current | 1u << 24 | align << 9;
    if (fpca) {
        for (int i = 0; i < 16; ++i) uc_reg_read(uc, UC_ARM_REG_S0 + i, &frame[8 + i]);
        uc_reg_read(uc, UC_ARM_REG_FPSCR, &frame[24]);
        frame[25] = 0;
        if (st->fpccr >> 30 & 1u) {
            st->fpcar = (frame_sp + 32u) & ~7u;
            st->fpccr |= 1u;   /* LSPACT, as lazy stacking would leave it */
        }
    }
    uc_mem_write(uc, frame_sp, frame, 4u * words);
    uint32_t exc_return = fpca ? 0xFFFFFFE1u : 0xFFFFFFF1u;
    if (thread) exc_return |= 8u | (on_psp ? 4u : 0u);
    uc_reg_write(uc, UC_ARM_REG_SP, &frame_sp);
    uint32_t new_control = on_psp ? (control & ~6u) : (control & ~4u);   /* thread mode: SPSEL 0 swaps to MSP */
    uc_reg_write(uc, UC_ARM_REG_CONTROL, &new_control);
    uint32_t ipsr = (uint32_t)n;
    uc_reg_write(uc, UC_ARM_REG_IPSR, &ipsr);
    uc_reg_write(uc, UC_ARM_REG_LR, &exc_return);
    st->pending[n >> 5] &= ~(1u << (n & 31));
    st->active[st->n_active++] = n;
    st->entries[n]++;
    st->cycles += ENTRY_CYCLES;
    hb_refresh(st);
    uint32_t vector = 0;
    uc_mem_read(uc, st->vtor + 4u * (uint32_t)n, &vector, 4);
    return vector & ~1u;
}

/* Take the best pending exception if it may preempt now: its handler's address, 0 if none. */
uint32_t hb_take(uc_engine *uc, hb_state *st, uint32_t return_addr)
{
    if (!takeable(uc, st)) return 0;
    return hb_enter(uc, st, st->best_n, return_addr);
}

static void fault_stop(uc_engine *uc, hb_state *st, int code)
{
    st->fault = code;
    st->stop = STOP_FAULT;
    uc_emu_stop(uc);
}

static void exception_return(uc_engine *uc, hb_state *st, uint32_t exc_return)
{
    const int valid = exc_return == 0xFFFFFFF1u || exc_return == 0xFFFFFFF9u || exc_return == 0xFFFFFFFDu ||
                      exc_return == 0xFFFFFFE1u || exc_return == 0xFFFFFFE9u || exc_return == 0xFFFFFFEDu;
    const int to_thread = (exc_return & 8u) != 0;
    st->fault_info[0] = exc_return;
    st->fault_info[1] = (uint32_t)st->n_active;
    st->fault_info[2] = st->n_active ? (uint32_t)st->active[st->n_active - 1] : 0u;
    if (!valid || st->n_active == 0 || (to_thread && st->n_active > 1) || (!to_thread && st->n_active < 2)) {
        fault_stop(uc, st, FAULT_EXC_RETURN);
        return;
    }
    const int n = st->active[--st->n_active];
    const int use_psp = (exc_return & 4u) != 0;
    const int fp = !(exc_return & 0x10u);
    uint32_t sp = 0;
    uc_reg_read(uc, use_psp ? UC_ARM_REG_PSP : UC_ARM_REG_MSP, &sp);
    const uint32_t words = fp ? 26u : 8u;
    uint32_t frame[26];
    uc_mem_read(uc, sp, frame, 4u * words);
    const uint32_t new_sp = sp + 4u * words + ((frame[7] >> 9 & 1u) ? 4u : 0u);
    void *ptrs[6];
    for (int i = 0; i < 6; ++i) ptrs[i] = &frame[i];
    uc_reg_write_batch(uc, (int *)basic_regs, ptrs, 6);
    if (fp) {
        for (int i = 0; i < 16; ++i) uc_reg_write(uc, UC_ARM_REG_S0 + i, &frame[8 + i]);
        uc_reg_write(uc, UC_ARM_REG_FPSCR, &frame[24]);
        st->fpccr &= ~1u;
    }
    uint32_t apsr = frame[7] & 0xF80F0000u;
    uc_reg_write(uc, UC_ARM_REG_APSR, &apsr);
    uint32_t control = 0;
    uc_reg_read(uc, UC_ARM_REG_CONTROL, &control);
    control = (control & ~4u) | (fp ? 4u : 0u);
    if (to_thread) {
        uint32_t zero = 0;
        uc_reg_write(uc, UC_ARM_REG_IPSR, &zero);
        control = use_psp ? (control | 2u) : (control & ~2u);   /* thread mode: SPSEL 1 swaps to PSP */
        uc_reg_write(uc, UC_ARM_REG_CONTROL, &control);
        uc_reg_write(uc, UC_ARM_REG_SP, &new_sp);
    } else {
        uint32_t ipsr = (uint32_t)st->active[st->n_active - 1];
        uc_reg_write(uc, UC_ARM_REG_IPSR, &ipsr);
        uc_reg_write(uc, UC_ARM_REG_SP, &new_sp);
        uc_reg_write(uc, UC_ARM_REG_CONTROL, &control);
    }
    if (n >= 16 && (st->levels[(n - 16) >> 5] >> ((n - 16) & 31) & 1u)) {
        st->pending[n >> 5] |= 1u << (n & 31);   /* the line is still high */
    }
    st->cycles += EXIT_CYCLES;
    hb_refresh(st);
    uint32_t ret = frame[6];
    st->last_wfi = 0;
    if (takeable(uc, st)) {                       /* tail-chain */
        const uint32_t vector = hb_take(uc, st, ret);
        if (!vector) { fault_stop(uc, st, st->fault); return; }
        st->cycles -= ENTRY_CYCLES + EXIT_CYCLES - TAILCHAIN_CYCLES;
        st->tail_chains++;
        ret = vector;
    } else if (st->n_active == 0 && (st->scr & 2u)) {   /* SCR.SLEEPONEXIT */
        ret |= 1u;
        uc_reg_write(uc, UC_ARM_REG_PC, &ret);
        st->stop = STOP_SLEEP;
        uc_emu_stop(uc);
        return;
    }
    ret |= 1u;
    uc_reg_write(uc, UC_ARM_REG_PC, &ret);
}

static void on_intr(uc_engine *uc, uint32_t intno, void *user)
{
    hb_state *st = (hb_state *)user;
    uint32_t pc = 0;
    uc_reg_read(uc, UC_ARM_REG_PC, &pc);
    st->fault_pc = pc;
    if (intno == 8 && pc >= 0xFFFFFFE0u) {
        exception_return(uc, st, pc | 1u);
        return;
    }
    if (intno == 2) {                             /* SVC: PC is past the instruction */
        if (group_of(st, prio_of(st, 11)) >= hb_execution_priority(uc, st)) {
            st->fault_pc = pc - 2u;
            fault_stop(uc, st, FAULT_SVC);
            return;
        }
        uint32_t vector = hb_enter(uc, st, 11, pc);
        if (!vector) { fault_stop(uc, st, st->fault); return; }
        vector |= 1u;
        uc_reg_write(uc, UC_ARM_REG_PC, &vector);
        return;
    }
    st->fault_info[0] = intno;
    fault_stop(uc, st, FAULT_INTR);
}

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
    if (st->waiting && takeable(uc, st)) {
        /* The exception goes first: this block has not run and is its return address. */
        uint32_t vector = hb_take(uc, st, (uint32_t)address);
        if (!vector) {
            stop_before(uc, st, address, STOP_FAULT);
            return;
        }
        vector |= 1u;
        uc_reg_write(uc, UC_ARM_REG_PC, &vector);
        return;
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

/* A memory hook on the MMIO ranges does nothing but makes unicorn keep PC exact at each access
 * there, so a rule warning names the instruction that touched the register. */
static void on_mmio_access(uc_engine *uc, uc_mem_type type, uint64_t address, int size, int64_t value, void *user)
{
    (void)uc; (void)type; (void)address; (void)size; (void)value; (void)user;
}

int hb_attach(uc_engine *uc, hb_state *st)
{
    uc_hook hook;
    memset(st->cache, 0, sizeof st->cache);
    uc_err err = uc_hook_add(uc, &hook, UC_HOOK_BLOCK, (void *)on_block, st, 1, 0);
    if (err == UC_ERR_OK) err = uc_hook_add(uc, &hook, UC_HOOK_INTR, (void *)on_intr, st, 1, 0);
    static const uint64_t ranges[3][2] = {{0x40000000u, 0x4007FFFFu}, {0x42000000u, 0x43FFFFFFu},
                                          {0xE0000000u, 0xE00FFFFFu}};
    for (int i = 0; i < 3 && err == UC_ERR_OK; ++i) {
        err = uc_hook_add(uc, &hook, UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE, (void *)on_mmio_access, st,
                          ranges[i][0], ranges[i][1]);
    }
    return (int)err;
}
