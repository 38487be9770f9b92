/* Host port: the port.h functions on the instance's register struct, and the exported API. */
#define _POSIX_C_SOURCE 199309L
#include "hil_host.h"

#include <time.h>

#include "port.h"

static uint64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

uint32_t port_encoder_count(void *ctx) { return ((hil_instance_t *)ctx)->regs.tim_cnt; }
uint32_t port_adc_code(void *ctx) { return ((hil_instance_t *)ctx)->regs.adc_dr; }
void port_dac_write(void *ctx, uint32_t code) { ((hil_instance_t *)ctx)->regs.dac_dhr = code & MPC_DAC_FULL_SCALE; }
void port_trigger_drive_low(void *ctx, int low) { ((hil_instance_t *)ctx)->regs.pa12_odr_low = low ? 1u : 0u; }
void port_task_timer_enable(void *ctx, int on) { ((hil_instance_t *)ctx)->regs.task_timer_en = on ? 1u : 0u; }
/* The task's compute time is this thread's CPU time (1 "cycle" = 1 ns): on a shared machine a
 * preemption inside a 2 us tick would otherwise read as a 10 ms overrun of the MCU. */
uint32_t port_cycles(void *ctx)
{
    struct timespec ts;
    (void)ctx;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec);
}
uint32_t port_cycles_per_second(void *ctx) { (void)ctx; return 1000000000u; }

void port_serial_write(void *ctx, const char *text, uint32_t length)
{
    hil_instance_t *h = ctx;
    for (uint32_t i = 0; i < length; ++i) {
        h->serial[(h->serial_head + h->serial_len) % HIL_SERIAL_BYTES] = text[i];
        if (h->serial_len < HIL_SERIAL_BYTES) {
            h->serial_len++;
        } else {
            h->serial_head = (h->serial_head + 1u) % HIL_SERIAL_BYTES;   /* drop the oldest */
        }
    }
}

uint32_t hil_instance_size(void) { return (uint32_t)sizeof(hil_instance_t); }
uint32_t hil_telemetry_size(void) { return (uint32_t)sizeof(mpc_telemetry_t); }
uint32_t hil_nx(void) { return MPC_NX; }
uint32_t hil_n_control(void) { return MPC_N_CONTROL; }
const char *hil_design_hash(void) { return MPC_DESIGN_HASH; }

void hil_power_on(hil_instance_t *h)
{
    h->regs = (hil_regs_t){0};
    h->regs.pa12_idr = 1;
    h->serial_head = 0;
    h->serial_len = 0;
    mpc_app_init(&h->app, h);
}

uint32_t hil_console(hil_instance_t *h, const char *line, char *out, uint32_t out_size)
{
    return mpc_app_console(&h->app, line, out, out_size);
}

#if MPC_N_INEQ == 0
static void copy_floats(float *dst, const float *src, uint32_t n)
{
    for (uint32_t i = 0; i < n; ++i) {
        dst[i] = src[i];
    }
}
#endif

uint32_t hil_load_design(hil_instance_t *h, const float *aobs, const float *bobs, const float *lo,
                         const float *nxv, float nuv, const float *g_z1t, const float *g_step,
                         const float *k_z1t, const float *k_step, const float *h_mat, const float *h_inv)
{
    (void)h;   /* the arrays are the build's (one instance per library in the bench) */
#if MPC_N_INEQ > 0
    (void)aobs; (void)bobs; (void)lo; (void)nxv; (void)nuv; (void)g_z1t; (void)g_step; (void)k_z1t;
    (void)k_step; (void)h_mat; (void)h_inv;
    return 1u;
#else
    copy_floats(&MPC_AOBS[0][0], aobs, MPC_NX * MPC_NX);
    copy_floats(MPC_BOBS, bobs, MPC_NX);
    copy_floats(&MPC_LO[0][0], lo, MPC_NX * MPC_NY);
    copy_floats(MPC_NXV, nxv, MPC_NX);
    MPC_NUV = nuv;
    copy_floats(&MPC_G_Z1T[0][0], g_z1t, MPC_NZ * MPC_N_CONTROL);
    copy_floats(&MPC_G_STEP[0][0], g_step, MPC_N_PREVIEW * MPC_N_CONTROL);
    copy_floats(&MPC_K_Z1T[0][0], k_z1t, MPC_NZ * MPC_N_CONTROL);
    copy_floats(&MPC_K_STEP[0][0], k_step, MPC_N_PREVIEW * MPC_N_CONTROL);
    copy_floats(&MPC_H[0][0], h_mat, MPC_N_CONTROL * MPC_N_CONTROL);
    copy_floats(&MPC_H_INV[0][0], h_inv, MPC_N_CONTROL * MPC_N_CONTROL);
    return 0u;
#endif
}

uint32_t hil_n_ref_steps(void) { return MPC_N_REF_STEPS; }

void hil_load_reference(hil_instance_t *h, const int32_t *ticks, const float *values)
{
    (void)h;
    for (uint32_t i = 0; i < MPC_N_REF_STEPS; ++i) {
        MPC_REF_TICK[i] = ticks[i];
        MPC_REF_VALUE[i] = values[i];
    }
}

void hil_tick(hil_instance_t *h, mpc_telemetry_t *out)
{
    *out = *mpc_app_tick(&h->app);
}

uint32_t hil_serial_read(hil_instance_t *h, char *out, uint32_t out_size)
{
    uint32_t n = 0;
    while (h->serial_len > 0 && n + 1 < out_size) {
        out[n++] = h->serial[h->serial_head];
        h->serial_head = (h->serial_head + 1u) % HIL_SERIAL_BYTES;
        h->serial_len--;
    }
    if (out_size > 0) {
        out[n] = '\0';
    }
    return n;
}

float hil_theta_rad(uint32_t adc_code) { return mpc_theta_rad(adc_code); }
uint32_t hil_volts_to_dac(float u_volts) { return mpc_volts_to_dac(u_volts); }
int32_t hil_count_delta(uint32_t cnt, uint32_t last_cnt) { return mpc_count_delta(cnt, last_cnt); }

double hil_qp_bench(const float *g, uint32_t n_problems, uint32_t repeats, float *u1_out, int32_t *iterations_out)
{
    static mpc_core_t core;
    uint64_t total = 0;
    if (repeats == 0) {
        repeats = 1;
    }
    for (uint32_t r = 0; r < repeats; ++r) {
        mpc_core_reset(&core);
        /* Time the whole pass (one clock read per pass, not per solve: these solves take ~100 ns). */
        const uint64_t t0 = now_ns();
        for (uint32_t p = 0; p < n_problems; ++p) {
            box_qp_shift_status(MPC_N_CONTROL, core.status, core.warm);
            const box_qp_result_t res = box_qp_solve(&core.qp, &g[(uint64_t)p * MPC_N_CONTROL], core.warm, core.u,
                                                     core.status);
            if (r == 0) {
                u1_out[p] = core.u[0];
                iterations_out[p] = res.converged ? res.iterations : -res.iterations;
            }
        }
        total += now_ns() - t0;
    }
    return (double)total / ((double)n_problems * (double)repeats);
}
