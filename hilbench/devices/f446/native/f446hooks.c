/* hilbench f446: the hot paths of the emulated STM32F446 in C, registered through unicorn's C
 * API; the Python board keeps the peripherals and everything else.
 *
 * Before every translation block (on_block): the NOCP check while CPACR has the FPU off; then,
 * if a pending exception outranks the active ones, the execution priority with PRIMASK,
 * BASEPRI and FAULTMASK read from the CPU, and the exception entry right there (unicorn ends a
 * block after each MSR and CPS, so a lowered mask lets the exception in at the next
 * instruction); then the block's cycles onto the cycle clock (its instructions priced by the
 * Cortex-M4 TRM when it is translated, a taken branch's refill, the flash wait states the ART
 * accelerator does not hide, a divide by its quotient) and the stop at the deadline. Exception
 * entry pushes the 8-word frame (26 with the FP context when CONTROL.FPCA
 * is set: the FP registers are written at entry, which is what lazy stacking leaves in the frame
 * whenever anything looks), on MSP or PSP, with the alignment bit; a branch to EXC_RETURN
 * (F1 F9 FD E1 E9 ED) arrives as interrupt 8 (on_intr) and pops it, tail-chaining to the next
 * pending exception; SVC (interrupt 2) enters SVCall. Faults and anything else stop the CPU
 * with a code the Python board turns into the run's fault message.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <unicorn/unicorn.h>

enum { STOP_NONE = 0, STOP_DEADLINE = 1, STOP_EXCEPTION = 2, STOP_SLEEP = 3, STOP_NOCP = 4, STOP_FAULT = 5 };
enum { FAULT_NONE = 0, FAULT_EXC_RETURN = 1, FAULT_STACK = 2, FAULT_SVC = 3, FAULT_INTR = 4, FAULT_DIV0 = 5 };

#define LIKELY(x) __builtin_expect(!!(x), 1)
#define UNLIKELY(x) __builtin_expect(!!(x), 0)

#define CACHE_SLOTS 16384u   /* power of two */
#define XPSR_IT 0x0600FC00u  /* EPSR.ICI/IT */
#define NUM_EXC 160
#define ENTRY_CYCLES 12
#define EXIT_CYCLES 10
#define TAILCHAIN_CYCLES 6

#define DIV_SLOTS 8
#define FETCH_LOG 64

/* A translated block as the block hook prices it: 16 bytes, so the hook's lookup at every block
 * touches one small entry (its divides, rare, live apart in block_divs). */
typedef struct {
    uint32_t addr;     /* block start | 1 when used */
    uint16_t size;
    uint16_t count;    /* instructions */
    int16_t fp_at;     /* offset of the first FP instruction, -1: none */
    uint16_t cost;     /* cycles of its instructions by the Cortex-M4 TRM (see price_code), a divide at 1 */
    uint8_t wfi;       /* the block ends with WFI or WFE */
    uint8_t n_div;     /* SDIV/UDIV in it (up to DIV_SLOTS priced by their quotients at run time) */
    uint8_t refill;    /* pipeline refill P when it is a branch target: 2, 3 for an unaligned 32-bit first instruction */
    uint8_t lines;     /* the flash lines it spans (0: not in flash, LINES_MANY: that many or more) */
} block_info;

#define LINES_MANY 255u

typedef struct {
    int16_t div_at[DIV_SLOTS];   /* the divides' offsets */
    uint8_t div_rd[DIV_SLOTS];   /* their destination registers | 0x10 when signed */
} block_divs;

/* Loop heads: an open-addressing table keyed by the exact address (linear probing, never an
 * eviction by a colliding head), emptied whole when it is LOOP_FILL_MAX full (a firmware that
 * keeps reaching that many new heads is not idling; an idle loop refills it in a few dozen
 * iterations). */
#define LOOP_SLOTS 2048u   /* power of two */
#define LOOP_FILL_MAX 1536u
#define LOOP_REGS 17
#define FP_REGS 33
#define LOOP_WATCH_ITERATIONS 32u   /* a head repeating at one period this often is worth checking */
#define LOOP_WATCH_CYCLES 256u

typedef struct {
    uint32_t addr;          /* loop head (a block reached by a backward jump) | 1 when used */
    uint32_t verifying;
    uint32_t checked;       /* regs hold the registers of the previous visit */
    uint32_t cached_at;     /* hb_wires.cached_reads (low 32 bits) at the last visit */
    uint64_t last_visit;    /* cycle of the last visit */
    uint64_t period;        /* cycles between the last two visits */
    uint64_t since;         /* first visit of this run of equal periods */
    uint64_t changes_at;    /* st->changes when the verified iteration began */
    uint64_t fp_at_visit;   /* hb_wires.fp_blocks at the last visit */
    uint32_t known;         /* its last check found a busy wait: once an interrupt has cut it, look again at once */
    uint32_t known_period;  /* the period of its last skip (0: none, or too long) */
    uint32_t armed;         /* 1: since its last skip, no look yet at once after a cut (at most one per skip) */
    uint32_t speculative;   /* 1: the iteration being checked began right after a cut */
    uint32_t spec_pad;
    uint32_t regs[LOOP_REGS + FP_REGS];
} loop_info;

typedef uint64_t (*py_read_fn)(void *uc, uint64_t offset, unsigned size, void *user);
typedef void (*py_write_fn)(void *uc, uint64_t offset, unsigned size, uint64_t value, void *user);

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
    /* Interrupt lines a peripheral knows will rise at a cycle (a USART's TXE or TC at the end of a
     * character): the block hook raises them itself, so the CPU need not stop for them. */
    uint64_t raise_at[8];
    int32_t raise_irq[8];         /* >= 0: an IRQ line to raise; <= -2: exception -n to pend (SysTick); -1: free */
    uint64_t raise_period[8];     /* 0: once; else again every this many cycles */
    uint64_t raise_next;          /* earliest raise_at, UINT64_MAX: none */
    uint64_t sleeps_in_hook;      /* WFI sleeps the hook did itself (no CPU stop) */
    /* Busy-wait fast-forward (see find_busy_wait). */
    uint32_t prev_block;
    uint64_t changes;             /* memory writes that changed SRAM, MMIO accesses, exceptions */
    int32_t n_verifying;
    uint64_t ff_loops, ff_cycles;
    const uint8_t *sram;          /* the SRAM's host memory (mem_map_ptr) and a copy of it */
    uint8_t *sram_copy;
    uint32_t sram_size;
    struct hb_wires *wires;       /* the peripheral fast paths (hb_wires below), NULL: none */
    const uint8_t *flash;         /* the flash's host memory (mem_map_ptr at 0x08000000 and the boot alias at 0) */
    uint32_t flash_size;
    uint32_t flash_pad;
    /* Cycle timing (see price_code and flash_fetch): the block running now, for CYCCNT read mid-block. */
    uint32_t next_seq;            /* where the last block falls through to: any other start is a taken branch */
    uint32_t blk_addr, blk_size;  /* the block running now; blk_valid 0: none (between CPU runs) */
    int32_t blk_valid;
    uint64_t blk_start;           /* the clock when its first instruction began */
    uint64_t blk_dyn;             /* cycles added while it runs (flash data reads' wait states) */
    int32_t div_pending;          /* bit k: the running block's divide k still owes its cycles beyond 1 */
    int32_t n_div;
    int16_t div_at[DIV_SLOTS];    /* the running block's divides (a copy of its block_info's) */
    uint8_t div_rd[DIV_SLOTS];
    uint32_t div_pad;
    uint64_t div_cycles_total;
    /* The flash interface (FLASH_ACR, RM0390 3.5): LATENCY wait states, ART prefetch and caches. */
    uint32_t flash_ws;            /* LATENCY */
    uint32_t acr_prften, acr_icen, acr_dcen;
    uint32_t fetch_line;          /* the 128-bit flash line the core fetches from now (+1: none) */
    uint32_t icache[16][4];       /* 64 lines of 128 bits, 4-way: line + 1, 0 empty; [0] most recent */
    uint32_t dcache[8];           /* 8 lines of 128 bits, fully associative: line + 1; [0] most recent */
    uint64_t fetch_stall_cycles, data_stall_cycles, refills, icache_misses, dcache_misses;
    uint32_t blk_first_line;      /* the running block's first flash line and the wait states paid */
    uint32_t blk_lines;           /* by the end of each of its first FETCH_LOG lines (CYCCNT mid-block) */
    uint32_t blk_fetch;           /* all its fetch wait states */
    uint32_t fetch_pad;
    uint16_t fetch_cum[FETCH_LOG];
    /* The first cycle the core slept (WFI/WFE, sleep-on-exit) or idled (a busy wait skipped) since
     * the bench cleared it to 0: where a task tick's busy time ends (mcu/f446/telemetry.py). */
    uint64_t idle_at;
    /* The busy-wait check (find_busy_wait): heads in use, and the one head verifying an
     * iteration's memory (one SRAM copy) with the cycle its next visit must come by. */
    uint32_t n_loops;
    int32_t verify_slot;          /* -1: none */
    uint64_t verify_until;
    int32_t no_skip;              /* 1: never skip (a test runs a firmware both ways and compares) */
    uint32_t loops_pad;
    uint64_t loop_clears;
    uint64_t ff_misses[4];        /* checks that did not skip: registers differed, memory or MMIO changed,
                                   * the next event too near, another head verifying */
    int32_t div0_trap;            /* SCB_CCR.DIV_0_TRP: UDIV/SDIV by zero is a UsageFault */
    int32_t div0_hooked;          /* the divide instructions carry a code hook (hb_div0_trap) */
    /* 1: the next block continues one a debugger halted inside (its cost and checks are done):
     * it counts nothing, so a session with breakpoints keeps the clock of the run without. */
    int32_t resume_inside;
    int32_t resume_pad;
    /* The system control space (PPB) in C: SCB_ICSR's word reads and writes (an RTOS reads it in
     * its critical sections and writes PENDSVSET at every context switch), from the exception
     * state above; every other access goes to the Python models (system.py, the reference). */
    py_read_fn ppb_read;
    py_write_fn ppb_write;
    int32_t ppb_fast;             /* 0: every PPB access goes to Python (a test compares both ways) */
    uint32_t ppb_pad;
    uint64_t ppb_fast_accesses;
    /* The fetch state when the verifying head's iteration began (begin_verify): an iteration
     * repeats at the same cost only from the same fetch state too (find_busy_wait). */
    uint32_t verify_next_seq, verify_fetch_line;
    uint32_t verify_icache[16][4];
    uint32_t verify_dcache[8];
    /* Reads of the peripheral region (0x4000_0000-0x5FFF_FFFF), and their count when the verifying
     * head's iteration began: a loop that polls a peripheral register is the firmware's own work,
     * not the core idling (the chip-observed task's busy time ends only at an idle, idle_at). */
    uint64_t periph_reads, verify_periph_reads;
    /* The tables last: the fields above, which the block hook reads at every block, stay together
     * in a few cache lines instead of on both sides of 1.6 MB of tables. */
    loop_info loops[LOOP_SLOTS];
    block_info cache[CACHE_SLOTS];
    block_divs cache_divs[CACHE_SLOTS];   /* cache[i]'s divides */
} hb_state;

/* The peripheral fast paths' state (see the comment at wired_read below). */
#define FT_SLOTS 2
#define QW_RING 8192u   /* power of two */
#define RC_SLOTS 4
#define RC_STAGES 4

#define US_SLOTS 3
#define US_RING 1024u   /* power of two */

/* A USART's SR/DR path, handed over by the Python model (usart.py) while its configuration is
 * steady (clocked, UE, TE and RE set, BRR set): the same state as the model's fields. */
typedef struct {
    uint32_t handed;              /* 1: C owns the state below; Python takes it back around every other access */
    uint32_t base;                /* region offset of SR */
    int32_t irq;
    uint32_t sr, cr1, rx_data, sr_read, data_mask;
    int32_t shifting, holding;    /* -1: none */
    uint32_t has_raise, pad;
    uint32_t brr, cr2, cr3, gtpr;  /* read here as Python set them (a write to them goes to Python) */
    uint64_t shift_end, char_cycles, raise_at;
    uint64_t idle_at;             /* IDLE rises then (one idle frame after the last character's stop bit), 0: not armed */
    uint64_t overwrites;          /* DR writes with TXE = 0 (the waiting character lost), for Python's rule warning */
    uint32_t overwrite_pc;        /* the PC of the first since Python last looked, 0: none */
    uint32_t overwrite_pad;
    uint64_t tx_bytes, rx_lost;
    uint64_t rx_head, rx_tail;    /* characters on the way in: Python appends at head */
    uint64_t tx_head, tx_tail;    /* characters sent (stop bit time, byte): C appends, Python takes */
    uint64_t rx_at[US_RING];
    uint64_t tx_at[US_RING];
    uint32_t rx_byte[US_RING];
    uint32_t tx_byte[US_RING];
} hb_usart;

typedef struct hb_wires {
    py_read_fn py_read;
    py_write_fn py_write;
    int32_t raise_ft[8];          /* raise slot -> fast timer index, -1: an ordinary line */
    uint32_t ft_sr[FT_SLOTS];     /* region offset of the timer's SR, 0: slot unused */
    int32_t ft_irq[FT_SLOTS];
    uint32_t ft_uif[FT_SLOTS];
    uint32_t ft_uie[FT_SLOTS];
    uint32_t ft_pad;
    uint64_t ft_updates[FT_SLOTS];
    uint32_t ft_cnt[FT_SLOTS];    /* region offset of its CNT: read here as the counter runs */
    uint32_t ft_cnt0[FT_SLOTS];   /* CNT = (cnt0 + ((cycles - c0) * num / den) / div) % mod */
    uint64_t ft_c0[FT_SLOTS];
    uint64_t ft_num[FT_SLOTS], ft_den[FT_SLOTS], ft_div[FT_SLOTS], ft_mod[FT_SLOTS];
    uint64_t fast_writes;         /* accesses handled here, not in Python */
    uint32_t qw_bsrr;             /* region offset of the port's BSRR, 0: no quadrature output */
    uint32_t qw_a, qw_b;          /* the two lines' pin bits */
    uint32_t qw_odr;              /* their ODR bits */
    int32_t qw_enabled;           /* both pins are outputs */
    int32_t qw_pad;
    int64_t qw_edges;             /* decoded edge count */
    uint64_t qw_glitches;
    uint64_t qw_n;                /* edges logged so far */
    uint32_t rc_addr[RC_SLOTS];   /* read cache: region offset of a register (its word) */
    uint32_t rc_seen[RC_SLOTS];   /* set by a cached read (a USART's SR read, for the ORE/TC clear sequence) */
    uint64_t rc_gen[RC_SLOTS];    /* valid in this generation only */
    /* Its timeline as Python knows it in advance: the word reads rc_value[k][i] while cycles <
     * rc_until[k][i], for the first i that holds (a USART's SR: TXE when the held character moves
     * on, TC when the last is out, RXNE and ORE when characters on the way arrive). */
    uint32_t rc_value[RC_SLOTS][RC_STAGES];
    uint64_t rc_until[RC_SLOTS][RC_STAGES];
    uint64_t gen;                 /* bumped by Python before each CPU run: the caches start empty */
    uint64_t cached_reads;
    uint32_t ram_live_end;        /* busy-wait check: SRAM offset where .bss ends (0: compare all of SRAM) */
    uint32_t rc_pad;
    uint64_t fp_blocks;           /* blocks run that hold an FP instruction (the busy-wait check's FP shortcut) */
    uint64_t qw_at[QW_RING];      /* cycle of each logged edge */
    int64_t qw_count[QW_RING];    /* edge count after it */
    uint64_t us_tx_pending;       /* bit k: USART slot k has sent characters Python has not taken */
    uint64_t us_tx_full;          /* bit k: and its log is nearly full (Python takes them after this CPU run) */
    hb_usart us[US_SLOTS];        /* the USARTs' character paths (see usart_read below) */
    uint32_t heap_end_var;        /* SRAM offset of _sbrk's heap end pointer (newlib's heap_end), 0: none */
    uint32_t heap_pad;
} hb_wires;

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

static void raise_recompute(hb_state *st)
{
    uint64_t next = UINT64_MAX;
    for (int i = 0; i < 8; ++i) {
        if (st->raise_irq[i] != -1 && st->raise_at[i] < next) next = st->raise_at[i];
    }
    st->raise_next = next;
}

/* Slot `slot`: raise `irq` at `cycle` (-1: cancel; <= -2: pend exception -irq), then every `period`. */
void hb_schedule_raise(hb_state *st, int slot, int irq, uint64_t cycle, uint64_t period)
{
    st->raise_irq[slot] = irq;
    st->raise_at[slot] = cycle;
    st->raise_period[slot] = period;
    raise_recompute(st);
}

static int timer_raise(hb_state *st, int slot);

/* Raise every line due by now; 1 if any was. */
int hb_fire_raises(hb_state *st)
{
    int fired = 0;
    for (int i = 0; i < 8; ++i) {
        if (st->raise_irq[i] != -1 && st->raise_at[i] <= st->cycles) {
            const int irq = st->raise_irq[i];
            if (st->raise_period[i]) {
                while (st->raise_at[i] <= st->cycles) st->raise_at[i] += st->raise_period[i];
            } else {
                st->raise_irq[i] = -1;
            }
            if (irq >= 0 && st->wires && timer_raise(st, i)) { /* a fast timer's update event */ }
            else if (irq >= 0) hb_set_level(st, irq, 1);
            else hb_pend(st, -irq, 1);
            fired = 1;
        }
    }
    raise_recompute(st);
    return fired;
}

int hb_execution_priority(uc_engine *uc, const hb_state *st)
{
    static const int mask_regs[3] = {UC_ARM_REG_PRIMASK, UC_ARM_REG_BASEPRI, UC_ARM_REG_FAULTMASK};
    uint32_t primask = 0, basepri = 0, faultmask = 0;
    void *ptrs[3] = {&primask, &basepri, &faultmask};
    uc_reg_read_batch(uc, (int *)mask_regs, ptrs, 3);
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
/* The FP part of an exception frame: S0-S15 and FPSCR, read and written in one batch each. */
static const int fp_frame_regs[17] = {
    UC_ARM_REG_S0, UC_ARM_REG_S1, UC_ARM_REG_S2, UC_ARM_REG_S3, UC_ARM_REG_S4, UC_ARM_REG_S5, UC_ARM_REG_S6,
    UC_ARM_REG_S7, UC_ARM_REG_S8, UC_ARM_REG_S9, UC_ARM_REG_S10, UC_ARM_REG_S11, UC_ARM_REG_S12, UC_ARM_REG_S13,
    UC_ARM_REG_S14, UC_ARM_REG_S15, UC_ARM_REG_FPSCR};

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
        void *fp_ptrs[17];
        for (int i = 0; i < 17; ++i) fp_ptrs[i] = &frame[8 + i];
        uc_reg_read_batch(uc, (int *)fp_frame_regs, fp_ptrs, 17);
        frame[25] = 0;
        if (st->fpccr >> 30 & 1u) {
            st->fpcar = (frame_sp + 32u) & ~7u;
            st->fpccr |= 1u;   /* LSPACT, as lazy stacking would leave it */
        }
    }
    /* The frame lies in SRAM (checked above): write the host memory unicorn maps there directly
     * (no code runs from the stack, so no translated block can go stale). */
    if (st->sram) memcpy((uint8_t *)st->sram + (frame_sp - st->sram_lo), frame, 4u * words);
    else uc_mem_write(uc, frame_sp, frame, 4u * words);
    uint32_t exc_return = fpca ? 0xFFFFFFE1u : 0xFFFFFFF1u;
    if (thread) exc_return |= 8u | (on_psp ? 4u : 0u);
    uc_reg_write(uc, UC_ARM_REG_SP, &frame_sp);
    uint32_t new_control = on_psp ? (control & ~6u) : (control & ~4u);   /* thread mode: SPSEL 0 swaps to MSP */
    uc_reg_write(uc, UC_ARM_REG_CONTROL, &new_control);
    /* An exception taken inside an IT block (a block can end there) stacks ITSTATE and runs the
     * handler with it clear; the return restores it. */
    if (xpsr & XPSR_IT) {
        uint32_t clean = (xpsr & ~XPSR_IT & ~0x1FFu) | (1u << 24);
        uc_reg_write(uc, UC_ARM_REG_XPSR, &clean);
    }
    uint32_t ipsr = (uint32_t)n;
    uc_reg_write(uc, UC_ARM_REG_IPSR, &ipsr);
    uc_reg_write(uc, UC_ARM_REG_LR, &exc_return);
    st->pending[n >> 5] &= ~(1u << (n & 31));
    st->active[st->n_active++] = n;
    st->entries[n]++;
    st->changes++;
    st->cycles += ENTRY_CYCLES;   /* the vector fetch and the handler's refill included */
    hb_refresh(st);
    uint32_t vector = 0;
    const uint32_t at = st->vtor + 4u * (uint32_t)n;
    /* The vector table in flash or SRAM: read the host memory unicorn maps there (an API read
     * costs an address-space lookup at every exception entry). */
    if (st->flash && (at & 0xF8000000u) == 0x08000000u && at - 0x08000000u + 4u <= st->flash_size) {
        memcpy(&vector, st->flash + (at - 0x08000000u), 4);
    } else if (st->flash && at + 4u <= st->flash_size) {
        memcpy(&vector, st->flash + at, 4);
    } else if (st->sram && at >= st->sram_lo && at + 4u <= st->sram_lo + st->sram_size) {
        memcpy(&vector, st->sram + (at - st->sram_lo), 4);
    } else {
        uc_mem_read(uc, at, &vector, 4);
    }
    st->next_seq = vector & ~1u;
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
    st->changes++;
    const int use_psp = (exc_return & 4u) != 0;
    const int fp = !(exc_return & 0x10u);
    uint32_t sp = 0;
    uc_reg_read(uc, use_psp ? UC_ARM_REG_PSP : UC_ARM_REG_MSP, &sp);
    const uint32_t words = fp ? 26u : 8u;
    uint32_t frame[26];
    if (st->sram && sp >= st->sram_lo && sp + 4u * words <= st->sram_lo + st->sram_size) {
        memcpy(frame, st->sram + (sp - st->sram_lo), 4u * words);
    } else {
        uc_mem_read(uc, sp, frame, 4u * words);
    }
    const uint32_t new_sp = sp + 4u * words + ((frame[7] >> 9 & 1u) ? 4u : 0u);
    void *ptrs[6];
    for (int i = 0; i < 6; ++i) ptrs[i] = &frame[i];
    uc_reg_write_batch(uc, (int *)basic_regs, ptrs, 6);
    if (fp) {
        void *fp_ptrs[17];
        for (int i = 0; i < 17; ++i) fp_ptrs[i] = &frame[8 + i];
        uc_reg_write_batch(uc, (int *)fp_frame_regs, fp_ptrs, 17);
        st->fpccr &= ~1u;
    }
    if (frame[7] & XPSR_IT) {   /* back into the IT block the exception interrupted */
        uint32_t xpsr = (frame[7] & (0xF80F0000u | XPSR_IT)) | (1u << 24);
        uc_reg_write(uc, UC_ARM_REG_XPSR, &xpsr);
    } else {
        uint32_t apsr = frame[7] & 0xF80F0000u;
        uc_reg_write(uc, UC_ARM_REG_APSR, &apsr);
    }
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
        if (!st->idle_at) st->idle_at = st->cycles;
        ret |= 1u;
        uc_reg_write(uc, UC_ARM_REG_PC, &ret);
        st->stop = STOP_SLEEP;
        uc_emu_stop(uc);
        return;
    }
    st->next_seq = ret & ~1u;   /* the return's refill is in EXIT_CYCLES */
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

/* ---- Instruction timing (Cortex-M4 TRM, ARM DDI 0439, "Instruction timings"; FPU chapter) -----
 *
 * Each instruction's cycles, from its encoding, at 0 wait states: data processing 1, MUL 1,
 * MLA/MLS 2, long multiplies 1; a single load or store 2, or 1 when it pipelines behind the load
 * or store just before it (not behind an STR with a register offset, nor behind a load that
 * writes its base or offset register); LDM/STM/PUSH/POP 1+N; LDRD/STRD 3; TBB/TBH 4; VLDR/VSTR 2,
 * VLDM/VSTM/VPUSH/VPOP 1+N (N words); VMLA/VMLS/VNMLA/VNMLS/VFMA/VFMS/VFNMA/VFNMS 3; VDIV/VSQRT
 * 14; other FP data processing, VMOV, VMRS 1; a core <-> two FP registers VMOV 2. A divide counts
 * 1 here and the rest at run time (div_cycles). A taken branch's pipeline refill (P of the TRM)
 * is charged when the next block does not start where the last one ended: 2, 3 when the target
 * is a 32-bit instruction at a halfword address. */
typedef struct {
    int cycles;
    int is_ls;        /* a single load/store that can pipeline */
    int is_load;
    int rt, rn, rm;   /* -1: none */
    int reg_store;    /* STR with a register offset: nothing pipelines behind it */
    int div;          /* 1 SDIV, 2 UDIV */
} insn_cost;

static insn_cost cost_of(uint16_t hw, uint16_t hw2, int wide)
{
    insn_cost c = {1, 0, 0, -1, -1, -1, 0, 0};
    if (!wide) {
        if ((hw >> 11) == 0x09u) {                                     /* LDR literal */
            c.is_ls = c.is_load = 1; c.rt = (hw >> 8) & 7; c.rn = 15;
        } else if ((hw >> 12) == 0x5u) {                               /* load/store register offset */
            const int op = (hw >> 9) & 7;
            c.is_ls = 1; c.is_load = op >= 3; c.rt = hw & 7; c.rn = (hw >> 3) & 7; c.rm = (hw >> 6) & 7;
            c.reg_store = !c.is_load;
        } else if ((hw >> 13) == 3u || (hw >> 12) == 8u) {             /* word/byte/halfword immediate */
            c.is_ls = 1; c.is_load = (hw >> 11) & 1; c.rt = hw & 7; c.rn = (hw >> 3) & 7;
        } else if ((hw >> 12) == 9u) {                                 /* SP-relative */
            c.is_ls = 1; c.is_load = (hw >> 11) & 1; c.rt = (hw >> 8) & 7; c.rn = 13;
        } else if ((hw & 0xF600u) == 0xB400u) {                        /* PUSH / POP */
            c.cycles = 1 + __builtin_popcount(hw & 0x1FFu);
        } else if ((hw >> 12) == 0xCu) {                               /* LDM / STM */
            c.cycles = 1 + __builtin_popcount(hw & 0xFFu);
        }
        if (c.is_ls) c.cycles = 2;
        return c;
    }
    int rd = -1;
    if ((hw & 0xFE00u) == 0xF800u) {                                   /* load/store single (and PLD) */
        c.is_ls = 1; c.is_load = (hw >> 4) & 1; c.rt = hw2 >> 12; c.rn = hw & 0xF;
        if (!(hw & 0x80u) && c.rn != 15 && (hw2 & 0x0FC0u) == 0) {     /* register offset */
            c.rm = hw2 & 0xF;
            c.reg_store = !c.is_load;
        }
        if (c.is_load && c.rt == 15) { c.is_ls = 0; c.cycles = 2; }   /* LDR PC: blocking (+ P at the target) */
    } else if ((hw & 0xFE40u) == 0xE840u) {                            /* dual, exclusive, table branch */
        if ((hw & 0xFFF0u) == 0xE8D0u && (hw2 & 0xFFE0u) == 0xF000u) c.cycles = 4;   /* TBB/TBH: load, add */
        else if ((hw & 0xFFE0u) == 0xE840u) { c.is_ls = 1; c.is_load = (hw >> 4) & 1; c.rt = hw2 >> 12; c.rn = hw & 0xF; c.cycles = 2; }
        else if ((hw & 0xFFE0u) == 0xE8C0u) c.cycles = 2;              /* LDREXB/H, STREXB/H */
        else c.cycles = 3;                                             /* LDRD/STRD: 1+N */
    } else if ((hw & 0xFE40u) == 0xE800u) {                            /* LDM/STM (32-bit) */
        c.cycles = 1 + __builtin_popcount(hw2);
    } else if ((hw & 0xFF80u) == 0xFB00u) {                            /* multiply, multiply-accumulate */
        const int op1 = (hw >> 4) & 7, ra = hw2 >> 12;
        c.cycles = (op1 == 0 && ra != 15) ? 2 : 1;                     /* MLA/MLS 2 */
    } else if ((hw & 0xFF80u) == 0xFB80u) {                            /* long multiply, divide */
        const int op1 = (hw >> 4) & 7;
        if (op1 == 1 || op1 == 3) { c.div = op1 == 1 ? 1 : 2; rd = (hw2 >> 8) & 0xF; }
    } else if ((hw & 0xEC00u) == 0xEC00u && ((hw2 >> 9) & 7u) == 5u) { /* FP (coprocessors 10, 11) */
        if ((hw & 0xFE00u) == 0xEC00u) {                               /* 1110 110x: loads/stores, 64-bit moves */
            if ((hw & 0xFFE0u) == 0xEC40u) c.cycles = 2;               /* VMOV two core registers */
            else if ((hw & 0xFF20u) == 0xED00u) c.cycles = 2;          /* VLDR / VSTR */
            else c.cycles = 1 + (hw2 & 0xFF);                          /* VLDM/VSTM/VPUSH/VPOP: 1+N words */
        } else if ((hw & 0xFF00u) == 0xEE00u && !(hw2 & 0x10u)) {      /* data processing */
            const int opc1 = ((hw >> 4) & 3) | ((hw >> 5) & 4);
            const int opc2 = hw & 0xF, opc3 = (hw2 >> 6) & 3;
            if (opc1 == 0 || opc1 == 1 || opc1 == 5 || opc1 == 6) c.cycles = 3;   /* VMLA/VMLS, VNMLA/VNMLS, VFNMA/VFNMS, VFMA/VFMS */
            else if (opc1 == 4) c.cycles = 14;                         /* VDIV */
            else if (opc1 == 7 && opc2 == 1 && opc3 == 3) c.cycles = 14;   /* VSQRT */
        }
    }
    if (c.is_ls) c.cycles = 2;
    if (c.div) c.rt = rd;
    return c;
}

/* SDIV/UDIV: 2 to 12 cycles; the divider stops early, by the operands' leading zeros (or ones),
 * that is by the quotient's significant bits: 2 when the quotient is 0 (or the divisor 0), else
 * 2 + bits * 10 / 32 rounded up (a 32-bit quotient 12, a 16-bit one 7, a 4-bit one 4). The
 * quotient is read from Rd after the divide ran (the next block's start, or a CYCCNT read after it
 * in its block): exact unless a later instruction of the same block overwrites Rd. */
static uint32_t div_cycles(uint32_t q, int is_signed)
{
    if (is_signed && (int32_t)q < 0) q = 0u - q;
    if (q == 0) return 2;
    const int bits = 32 - __builtin_clz(q);
    return 2u + (uint32_t)((bits * 10 + 31) / 32);
}

static const int core_reg_ids[16] = {UC_ARM_REG_R0, UC_ARM_REG_R1, UC_ARM_REG_R2, UC_ARM_REG_R3, UC_ARM_REG_R4,
                                     UC_ARM_REG_R5, UC_ARM_REG_R6, UC_ARM_REG_R7, UC_ARM_REG_R8, UC_ARM_REG_R9,
                                     UC_ARM_REG_R10, UC_ARM_REG_R11, UC_ARM_REG_R12, UC_ARM_REG_SP,
                                     UC_ARM_REG_LR, UC_ARM_REG_PC};

/* The running block's divides before offset `upto` that still owe their cycles beyond 1, from their
 * quotients (see div_cycles). */
static void settle_divides(uc_engine *uc, hb_state *st, uint32_t upto)
{
    for (int k = 0; k < st->n_div; ++k) {
        if (!(st->div_pending >> k & 1) || (uint32_t)st->div_at[k] >= upto) continue;
        st->div_pending &= ~(1 << k);
        uint32_t q = 0;
        uc_reg_read(uc, core_reg_ids[st->div_rd[k] & 15], &q);
        const uint32_t extra = div_cycles(q, (st->div_rd[k] & 0x10) != 0) - 1u;
        st->cycles += extra;
        st->blk_dyn += extra;
        st->div_cycles_total += extra + 1u;
    }
}

/* The TRM cycles of the block's instructions before offset `upto` (all of them: upto >= size). */
static int flash_line(uint32_t address, uint32_t *line);

static uint32_t price_code(const uint8_t *code, uint32_t n, uint32_t upto, block_info *b, block_divs *d)
{
    uint32_t i = 0, cycles = 0;
    int prev_ls = 0, prev_load = 0, prev_rt = -1, prev_reg_store = 0, divides = 0;
    while (i + 1u < n && i < upto) {
        const uint16_t hw = (uint16_t)(code[i] | code[i + 1] << 8);
        const uint32_t top = hw >> 11;
        const int wide = (top == 0x1Du || top == 0x1Eu || top == 0x1Fu) && i + 3u < n;
        const uint16_t hw2 = wide ? (uint16_t)(code[i + 2] | code[i + 3] << 8) : 0;
        insn_cost c = cost_of(hw, hw2, wide);
        if (c.is_ls && prev_ls && !prev_reg_store &&
            !(prev_load && prev_rt >= 0 && (prev_rt == c.rn || prev_rt == c.rm))) {
            c.cycles = 1;   /* pipelined behind the previous load/store */
        }
        if (c.div && divides++ >= DIV_SLOTS) c.cycles = 7;   /* past the slots: the middle of 2-12 */
        if (b && c.div && b->n_div < DIV_SLOTS) {
            d->div_at[b->n_div] = (int16_t)i;
            d->div_rd[b->n_div] = (uint8_t)(c.rt | (c.div == 1 ? 0x10 : 0));
            b->n_div++;
        }
        if (b && i == 0) b->refill = (uint8_t)(wide && (b->addr & 2u) ? 3 : 2);
        cycles += (uint32_t)c.cycles;
        prev_ls = c.is_ls; prev_load = c.is_load; prev_rt = c.rt; prev_reg_store = c.reg_store;
        i += wide ? 4u : 2u;
    }
    return cycles;
}

__attribute__((noinline)) static void decode(uc_engine *uc, uint64_t address, uint32_t size, block_info *b, block_divs *d)
{
    uint8_t code[4096];
    uint32_t n = size < sizeof code ? size : (uint32_t)sizeof code;
    b->addr = (uint32_t)address | 1u;
    b->size = (uint16_t)size;
    b->count = 0;
    b->fp_at = -1;
    b->wfi = 0;
    b->n_div = 0;
    b->refill = 2;
    b->lines = 0;
    uint32_t first = 0, last = 0;
    if (flash_line((uint32_t)address, &first)) {
        if (!flash_line((uint32_t)address + size - 1u, &last) || last < first) last = first;
        b->lines = (uint8_t)(last - first + 1u < LINES_MANY ? last - first + 1u : LINES_MANY);
    }
    if (uc_mem_read(uc, address, code, n) != UC_ERR_OK) {
        b->count = (uint16_t)(size / 2u);
        b->cost = b->count;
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
    const uint32_t cost = price_code(code, n, n, b, d);
    b->cost = (uint16_t)(cost > 0xFFFFu ? 0xFFFFu : cost);
}

/* ---- The flash interface: wait states, ART prefetch, instruction and data caches (RM0390 3.5) ----
 *
 * Code and data in flash (0x0800_0000 and its alias at 0) are read 128 bits (a line) at a time,
 * LATENCY + 1 HCLK cycles per read. The core fetches from the line it is in; a new line costs
 * LATENCY wait states unless it is in the instruction cache (ICEN: 64 lines, modelled 4-way LRU)
 * or is the next sequential line and the prefetch buffer (PRFTEN) read it while the previous
 * line ran (then only what the previous line's cycles did not cover). A data read from flash
 * (literal pools, constant tables) costs LATENCY unless the data cache (DCEN: 8 lines, LRU) holds
 * its line. Code and data in SRAM have no wait states. */
static int flash_line(uint32_t address, uint32_t *line)
{
    if ((address & 0xFFF80000u) == 0x08000000u || address < 0x00080000u) {
        *line = (address & 0x7FFFFu) >> 4;
        return 1;
    }
    return 0;
}

/* Look the line up and leave it most recent: a hit moves it to the front of its set, a miss
 * evicts the least recent way (the last) and puts it at the front, which is icache_fill. The
 * compare and the shift are branch-free (a block hook runs this at every new line). */
static inline int icache_access(hb_state *st, uint32_t line)
{
    uint32_t *set = st->icache[line & 15u];
    const uint32_t key = line + 1u;
    if (set[0] == key) return 1;   /* already the most recent: nothing moves */
    const uint32_t s0 = set[0], s1 = set[1], s2 = set[2], s3 = set[3];
    const uint32_t h0 = s0 == key, h1 = s1 == key, h2 = s2 == key, h3 = s3 == key;
    const uint32_t hit = h0 | h1 | h2 | h3;
    /* the way that leaves: the hit one, or the last on a miss; the ways before it move one back */
    const uint32_t w = h0 ? 0u : h1 ? 1u : h2 ? 2u : 3u;
    set[3] = w >= 3u ? s2 : s3;
    set[2] = w >= 2u ? s1 : s2;
    set[1] = w >= 1u ? s0 : s1;
    set[0] = key;
    return (int)hit;
}

static int dcache_access(hb_state *st, uint32_t line)
{
    const uint32_t key = line + 1u;
    int w = 0;
    while (w < 8 && st->dcache[w] != key) ++w;
    const int hit = w < 8;
    if (!hit) w = 7;
    for (int k = w; k > 0; --k) st->dcache[k] = st->dcache[k - 1];
    st->dcache[0] = key;
    return hit;
}

void hb_flash_caches_reset(hb_state *st, int icache, int dcache)
{
    if (icache) memset(st->icache, 0, sizeof st->icache);
    if (dcache) memset(st->dcache, 0, sizeof st->dcache);
    st->fetch_line = 0xFFFFFFFFu;
}

/* One new line's wait states (the core leaves `prev` for it); `per_line` the cycles the previous
 * line's instructions took while the prefetch read this one. */
static inline uint32_t line_stall(hb_state *st, uint32_t line, uint32_t prev, int sequential, uint32_t per_line)
{
    st->fetch_line = line;
    if (st->acr_icen) {
        if (icache_access(st, line)) return 0;
    }
    st->icache_misses++;
    const uint32_t ws = st->flash_ws;
    if (st->acr_prften && sequential && line == prev + 1u) {
        return ws + 1u > per_line ? ws + 1u - per_line : 0u;   /* the prefetch ran alongside */
    }
    return ws;
}

/* The wait states of fetching the block's lines (`lines` of them from its block_info, 0: not in
 * flash); `cost` its cycles (spread over its lines). */
static uint32_t flash_fetch(hb_state *st, uint32_t address, uint32_t size, uint32_t lines, uint32_t cost, int branched)
{
    if (!lines) { st->fetch_line = 0xFFFFFFFFu; return 0; }
    const uint32_t first = (address & 0x7FFFFu) >> 4;
    if (lines == 1u) {
        /* The common one-line block: CYCCNT mid-block sees its one line's wait states, blk_fetch
         * (blk_lines 0: no per-line log to keep). */
        st->blk_lines = 0;
        if (first == st->fetch_line) return 0;
        const uint32_t stall = line_stall(st, first, st->fetch_line, !branched, cost);
        st->fetch_stall_cycles += stall;
        return stall;
    }
    if (lines == LINES_MANY) {
        uint32_t last = 0;
        if (!flash_line(address + size - 1u, &last) || last < first) last = first;
        lines = last - first + 1u;
    }
    const uint32_t last = first + lines - 1u;
    /* The prefetch's cover: the block's cycles per line (a divide costs tens of host cycles: a
     * shift for the common two-line block, a divide only when a longer one needs it). */
    uint32_t per_line = lines == 2u ? cost >> 1 : 0xFFFFFFFFu;
    uint32_t stall = 0;
    st->blk_first_line = first;
    st->blk_lines = lines < FETCH_LOG ? lines : FETCH_LOG;
    for (uint32_t line = first; line <= last; ++line) {
        if (line != st->fetch_line) {
            const int sequential = !branched || line != first;
            if (per_line == 0xFFFFFFFFu && st->acr_prften && sequential && line == st->fetch_line + 1u) per_line = cost / lines;
            stall += line_stall(st, line, st->fetch_line, sequential, per_line);
        }
        if (line - first < FETCH_LOG) st->fetch_cum[line - first] = (uint16_t)(stall > 0xFFFFu ? 0xFFFFu : stall);
    }
    st->fetch_stall_cycles += stall;
    return stall;
}

/* A memory hook that matches an access makes unicorn restore the instruction's exact state for it,
 * ITSTATE included, and nothing in the block writes ITSTATE back afterwards (the translator
 * tracks it while a block runs, where the CPU's copy is 0): a load inside an IT block would leave
 * the IT state behind for the next block, which then decodes as if in an IT block (a branch there
 * is UNDEFINED). Put the running block's invariant back. */
static void keep_itstate(uc_engine *uc)
{
    uint32_t xpsr = 0;
    uc_reg_read(uc, UC_ARM_REG_XPSR, &xpsr);
    if (xpsr & XPSR_IT) {
        xpsr = (xpsr & ~XPSR_IT) | (1u << 24);   /* Thumb, always on an M-profile core */
        uc_reg_write(uc, UC_ARM_REG_XPSR, &xpsr);
    }
}

static void on_flash_read(uc_engine *uc, uc_mem_type type, uint64_t address, int size, int64_t value, void *user)
{
    (void)type; (void)size; (void)value;
    hb_state *st = (hb_state *)user;
    keep_itstate(uc);
    if (!st->flash_ws) return;
    uint32_t line;
    if (!flash_line((uint32_t)address, &line)) return;
    if (st->acr_dcen && dcache_access(st, line)) return;
    st->dcache_misses++;
    st->cycles += st->flash_ws;
    st->blk_dyn += st->flash_ws;
    st->data_stall_cycles += st->flash_ws;
}

/* The clock as the instruction at PC sees it: the running block's start, the cycles of its
 * instructions before PC, and what was added while it ran (the DWT CYCCNT read mid-block). */
uint64_t hb_cycles_now(uc_engine *uc, hb_state *st)
{
    if (!st->blk_valid) return st->cycles;
    uint32_t pc = 0;
    uc_reg_read(uc, UC_ARM_REG_PC, &pc);
    pc &= ~1u;
    if (pc < st->blk_addr || pc >= st->blk_addr + st->blk_size) return st->cycles;
    uint8_t code[4096];
    const uint32_t n = st->blk_size < sizeof code ? st->blk_size : (uint32_t)sizeof code;
    if (uc_mem_read(uc, st->blk_addr, code, n) != UC_ERR_OK) return st->cycles;
    const uint32_t off = pc - st->blk_addr;
    if (st->div_pending) settle_divides(uc, st, off);
    uint64_t fetched = st->blk_fetch;   /* the wait states of the lines up to PC's */
    uint32_t line;
    if (st->blk_fetch && flash_line(pc, &line) && line - st->blk_first_line < st->blk_lines) {
        fetched = st->fetch_cum[line - st->blk_first_line];
    }
    return st->blk_start + fetched + price_code(code, n, off, NULL, NULL) + st->blk_dyn;
}

static void stop_before(uc_engine *uc, hb_state *st, uint64_t address, int why)
{
    uint32_t pc = (uint32_t)address | 1u;
    uc_reg_write(uc, UC_ARM_REG_PC, &pc);
    st->stop = why;
    uc_emu_stop(uc);
}

static void find_busy_wait(uc_engine *uc, hb_state *st, uint32_t address);

static void on_block(uc_engine *uc, uint64_t address, uint32_t size, void *user)
{
    hb_state *st = (hb_state *)user;
    if (UNLIKELY(st->resume_inside)) {
        st->resume_inside = 0;
        return;
    }
    const uint32_t slot = ((uint32_t)address >> 1) & (CACHE_SLOTS - 1u);
    block_info *b = &st->cache[slot];
    if (UNLIKELY(b->addr != ((uint32_t)address | 1u) || b->size != size)) {
        decode(uc, address, size, b, &st->cache_divs[slot]);
    }
    if (UNLIKELY(st->fp_off && b->fp_at >= 0)) {
        st->fault_pc = (uint32_t)address + (uint32_t)b->fp_at;
        stop_before(uc, st, address, STOP_NOCP);
        return;
    }
    if (UNLIKELY(st->cycles >= st->raise_next)) {
        hb_fire_raises(st);
    }
    if (UNLIKELY(b->wfi) && b->size == 2 && !(st->waiting && hb_wakes(uc, st))) {
        /* A block that is only WFI/WFE: if the next thing to happen is a line the hook raises
         * itself before the CPU's deadline, sleep here to it instead of halting the CPU (which ends
         * the emulation run). The exception, if it may preempt, is taken at the next block. */
        if (st->raise_next < st->deadline) {
            uint64_t wake = st->cycles + b->count;
            if (st->raise_next > wake) wake = st->raise_next;
            if (!st->idle_at) st->idle_at = st->cycles;
            st->cycles = wake;
            hb_fire_raises(st);
            st->sleeps_in_hook++;
            uint32_t next = (uint32_t)address + (st->waiting && hb_wakes(uc, st) ? 2u : 0u);
            st->next_seq = next;
            next |= 1u;
            uc_reg_write(uc, UC_ARM_REG_PC, &next);   /* woken: past the WFI; still asleep: WFI again */
            return;
        }
    }
    if (UNLIKELY(st->waiting) && takeable(uc, st)) {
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
    if ((uint32_t)address <= st->prev_block) {
        find_busy_wait(uc, st, (uint32_t)address);
    }
    st->prev_block = (uint32_t)address;
    if (UNLIKELY(b->fp_at >= 0) && st->wires) st->wires->fp_blocks++;
    const int branched = (uint32_t)address != st->next_seq;
    uint64_t extra = 0;
    if (branched) { extra += b->refill; st->refills++; }
    const uint64_t refill = extra;
    st->blk_fetch = 0;
    if (st->flash_ws) st->blk_fetch = flash_fetch(st, (uint32_t)address, size, b->lines, b->cost, branched);
    extra += st->blk_fetch;
    if (UNLIKELY(st->div_pending)) settle_divides(uc, st, 0xFFFFFFFFu);   /* the last block's divides */
    st->blk_addr = (uint32_t)address;
    st->blk_size = size;
    st->blk_valid = 1;
    st->blk_start = st->cycles + refill;   /* the fetch wait states come line by line (hb_cycles_now) */
    st->blk_dyn = 0;
    st->n_div = b->n_div;
    if (UNLIKELY(b->n_div)) {
        st->div_pending = (1 << b->n_div) - 1;
        memcpy(st->div_at, st->cache_divs[slot].div_at, sizeof st->div_at);
        memcpy(st->div_rd, st->cache_divs[slot].div_rd, sizeof st->div_rd);
    }
    st->next_seq = (uint32_t)address + size;
    st->cycles += extra + b->cost;
    st->blocks++;
    st->last_wfi = b->wfi;
    if (UNLIKELY(st->cycles >= st->deadline)) {
        st->stop = STOP_DEADLINE;
        uc_emu_stop(uc);
    }
}

uint32_t hb_read_pc(uc_engine *uc)
{
    uint32_t pc = 0;
    uc_reg_read(uc, UC_ARM_REG_PC, &pc);
    return pc;
}

/* The end of a CPU run: PC, and no block is running any more (the clock is st->cycles). */
uint32_t hb_run_ended(uc_engine *uc, hb_state *st)
{
    if (st->div_pending) settle_divides(uc, st, 0xFFFFFFFFu);
    st->blk_valid = 0;
    return hb_read_pc(uc);
}

size_t hb_state_size(void) { return sizeof(hb_state); }

/* The MMIO regions are mapped with no permissions (board.py), so unicorn calls this protection hook
 * on every access there before the region's callback: a protection hook makes unicorn restore the
 * instruction's exact state (PC for the rule warnings and a CYCCNT read mid-block) like a memory
 * hook does, but unlike UC_HOOK_MEM_READ/WRITE it does not send every other load and store of the
 * program through unicorn's slow path. Returning true lets the access go on to the callback. */
static bool on_mmio_access(uc_engine *uc, uc_mem_type type, uint64_t address, int size, int64_t value, void *user)
{
    (void)size; (void)value;
    hb_state *st = (hb_state *)user;
    keep_itstate(uc);   /* a conditional access inside an IT block (see keep_itstate) */
    /* A loop that touches a peripheral is not a pure busy wait; reads of the peripheral region
     * are counted by wired_read unless the read cache answered them. */
    if (type == UC_MEM_READ_PROT && address >= 0x40000000u && address < 0x60000000u) st->periph_reads++;
    if (type != UC_MEM_READ_PROT || !st->wires) { st->changes++; return true; }
    if (address >= 0x40000000u && address < 0x40080000u) return true;
    /* The NVIC's and the SCB's registers change only with an exception's state (which counts as
     * a change itself) or a write: a read of them (an RTOS's critical section asserting ICSR's
     * VECTACTIVE) is part of a pure busy wait. SysTick's and the DWT's counters run with time. */
    if ((address >= 0xE000E100u && address < 0xE000E500u) || (address >= 0xE000ED00u && address < 0xE000ED90u)) return true;
    st->changes++;
    return true;
}

/* Data reads from flash without a memory hook: in the virtual-TLB mode, a TLB fill maps a data load
 * from a flash page (or its boot alias) to FLASH_DATA_ALIAS, an MMIO view of the same bytes whose
 * callback prices the read (on_flash_read), and an instruction fetch to the flash itself with
 * execute permission only, so a data read never hits a fetch's TLB entry. Everything else maps to
 * itself (the regions' own permissions still apply). */
#define FLASH_DATA_ALIAS 0x100000000ull
#define FLASH_BYTES 0x80000u

static int in_flash_space(uint64_t address)
{
    return (address >= 0x08000000u && address < 0x08000000u + FLASH_BYTES) || address < FLASH_BYTES;
}

static bool on_tlb_fill(uc_engine *uc, uint64_t address, uc_mem_type type, uc_tlb_entry *entry, void *user)
{
    (void)user;
    keep_itstate(uc);   /* the fill restored the instruction's state too */
    entry->paddr = address;
    /* A data access gets no execute permission and a fetch no data ones: unicorn never marks a
     * page dirty in a TLB entry that may also fetch, so with both every store to it would take the
     * slow path (notdirty_write) for good, not just the first one after code was translated there. */
    entry->perms = type == UC_MEM_FETCH ? UC_PROT_EXEC : UC_PROT_READ | UC_PROT_WRITE;
    if (in_flash_space(address) && type == UC_MEM_READ) {
        entry->paddr = FLASH_DATA_ALIAS + (address & (FLASH_BYTES - 1u));
        entry->perms = UC_PROT_READ;
    } else if (in_flash_space(address) && type == UC_MEM_WRITE) {
        entry->perms = UC_PROT_WRITE;   /* refused by the flash's own permissions; no read through it */
    }
    return true;
}

static uint64_t flash_data_read(uc_engine *uc, uint64_t offset, unsigned size, void *user)
{
    hb_state *st = (hb_state *)user;
    uint64_t value = 0;
    if (st->flash && offset + size <= st->flash_size) memcpy(&value, (const uint8_t *)st->flash + offset, size);
    on_flash_read(uc, UC_MEM_READ, 0x08000000u + offset, (int)size, 0, st);
    return value;
}

static const int loop_reg_ids[LOOP_REGS] = {
    UC_ARM_REG_R0, UC_ARM_REG_R1, UC_ARM_REG_R2, UC_ARM_REG_R3, UC_ARM_REG_R4, UC_ARM_REG_R5, UC_ARM_REG_R6,
    UC_ARM_REG_R7, UC_ARM_REG_R8, UC_ARM_REG_R9, UC_ARM_REG_R10, UC_ARM_REG_R11, UC_ARM_REG_R12, UC_ARM_REG_SP,
    UC_ARM_REG_LR, UC_ARM_REG_APSR, UC_ARM_REG_CONTROL};

static void read_core_regs(uc_engine *uc, uint32_t *out)
{
    void *ptrs[LOOP_REGS];
    for (int i = 0; i < LOOP_REGS; ++i) { ptrs[i] = &out[i]; }
    uc_reg_read_batch(uc, (int *)loop_reg_ids, ptrs, LOOP_REGS);
}

static void read_loop_regs(uc_engine *uc, uint32_t *out)
{
    void *ptrs[LOOP_REGS + FP_REGS];
    int ids[LOOP_REGS + FP_REGS];
    for (int i = 0; i < LOOP_REGS; ++i) { ids[i] = loop_reg_ids[i]; }
    for (int i = 0; i < 32; ++i) { ids[LOOP_REGS + i] = UC_ARM_REG_S0 + i; }
    ids[LOOP_REGS + 32] = UC_ARM_REG_FPSCR;
    for (int i = 0; i < LOOP_REGS + FP_REGS; ++i) { ptrs[i] = &out[i]; }
    uc_reg_read_batch(uc, ids, ptrs, LOOP_REGS + FP_REGS);
}

/* A busy wait: a loop head reached again with every register (core and FP) as at its last visit,
 * the same number of cycles later, with SRAM as it was (a copy compared; a memory write hook
 * would be cheaper but unicorn 2.1.4 computes wrongly with one on RAM), the same fetch state
 * (fetch_same: the refill, the prefetch and the ART caches price the next iteration), no
 * peripheral access and no exception in between. Such an iteration changes nothing, so the next
 * ones do the same, at the same cost, until something outside the CPU happens: skip whole
 * iterations up to the next event (a Python event, the deadline, a line the hook raises, or a
 * register value changing, counted from the verified iteration's start). Checked only for heads that have repeated at the
 * same period LOOP_WATCH_ITERATIONS times, and after a failed check only that much later again,
 * so compute loops pay one register read per few dozen iterations at most. */
/* The SRAM the busy-wait check compares: all of it, or (a firmware with no heap, hb_wires.
 * ram_live_end set) .data/.bss and the stack from SP up: nothing else is live. */
static void live_ranges(const hb_state *st, uint32_t sp, uint32_t r[4])
{
    uint32_t live = st->wires ? st->wires->ram_live_end : 0u;
    if (live && st->wires->heap_end_var) {
        /* A heap grows from .bss's end to where _sbrk's pointer says: live up to there. */
        uint32_t end = 0;
        memcpy(&end, st->sram + st->wires->heap_end_var, 4);
        if (end > st->sram_lo && end - st->sram_lo > live && end - st->sram_lo <= st->sram_size) live = end - st->sram_lo;
    }
    if (!live || sp < st->sram_lo || sp > st->sram_lo + st->sram_size || sp - st->sram_lo < live) {
        r[0] = 0; r[1] = st->sram_size; r[2] = r[3] = 0;
        return;
    }
    r[0] = 0; r[1] = live; r[2] = sp - st->sram_lo; r[3] = st->sram_size;
}

/* The stack whose unused part is dead: the running one, or the main stack when the running one
 * is a task's inside .bss (an RTOS's task stacks live in its heap array: compared with .bss). */
static uint32_t live_sp(uc_engine *uc, const hb_state *st, uint32_t sp)
{
    const uint32_t live = st->wires ? st->wires->ram_live_end : 0u;
    if (live && sp >= st->sram_lo && sp - st->sram_lo < live) {
        uint32_t msp = 0;
        uc_reg_read(uc, UC_ARM_REG_MSP, &msp);
        return msp;
    }
    return sp;
}

/* Bring the copy of [lo, hi) up to date. Between two checks the firmware changes a few hundred
 * bytes of it: comparing chunk by chunk and copying only the ones that differ reads what a copy
 * reads and writes almost nothing (a whole copy's writes cost twice its compare). */
#define SRAM_CHUNK 512u
static void sram_sync(hb_state *st, uint32_t lo, uint32_t hi)
{
    for (uint32_t at = lo; at < hi; at += SRAM_CHUNK) {
        const uint32_t n = hi - at < SRAM_CHUNK ? hi - at : SRAM_CHUNK;
        if (memcmp(st->sram_copy + at, st->sram + at, n) != 0) memcpy(st->sram_copy + at, st->sram + at, n);
    }
}

static void sram_keep(hb_state *st, uint32_t sp)
{
    uint32_t r[4];
    live_ranges(st, sp, r);
    sram_sync(st, r[0], r[1]);
    if (r[3] > r[2]) sram_sync(st, r[2], r[3]);
}

static int sram_same(const hb_state *st, uint32_t sp)
{
    uint32_t r[4];
    live_ranges(st, sp, r);
    if (memcmp(st->sram_copy + r[0], st->sram + r[0], r[1] - r[0]) != 0) return 0;
    return r[3] <= r[2] || memcmp(st->sram_copy + r[2], st->sram + r[2], r[3] - r[2]) == 0;
}

static void loops_clear(hb_state *st)
{
    for (uint32_t i = 0; i < LOOP_SLOTS; ++i) {
        st->loops[i].addr = 0;
        st->loops[i].verifying = 0;
    }
    st->n_loops = 0;
    st->n_verifying = 0;
    st->verify_slot = -1;
    st->loop_clears++;
}

/* The head's entry (a new one if it has none; NULL if the table was just emptied for it). */
static loop_info *loop_entry(hb_state *st, uint32_t address, int *fresh)
{
    const uint32_t key = address | 1u;
    uint32_t i = (key * 2654435761u) >> 21;   /* 11 bits: LOOP_SLOTS */
    *fresh = 0;
    for (;;) {
        loop_info *l = &st->loops[i];
        if (l->addr == key) return l;
        if (l->addr == 0) {
            if (st->n_loops >= LOOP_FILL_MAX) { loops_clear(st); return loop_entry(st, address, fresh); }
            st->n_loops++;
            memset(l, 0, offsetof(loop_info, regs));
            l->addr = key;
            *fresh = 1;
            return l;
        }
        i = (i + 1u) & (LOOP_SLOTS - 1u);
    }
}

static void stop_verifying(hb_state *st, loop_info *l)
{
    if (!l->verifying) return;
    l->verifying = 0;
    st->n_verifying = 0;
    st->verify_slot = -1;
}

/* What the next iterations' cycles depend on besides the registers and memory: where the last
 * block ended (a taken branch's refill), the flash line being fetched (the prefetch), and the
 * ART caches' lines in their LRU order. */
static void fetch_keep(hb_state *st)
{
    st->verify_next_seq = st->next_seq;
    st->verify_fetch_line = st->fetch_line;
    memcpy(st->verify_icache, st->icache, sizeof st->icache);
    memcpy(st->verify_dcache, st->dcache, sizeof st->dcache);
}

static int fetch_same(const hb_state *st)
{
    return st->verify_next_seq == st->next_seq && st->verify_fetch_line == st->fetch_line &&
           memcmp(st->verify_icache, st->icache, sizeof st->icache) == 0 &&
           memcmp(st->verify_dcache, st->dcache, sizeof st->dcache) == 0;
}

/* Start verifying an iteration of `l`'s loop: keep SRAM and the change count now. */
static void begin_verify(uc_engine *uc, hb_state *st, loop_info *l, uint64_t now, uint64_t period, uint32_t sp)
{
    if (st->sram_copy == 0) return;
    if (st->verify_slot >= 0) {
        /* One copy of SRAM: one head at a time. A verifying head that missed its next visit
         * left its loop, and one with a longer period (a head an interrupt or a task switch
         * reaches now and then) would hold the copy for long: this one takes it over. */
        const loop_info *v = &st->loops[st->verify_slot];
        if (now <= st->verify_until && v->period <= period) { st->ff_misses[3]++; return; }
        st->loops[st->verify_slot].verifying = 0;
    }
    l->verifying = 1;
    st->n_verifying = 1;
    st->verify_periph_reads = st->periph_reads;
    st->verify_slot = (int32_t)(l - st->loops);
    st->verify_until = now + period;
    l->changes_at = st->changes;
    sram_keep(st, live_sp(uc, st, sp));
    fetch_keep(st);
}

static void find_busy_wait(uc_engine *uc, hb_state *st, uint32_t address)
{
    if (st->no_skip) return;
    int fresh = 0;
    loop_info *l = loop_entry(st, address, &fresh);
    const uint64_t now = st->cycles;
    if (fresh) {
        l->checked = 0;
        l->last_visit = now;
        l->period = 0;
        l->since = now;
        return;
    }
    uint64_t period = now - l->last_visit;
    l->last_visit = now;
    /* An iteration that polled a register the read cache answered is a likely busy wait (a TXE
     * poll, which the shim's 200 kHz interrupt cuts into every few hundred cycles): look at once. */
    const uint32_t cached = st->wires ? (uint32_t)st->wires->cached_reads : 0u;
    const int polled = cached != l->cached_at;
    l->cached_at = cached;
    const int was_speculative = (int)l->speculative;
    l->speculative = 0;
    if (period != l->period || period == 0) {
        l->since = now;
        l->checked = 0;
        stop_verifying(st, l);
        /* The first iteration after the cut cost more than its own period: the handler's code
         * evicted some of the loop's lines from the ART cache or the prefetch, which this
         * iteration brought back. Look once more at once, at the next visit. */
        const int again = was_speculative == 1 && l->known && l->known_period && period > l->known_period;
        if (!again && !(l->armed && l->known && l->known_period && period > l->known_period)) {
            l->period = period;
            return;
        }
        /* A busy wait cut (by an interrupt, a task switch), back at its head for the first time
         * since: look at once, expecting its own period (a wrong guess costs one or two looks per
         * skip and leaves it known). */
        l->armed = 0;
        l->speculative = again ? 2u : 1u;
        period = l->period = l->known_period;
    }
    if (!polled && !l->known && now - l->since < LOOP_WATCH_CYCLES + LOOP_WATCH_ITERATIONS * period) return;
    uint32_t regs[LOOP_REGS + FP_REGS];
    /* No FP instruction ran since the last visit: the FP registers are as they were (an exception
     * in between restores them, and changes the period anyway); read the core ones only. */
    const uint64_t fp_now = st->wires ? st->wires->fp_blocks : 0u;
    const int fp_same = st->wires && l->checked && fp_now == l->fp_at_visit;
    l->fp_at_visit = fp_now;
    if (fp_same) {
        read_core_regs(uc, regs);
        memcpy(regs + LOOP_REGS, l->regs + LOOP_REGS, FP_REGS * sizeof(uint32_t));
    } else {
        read_loop_regs(uc, regs);
    }
    if (!l->checked) {              /* the first look: the next visit compares with it */
        memcpy(l->regs, regs, sizeof regs);
        l->checked = 1;
        /* A head that was a busy wait before: verify this very iteration's memory writes too. */
        if (l->known) begin_verify(uc, st, l, now, period, regs[13]);
        return;
    }
    const int same = memcmp(regs, l->regs, sizeof regs) == 0;
    memcpy(l->regs, regs, sizeof regs);
    if (!same) {
        st->ff_misses[0]++;
        if (!was_speculative) l->known = 0;
        /* Not a busy wait (yet): look again only after another watch period. */
        stop_verifying(st, l);
        l->since = now;
        l->checked = 0;
        return;
    }
    if (!l->verifying) {            /* the registers repeat: verify one iteration's memory writes */
        begin_verify(uc, st, l, now, period, regs[13]);
        return;
    }
    const int quiet = st->changes == l->changes_at && sram_same(st, live_sp(uc, st, regs[13]));
    if (quiet && !fetch_same(st)) {
        /* The registers and memory repeat but the fetch state does not: an interrupt or a task
         * switch left the ART caches in another LRU order (its handler's lines among the loop's),
         * which one iteration of the loop settles. This iteration's cost came from that other
         * state, so it proves nothing about the next ones: verify the next one, from here, at
         * once (not one watch visit later). */
        st->ff_misses[1]++;
        stop_verifying(st, l);
        begin_verify(uc, st, l, now, period, regs[13]);
        return;
    }
    if (quiet) {
        uint64_t wake = st->deadline < st->raise_next ? st->deadline : st->raise_next;
        /* A register value changes at a cycle and every read from then on sees it. The verified
         * iteration read its registers at cycles after `since`; one that changes after its read
         * there but by now (a character's stop bit passed since the TXE poll) is read changed by
         * the next iteration although no read of this one saw it: a change after `since`, not
         * only after now, is the wake, so such an iteration is not skipped at all. */
        const uint64_t since = now - period;
        if (st->wires) {
            const hb_wires *w = st->wires;
            for (int k = 0; k < RC_SLOTS; ++k) {
                if (w->rc_gen[k] != w->gen) continue;
                for (int i = 0; i < RC_STAGES; ++i) {
                    const uint64_t change = w->rc_until[k][i];
                    if (change > since) { if (change < wake) wake = change; break; }
                }
            }
            for (int k = 0; k < US_SLOTS; ++k) {   /* a handed-over USART's SR changes then */
                const hb_usart *u = &w->us[k];
                if (!u->handed) continue;
                if (u->shifting >= 0 && u->shift_end > since && u->shift_end < wake) wake = u->shift_end;
                if (u->rx_head != u->rx_tail) {
                    const uint64_t at = u->rx_at[u->rx_tail & (US_RING - 1u)];
                    if (at > since && at < wake) wake = at;
                }
                if (u->idle_at > since && u->idle_at < wake) wake = u->idle_at;
            }
        }
        if (wake > now + period) {
            const uint64_t skip = (wake - now - 1u) / period;
            /* Idle since this run of equal iterations began (its first visit, one period before),
             * when it waits for an interrupt (an RTOS idle loop, HAL_Delay): a loop that polls a
             * peripheral register until it changes (TXE, an ADC's EOC) is the task's own work,
             * which the chip spends too, not the core idling. */
            if (!st->idle_at && st->periph_reads == st->verify_periph_reads) st->idle_at = l->since > period ? l->since - period : now;
            st->cycles += skip * period;
            l->last_visit = st->cycles;
            st->ff_loops++;
            st->ff_cycles += skip * period;
            l->known = 1;
            l->known_period = period <= UINT32_MAX ? (uint32_t)period : 0u;
            l->armed = 1;
        } else {
            l->known = 1;
            st->ff_misses[2]++;
        }
    } else {
        st->ff_misses[1]++;
        if (!was_speculative) l->known = 0;
    }
    stop_verifying(st, l);          /* a new verification at a later visit, with a fresh copy */
    l->checked = 0;
    l->since = st->cycles;
}

/* SCB_CCR.DIV_0_TRP: a code hook on each UDIV/SDIV (T1: FB90/FBB0 Rn, F Rd F Rm) checks the
 * divisor before the instruction runs (unicorn divides by zero as the chip does with the bit
 * clear: the result is 0). The hooks go on the first time the bit is set, on every halfword of
 * flash that encodes one (a match inside data never executes, so it costs nothing); the
 * translated blocks are flushed so the hooks take effect. */
static void on_divide(uc_engine *uc, uint64_t address, uint32_t size, void *user)
{
    (void)size;
    hb_state *st = (hb_state *)user;
    if (!st->div0_trap || !st->flash) return;
    const uint32_t at = (uint32_t)address & 0x07FFFFFFu;
    if (at + 4u > st->flash_size) return;
    const uint16_t hw1 = (uint16_t)(st->flash[at] | st->flash[at + 1] << 8);
    const uint16_t hw2 = (uint16_t)(st->flash[at + 2] | st->flash[at + 3] << 8);
    if ((hw1 & 0xFFD0u) != 0xFB90u || (hw2 & 0xF0F0u) != 0xF0F0u) return;
    static const int regs[16] = {UC_ARM_REG_R0, UC_ARM_REG_R1, UC_ARM_REG_R2, UC_ARM_REG_R3, UC_ARM_REG_R4,
                                 UC_ARM_REG_R5, UC_ARM_REG_R6, UC_ARM_REG_R7, UC_ARM_REG_R8, UC_ARM_REG_R9,
                                 UC_ARM_REG_R10, UC_ARM_REG_R11, UC_ARM_REG_R12, UC_ARM_REG_SP, UC_ARM_REG_LR,
                                 UC_ARM_REG_PC};
    uint32_t divisor = 1;
    uc_reg_read(uc, regs[hw2 & 0xFu], &divisor);
    if (divisor != 0) return;
    st->fault_pc = (uint32_t)address;
    stop_before(uc, st, address, STOP_FAULT);
    st->fault = FAULT_DIV0;
}

int hb_div0_trap(uc_engine *uc, hb_state *st, int on)
{
    st->div0_trap = on;
    if (!on || st->div0_hooked || !st->flash) return 0;
    st->div0_hooked = 1;
    uc_err err = UC_ERR_OK;
    for (uint32_t at = 0; at + 4u <= st->flash_size && err == UC_ERR_OK; at += 2u) {
        const uint16_t hw1 = (uint16_t)(st->flash[at] | st->flash[at + 1] << 8);
        const uint16_t hw2 = (uint16_t)(st->flash[at + 2] | st->flash[at + 3] << 8);
        if ((hw1 & 0xFFD0u) != 0xFB90u || (hw2 & 0xF0F0u) != 0xF0F0u) continue;
        uc_hook hook;
        err = uc_hook_add(uc, &hook, UC_HOOK_CODE, (void *)on_divide, st, 0x08000000u + at, 0x08000000u + at);
        if (err == UC_ERR_OK) {
            err = uc_hook_add(uc, &hook, UC_HOOK_CODE, (void *)on_divide, st, at, at);   /* the boot alias */
        }
    }
    if (err == UC_ERR_OK) err = uc_ctl_remove_cache(uc, 0, 0xFFFFFFFFu);
    memset(st->cache, 0, sizeof st->cache);
    return (int)err;
}

int hb_attach(uc_engine *uc, hb_state *st)
{
    uc_hook hook;
    memset(st->cache, 0, sizeof st->cache);
    loops_clear(st);
    st->loop_clears = 0;
    for (int i = 0; i < 8; ++i) st->raise_irq[i] = -1;
    st->raise_next = UINT64_MAX;
    hb_flash_caches_reset(st, 1, 1);
    uc_err err = uc_hook_add(uc, &hook, UC_HOOK_BLOCK, (void *)on_block, st, 1, 0);
    if (err == UC_ERR_OK) err = uc_hook_add(uc, &hook, UC_HOOK_INTR, (void *)on_intr, st, 1, 0);
    static const uint64_t ranges[3][2] = {{0x40000000u, 0x4007FFFFu}, {0x42000000u, 0x43FFFFFFu},
                                          {0xE0000000u, 0xE00FFFFFu}};
    for (int i = 0; i < 3 && err == UC_ERR_OK; ++i) {
        err = uc_hook_add(uc, &hook, UC_HOOK_MEM_READ_PROT | UC_HOOK_MEM_WRITE_PROT, (void *)on_mmio_access, st,
                          ranges[i][0], ranges[i][1]);
    }
    /* Data reads from flash (and its boot alias): their wait states and the ART data cache. */
    if (err == UC_ERR_OK) err = uc_ctl(uc, UC_CTL_WRITE(UC_CTL_TLB_TYPE, 1), UC_TLB_VIRTUAL);
    if (err == UC_ERR_OK) err = uc_hook_add(uc, &hook, UC_HOOK_TLB_FILL, (void *)on_tlb_fill, st, 1, 0);
    if (err == UC_ERR_OK) err = uc_mmio_map(uc, FLASH_DATA_ALIAS, FLASH_BYTES, flash_data_read, st, NULL, NULL);

    return (int)err;
}

/* ---- Peripheral fast paths (hb_wires) ------------------------------------------------------
 *
 * The peripheral region's MMIO goes through wired_read / wired_write, which hand every access to
 * the Python models except the few that a fast interrupt path repeats hundreds of thousands of
 * times a second (the serial shim's 200 kHz quadrature timer):
 *
 * - a fast timer (at most FT_SLOTS): a counting timer with a steady update period whose update
 *   event the raise slots fire every period without stopping the CPU; C holds its SR.UIF, sets
 *   it at each update and drives the interrupt line as UIF & UIE, and a write to its SR (rc_w0)
 *   is handled here. Python (timers.py) hands a timer over and takes it back around every other
 *   access to it.
 * - a quadrature output (one per chip): two ODR bits of one GPIO port that C owns; a BSRR write
 *   that touches them is applied here (set wins over reset, RM0390 7.4.7), the rest of it goes on
 *   to Python. Each change of the two lines while both are outputs is decoded as a quadrature
 *   edge (+1 forward 00-01-11-10, -1 back, a jump of both lines counted as a glitch) and logged
 *   with its cycle, so the chip at the other end of the wire counts it at its own time.
 * - a read cache (RC_SLOTS words): a register whose value a Python model knows cannot change
 *   before a cycle unless Python itself runs (a USART's SR while a character shifts out) is
 *   answered here until then, and does not count as a change for the busy-wait check, so a loop
 *   polling TXE is skipped to the cycle the flag rises. An access to the same peripheral that
 *   reaches Python, and every new CPU run, forgets the entry.
 * - a fast timer's CNT is read here too, from the anchors Python hands over (the counter runs
 *   on from cnt0 at cycle c0): the serial shim reads its microsecond timer after every interrupt.
 */


size_t hb_wires_size(void) { return sizeof(hb_wires); }

static int timer_raise(hb_state *st, int slot)
{
    hb_wires *w = st->wires;
    const int k = w->raise_ft[slot];
    if (k < 0) return 0;
    w->ft_uif[k] = 1u;
    w->ft_updates[k]++;
    if (w->ft_uie[k]) hb_set_level(st, w->ft_irq[k], 1);
    return 1;
}

static int gray_position(uint32_t odr, uint32_t a, uint32_t b)
{
    const int la = (odr & a) != 0, lb = (odr & b) != 0;
    return la ? (lb ? 2 : 1) : (lb ? 3 : 0);
}

/* The quadrature lines' ODR bits become `odr` at the current cycle. */
void hb_qw_set(hb_state *st, uint32_t odr)
{
    hb_wires *w = st->wires;
    const uint32_t mask = w->qw_a | w->qw_b;
    const uint32_t old = w->qw_odr;
    odr &= mask;
    w->qw_odr = odr;
    if (!w->qw_enabled || old == odr) return;
    const int d = (gray_position(odr, w->qw_a, w->qw_b) - gray_position(old, w->qw_a, w->qw_b)) & 3;
    if (d == 1) w->qw_edges++;
    else if (d == 3) w->qw_edges--;
    else { w->qw_glitches++; return; }
    const uint32_t i = (uint32_t)(w->qw_n & (QW_RING - 1u));
    w->qw_at[i] = st->cycles;
    w->qw_count[i] = w->qw_edges;
    w->qw_n++;
}

/* The edge count at `cycle` (the last logged edge at or before it). */
int64_t hb_qw_edges_at(const hb_wires *w, uint64_t cycle)
{
    const uint64_t n = w->qw_n;
    if (n == 0) return 0;
    uint64_t lo = n > QW_RING ? n - QW_RING : 0, hi = n;   /* [lo, hi): kept entries */
    if (w->qw_at[lo & (QW_RING - 1u)] > cycle) {
        return lo == 0 ? 0 : w->qw_count[lo & (QW_RING - 1u)];   /* older than the ring: its oldest */
    }
    while (hi - lo > 1) {
        const uint64_t mid = lo + (hi - lo) / 2;
        if (w->qw_at[mid & (QW_RING - 1u)] <= cycle) lo = mid;
        else hi = mid;
    }
    return w->qw_count[lo & (QW_RING - 1u)];
}


/* ---- USART character paths (hb_usart) ------------------------------------------------------
 *
 * The same model as usart.py (see its docstring), for every register read, SR and DR word
 * writes and CR1 writes that change only interrupt enables (the IDLE flag included), while Python
 * has handed the USART over (its configuration steady: every other access,
 * an RCC write and a clock change take it back first). Characters on the way in come from Python
 * with their stop bit's cycle (hb_usart_receive); characters sent are logged with the cycle their
 * stop bit ended, and Python hands them on after the CPU run (hb_usart_tx_take). A DR write over
 * a character still waiting in DR (a rule warning) and sub-word writes go on to Python. */
enum { US_PE = 1, US_FE = 2, US_NF = 4, US_ORE = 8, US_IDLE = 16, US_RXNE = 32, US_TC = 64, US_TXE = 128 };

static int us_line(uint32_t sr, uint32_t cr1)
{
    return ((cr1 & (1u << 7)) && (sr & US_TXE)) || ((cr1 & (1u << 6)) && (sr & US_TC)) ||
           ((cr1 & (1u << 5)) && (sr & (US_RXNE | US_ORE))) || ((cr1 & (1u << 4)) && (sr & US_IDLE)) ||
           ((cr1 & (1u << 8)) && (sr & US_PE));
}

void hb_usart_irq(hb_state *st, int slot)
{
    hb_usart *u = &st->wires->us[slot];
    const uint32_t sr = u->sr, cr1 = u->cr1;
    const int line = us_line(sr, cr1);
    hb_set_level(st, u->irq, line);
    int has = 0;
    uint64_t at = 0;
    if (!line && u->shifting >= 0) {
        /* When the shift register empties: TXE if a character waits in DR, TC once that one is out
         * too; TC at once if none waits. */
        if (u->holding >= 0) {
            const uint32_t after = sr | US_TXE;
            if (us_line(after, cr1)) { has = 1; at = u->shift_end; }
            else if (us_line(after | US_TC, cr1)) { has = 1; at = u->shift_end + u->char_cycles; }
        } else if (us_line(sr | US_TC, cr1)) {
            has = 1; at = u->shift_end;
        }
    }
    if (!line && u->rx_head != u->rx_tail && us_line(sr | US_RXNE, cr1)) {
        const uint64_t arrives = u->rx_at[u->rx_tail & (US_RING - 1u)];
        if (!has || arrives < at) at = arrives;
        has = 1;
    }
    if (!line && u->idle_at && !(sr & US_IDLE) && us_line(sr | US_IDLE, cr1) &&
        (u->rx_head == u->rx_tail || u->rx_at[u->rx_tail & (US_RING - 1u)] >= u->idle_at + u->char_cycles)) {
        /* The idle frame completes before the next character on the way starts. */
        if (!has || u->idle_at < at) at = u->idle_at;
        has = 1;
    }
    if ((uint32_t)has != u->has_raise || (has && at != u->raise_at)) {
        u->has_raise = (uint32_t)has;
        u->raise_at = at;
        hb_schedule_raise(st, slot, has ? u->irq : -1, at, 0);
    }
}

static void us_shift(hb_usart *u, int byte, uint64_t start)
{
    u->shifting = byte;
    u->shift_end = start + u->char_cycles;
    u->sr &= ~(uint32_t)US_TC;
}

/* Send the characters whose stop bit has passed by now; 1 if any was. */
static int us_catch_up(hb_state *st, hb_usart *u)
{
    if (u->shifting < 0 || u->shift_end > st->cycles) return 0;
    st->wires->us_tx_pending |= 1u << (u - st->wires->us);
    while (u->shifting >= 0 && u->shift_end <= st->cycles) {
        const uint32_t i = (uint32_t)(u->tx_head & (US_RING - 1u));
        u->tx_at[i] = u->shift_end;
        u->tx_byte[i] = (uint32_t)u->shifting;
        u->tx_head++;
        u->shifting = -1;
        u->tx_bytes++;
        if (u->holding >= 0) {
            const int next = u->holding;
            u->holding = -1;
            u->sr |= US_TXE;
            us_shift(u, next, u->shift_end);
        } else {
            u->sr |= US_TC;
        }
    }
    /* The log nearly full: end the CPU run soon, so Python hands them on. */
    if (u->tx_head - u->tx_tail > US_RING - 64u) {
        st->wires->us_tx_full |= 1u << (u - st->wires->us);
        if (st->deadline > st->cycles) st->deadline = st->cycles;
    }
    return 1;
}

/* Take in the characters on the way whose stop bit has passed, and the idle line (RM0390 27.6.1
 * IDLE: an idle frame, one character time of the line high, after a received character; armed
 * again only by the next one); 1 if anything changed. */
static int us_rx_catch_up(hb_state *st, int slot)
{
    hb_usart *u = &st->wires->us[slot];
    int changed = 0;
    while (u->rx_head != u->rx_tail && u->rx_at[u->rx_tail & (US_RING - 1u)] <= st->cycles) {
        const uint64_t at = u->rx_at[u->rx_tail & (US_RING - 1u)];
        const uint32_t byte = u->rx_byte[u->rx_tail & (US_RING - 1u)];
        u->rx_tail++;
        if (u->idle_at && u->idle_at + u->char_cycles <= at) u->sr |= US_IDLE;   /* idle before its start bit */
        u->idle_at = at + u->char_cycles;
        if (u->sr & US_RXNE) {
            u->sr |= US_ORE;   /* the new character is lost */
            u->rx_lost++;
        } else {
            u->rx_data = byte;
            u->sr |= US_RXNE;
        }
        changed = 1;
    }
    if (u->idle_at && u->idle_at <= st->cycles &&
        (u->rx_head == u->rx_tail || u->rx_at[u->rx_tail & (US_RING - 1u)] >= u->idle_at + u->char_cycles)) {
        u->sr |= US_IDLE;
        u->idle_at = 0;
        changed = 1;
    }
    if (!changed) return 0;
    hb_usart_irq(st, slot);
    return 1;
}

/* The end of a CPU run: what has happened by now (no interrupt update, as usart.py). */
void hb_usart_settle(hb_state *st, int slot)
{
    us_rx_catch_up(st, slot);
    us_catch_up(st, &st->wires->us[slot]);
}

/* hb_usart_settle for every handed-over USART: the slots with sent characters to take (a bit each). */
uint64_t hb_usarts_settle(hb_state *st)
{
    for (int k = 0; k < US_SLOTS; ++k) {
        if (st->wires->us[k].handed) hb_usart_settle(st, k);
    }
    return st->wires->us_tx_pending;
}

/* `n` characters on the way in, character i's stop bit at at0 + i * step; -1 (none taken) if
 * the queue has no room for all of them. */
int hb_usart_receive(hb_state *st, int slot, uint64_t at0, uint64_t step, const uint8_t *data, int n)
{
    hb_wires *w = st->wires;
    hb_usart *u = &w->us[slot];
    if (n <= 0) return 0;
    if (u->rx_head - u->rx_tail + (uint64_t)n > US_RING) return -1;
    const int first = u->rx_head == u->rx_tail;
    for (int i = 0; i < n; ++i) {
        const uint32_t k = (uint32_t)(u->rx_head & (US_RING - 1u));
        u->rx_at[k] = at0 + (uint64_t)i * step;
        u->rx_byte[k] = data[i];
        u->rx_head++;
    }
    w->rc_gen[slot] = w->gen - 1u;   /* a cached SR timeline (from before the hand-over) did not know of them */
    if (first) hb_usart_irq(st, slot);
    return n;
}

/* Characters sent since the last call: up to `max` (stop bit cycle, byte), oldest first. */
int hb_usart_tx_take(hb_state *st, int slot, uint64_t *at, uint8_t *bytes, int max)
{
    hb_usart *u = &st->wires->us[slot];
    int n = 0;
    while (u->tx_tail != u->tx_head && n < max) {
        const uint32_t k = (uint32_t)(u->tx_tail & (US_RING - 1u));
        at[n] = u->tx_at[k];
        bytes[n] = (uint8_t)u->tx_byte[k];
        u->tx_tail++;
        n++;
    }
    if (u->tx_tail == u->tx_head) st->wires->us_tx_pending &= ~(1ull << slot);
    st->wires->us_tx_full &= ~(1ull << slot);
    return n;
}

/* The handed-over USART whose register word this is, or -1. */
static int us_slot(const hb_wires *w, uint32_t word)
{
    for (int k = 0; k < US_SLOTS; ++k) {
        const hb_usart *u = &w->us[k];
        if (u->handed && word >= u->base && word <= u->base + 0x18u) return k;
    }
    return -1;
}

#define US_CR1_INTERRUPT_ENABLES 0x1F0u   /* PEIE, TXEIE, TCIE, RXNEIE, IDLEIE */

static uint32_t usart_read(hb_state *st, int slot, uint32_t reg)
{
    hb_usart *u = &st->wires->us[slot];
    if (reg == 0xCu) return u->cr1;
    if (reg == 0x8u) return u->brr;
    if (reg == 0x10u) return u->cr2;
    if (reg == 0x14u) return u->cr3;
    if (reg == 0x18u) return u->gtpr;
    if (reg == 0u) {
        int changed = us_rx_catch_up(st, slot);
        if (us_catch_up(st, u)) { hb_usart_irq(st, slot); changed = 1; }
        if (!u->sr_read) changed = 1;
        u->sr_read = 1;
        /* A read that changed nothing is part of a pure busy wait (a TXE poll): count it as
         * the read cache counts its answers. */
        if (changed) st->changes++;
        st->wires->cached_reads++;
        return u->sr;
    }
    us_rx_catch_up(st, slot);
    uint32_t sr = u->sr & ~(uint32_t)US_RXNE;
    if (u->sr_read) sr &= ~(uint32_t)(US_ORE | US_NF | US_FE | US_PE | US_IDLE);
    u->sr_read = 0;
    u->sr = sr;
    hb_usart_irq(st, slot);
    st->changes++;
    return u->rx_data;
}

/* 1 if handled here, 0: Python takes it (and the USART back). */
static int usart_write(uc_engine *uc, hb_state *st, int slot, uint32_t reg, unsigned size, uint32_t value)
{
    hb_usart *u = &st->wires->us[slot];
    if (size != 4 || reg > 0xCu || reg == 0x8u) return 0;
    if (reg == 0xCu) {
        /* Only interrupt enables change (HAL_UART_Transmit_IT, the IRQ handler): the line is
         * recomputed here; anything else reconfigures the USART and goes to Python. */
        const uint32_t v = value & 0xBFFFu;
        if ((v ^ u->cr1) & ~US_CR1_INTERRUPT_ENABLES) return 0;
        us_rx_catch_up(st, slot);
        us_catch_up(st, u);
        u->cr1 = v;
        hb_usart_irq(st, slot);
        st->changes++;
        return 1;
    }
    if (reg == 0u) {   /* rc_w0 for RXNE and TC, the others read-only */
        us_rx_catch_up(st, slot);
        us_catch_up(st, u);
        u->sr &= value | ~(uint32_t)(US_RXNE | US_TC);
        hb_usart_irq(st, slot);
        return 1;
    }
    us_catch_up(st, u);
    const int byte = (int)(value & u->data_mask);
    if (u->shifting >= 0 && u->holding >= 0) {
        /* DR written with TXE = 0: the waiting character is overwritten (a firmware that never
         * polls TXE does this every write). Counted here with the first PC, warned by Python
         * once per PC with the count: a write costs no Python call. */
        u->holding = byte;
        if (!u->overwrite_pc) uc_reg_read(uc, UC_ARM_REG_PC, &u->overwrite_pc);
        u->overwrites++;
        if (u->sr_read) u->sr &= ~(uint32_t)US_TC;
        return 1;
    }
    if (u->sr_read) u->sr &= ~(uint32_t)US_TC;
    if (u->shifting < 0) {
        us_shift(u, byte, st->cycles);
    } else {
        u->holding = byte;
        u->sr &= ~(uint32_t)US_TXE;
    }
    hb_usart_irq(st, slot);
    return 1;
}

/* An access that reaches Python may change its own peripheral (1 KB block) only. */
static void forget_block(hb_wires *w, uint32_t offset)
{
    for (int k = 0; k < RC_SLOTS; ++k) {
        if ((w->rc_addr[k] >> 10) == (offset >> 10)) w->rc_gen[k] = w->gen - 1u;
    }
}

static uint64_t wired_read(uc_engine *uc, uint64_t offset, unsigned size, void *user)
{
    hb_state *st = (hb_state *)user;
    hb_wires *w = st->wires;
    const uint32_t word = (uint32_t)offset & ~3u;
    const uint32_t bytes = size >= 4 ? 0xFFFFFFFFu : ((1u << (8u * size)) - 1u);
    const int us = us_slot(w, word);
    if (us >= 0) {
        w->fast_writes++;
        return (usart_read(st, us, word - w->us[us].base) >> (8u * (offset & 3u))) & bytes;
    }
    for (int k = 0; k < RC_SLOTS; ++k) {
        if (w->rc_gen[k] == w->gen && w->rc_addr[k] == word) {
            for (int i = 0; i < RC_STAGES; ++i) {
                if (st->cycles < w->rc_until[k][i]) {
                    w->cached_reads++;
                    w->rc_seen[k] = 1u;
                    return (w->rc_value[k][i] >> (8u * (offset & 3u))) & bytes;
                }
            }
        }
    }
    st->changes++;     /* time-dependent or from Python: not a pure busy wait */
    for (int k = 0; k < FT_SLOTS; ++k) {
        if (w->ft_sr[k] && word == w->ft_cnt[k] && st->cycles >= w->ft_c0[k]) {
            const unsigned __int128 ticks = (unsigned __int128)(st->cycles - w->ft_c0[k]) * w->ft_num[k] / w->ft_den[k];
            const uint64_t cnt = (uint64_t)((w->ft_cnt0[k] + ticks / w->ft_div[k]) % w->ft_mod[k]);
            w->fast_writes++;
            return (cnt >> (8u * (offset & 3u))) & bytes;
        }
    }
    forget_block(w, word);   /* Python may change this peripheral: forget what is cached of it */
    return w->py_read(uc, offset, size, NULL);
}

static void wired_write(uc_engine *uc, uint64_t offset, unsigned size, uint64_t value, void *user)
{
    hb_state *st = (hb_state *)user;
    hb_wires *w = st->wires;
    const int us = us_slot(w, (uint32_t)offset & ~3u);
    if (us >= 0 && !(offset & 3u) && usart_write(uc, st, us, (uint32_t)offset - w->us[us].base, size, (uint32_t)value)) {
        w->fast_writes++;
        return;
    }
    for (int k = 0; k < FT_SLOTS; ++k) {
        if (w->ft_sr[k] && offset == w->ft_sr[k]) {
            w->ft_uif[k] &= (uint32_t)value & 1u;   /* rc_w0; the model sets no other SR flag */
            hb_set_level(st, w->ft_irq[k], (int)(w->ft_uif[k] & w->ft_uie[k]));
            w->fast_writes++;
            return;
        }
    }
    if (w->qw_bsrr && (offset & ~3ull) == w->qw_bsrr) {
        const uint32_t bytes = size >= 4 ? 0xFFFFFFFFu : ((1u << (8u * size)) - 1u);
        const uint32_t v = ((uint32_t)value & bytes) << (8u * (offset & 3u));
        const uint32_t mask = w->qw_a | w->qw_b;
        const uint32_t set = v & mask, reset = (v >> 16) & mask;
        if (set | reset) hb_qw_set(st, (w->qw_odr & ~reset) | set);
        const uint32_t rest = v & ~(mask | mask << 16);
        w->fast_writes++;
        if (rest) { forget_block(w, w->qw_bsrr); w->py_write(uc, w->qw_bsrr, 4, rest, NULL); }
        return;
    }
    forget_block(w, (uint32_t)offset);
    w->py_write(uc, offset, size, value, NULL);
}

/* Map the peripheral region through the fast paths; the Python callbacks take everything else. */
int hb_map_wired(uc_engine *uc, hb_state *st, hb_wires *w, uint64_t base, uint64_t size, py_read_fn read,
                 py_write_fn write)
{
    w->py_read = read;
    w->py_write = write;
    for (int i = 0; i < 8; ++i) w->raise_ft[i] = -1;
    st->wires = w;
    return (int)uc_mmio_map(uc, base, (size_t)size, wired_read, st, wired_write, st);
}

/* ---- The system control space (PPB, 0xE000_0000-0xE00F_FFFF) -----------------------------
 *
 * SCB_ICSR (PM0214 4.4.3) from the exception state: VECTACTIVE the running exception,
 * RETTOBASE when at most one is active, VECTPENDING the best pending one, ISRPENDING any IRQ
 * pending, PENDSTSET, PENDSVSET, NMIPENDSET; a write pends or unpends NMI, PendSV and SysTick.
 * The same as SCB.read_ICSR / write_ICSR in system.py, which stays the reference (ppb_fast 0). */
#define PPB_ICSR 0xED04u

uint32_t hb_icsr_read(const hb_state *st)
{
    uint32_t v = st->n_active ? (uint32_t)st->active[st->n_active - 1] : 0u;
    if (st->best_n >= 0) v |= (uint32_t)st->best_n << 12;
    if ((st->pending[0] >> 16) | st->pending[1] | st->pending[2] | st->pending[3] | st->pending[4]) v |= 1u << 22;
    if (st->n_active <= 1) v |= 1u << 11;
    v |= (st->pending[0] >> 14 & 1u) << 28 | (st->pending[0] >> 15 & 1u) << 26 | (st->pending[0] >> 2 & 1u) << 31;
    return v;
}

void hb_icsr_write(hb_state *st, uint32_t value)
{
    if (value >> 31 & 1u) hb_pend(st, 2, 1);
    if (value >> 28 & 1u) hb_pend(st, 14, 1);
    else if (value >> 27 & 1u) hb_pend(st, 14, 0);
    if (value >> 26 & 1u) hb_pend(st, 15, 1);
    else if (value >> 25 & 1u) hb_pend(st, 15, 0);
}

static uint64_t ppb_read(uc_engine *uc, uint64_t offset, unsigned size, void *user)
{
    hb_state *st = (hb_state *)user;
    if (st->ppb_fast && offset == PPB_ICSR && size == 4) {
        st->ppb_fast_accesses++;
        return hb_icsr_read(st);
    }
    return st->ppb_read(uc, offset, size, NULL);
}

static void ppb_write(uc_engine *uc, uint64_t offset, unsigned size, uint64_t value, void *user)
{
    hb_state *st = (hb_state *)user;
    if (st->ppb_fast && offset == PPB_ICSR && size == 4) {
        st->ppb_fast_accesses++;
        hb_icsr_write(st, (uint32_t)value);
        return;
    }
    st->ppb_write(uc, offset, size, value, NULL);
}

/* Map the PPB through ppb_read / ppb_write; the Python callbacks take everything but ICSR. */
int hb_map_ppb(uc_engine *uc, hb_state *st, uint64_t base, uint64_t size, py_read_fn read, py_write_fn write)
{
    st->ppb_read = read;
    st->ppb_write = write;
    st->ppb_fast = 1;
    return (int)uc_mmio_map(uc, base, (size_t)size, ppb_read, st, ppb_write, st);
}
