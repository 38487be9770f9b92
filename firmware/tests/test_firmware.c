/* Host unit tests of the firmware core and application (run by `make test` and, under
 * AddressSanitizer + UBSan, by `make test-sanitize`; pytest runs the latter). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "box_qp.h"
#include "hil_host.h"
#include "mpc_app.h"

static int failures;

#define CHECK(cond)                                                                  \
    do {                                                                             \
        if (!(cond)) {                                                               \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
            failures++;                                                              \
        }                                                                            \
    } while (0)

/* xorshift PRNG: deterministic test problems without libc's rand state. */
static uint32_t rng_state = 12345u;
static float rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return (float)(rng_state >> 8) / 16777216.0f * 2.0f - 1.0f;   /* [-1, 1) */
}

#define NS 4

static float cost(const float *H, const float *g, const float *u, int n)
{
    float c = 0.0f;
    for (int i = 0; i < n; ++i) {
        float s = 0.0f;
        for (int j = 0; j < n; ++j) {
            s += H[i * n + j] * u[j];
        }
        c += 0.5f * u[i] * s + g[i] * u[i];
    }
    return c;
}

/* 4x4 inverse by Gauss-Jordan in double (test helper only). */
static void invert(const float *a, float *inv, int n)
{
    double m[NS][2 * NS];
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            m[i][j] = a[i * n + j];
            m[i][n + j] = i == j ? 1.0 : 0.0;
        }
    }
    for (int c = 0; c < n; ++c) {
        const double p = m[c][c];
        for (int j = 0; j < 2 * n; ++j) {
            m[c][j] /= p;
        }
        for (int r = 0; r < n; ++r) {
            if (r != c) {
                const double f = m[r][c];
                for (int j = 0; j < 2 * n; ++j) {
                    m[r][j] -= f * m[c][j];
                }
            }
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            inv[i * n + j] = (float)m[i][n + j];
        }
    }
}

/* The exact minimiser by enumerating all 3^n active sets and keeping the best feasible KKT point. */
static float brute_force_cost(const float *H, const float *g, const float *lo, const float *hi, int n)
{
    float best = INFINITY;
    int combos = 1;
    for (int i = 0; i < n; ++i) {
        combos *= 3;
    }
    for (int c = 0; c < combos; ++c) {
        int st[NS], code = c, nf = 0, fi[NS];
        float u[NS];
        for (int i = 0; i < n; ++i) {
            st[i] = code % 3 - 1;
            code /= 3;
            u[i] = st[i] < 0 ? lo[i] : (st[i] > 0 ? hi[i] : 0.0f);
            if (st[i] == 0) {
                fi[nf++] = i;
            }
        }
        if (nf > 0) {
            float hff[NS * NS], inv[NS * NS], rhs[NS];
            for (int a = 0; a < nf; ++a) {
                rhs[a] = -g[fi[a]];
                for (int k = 0; k < n; ++k) {
                    if (st[k] != 0) {
                        rhs[a] -= H[fi[a] * n + k] * u[k];
                    }
                }
                for (int b = 0; b < nf; ++b) {
                    hff[a * nf + b] = H[fi[a] * n + fi[b]];
                }
            }
            invert(hff, inv, nf);
            for (int a = 0; a < nf; ++a) {
                float s = 0.0f;
                for (int b = 0; b < nf; ++b) {
                    s += inv[a * nf + b] * rhs[b];
                }
                u[fi[a]] = s;
            }
        }
        int feasible = 1;
        for (int i = 0; i < n; ++i) {
            feasible = feasible && u[i] >= lo[i] - 1e-5f && u[i] <= hi[i] + 1e-5f;
        }
        if (feasible) {
            best = fminf(best, cost(H, g, u, n));
        }
    }
    return best;
}

static void random_problem(float *H, float *H_inv, float *g, float *lo, float *hi, int n)
{
    float a[NS * NS];
    for (int i = 0; i < n * n; ++i) {
        a[i] = rnd();
    }
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            float s = i == j ? 0.5f : 0.0f;
            for (int k = 0; k < n; ++k) {
                s += a[i * n + k] * a[j * n + k];
            }
            H[i * n + j] = s;
        }
        g[i] = 3.0f * rnd();
        lo[i] = -1.0f + 0.5f * rnd();
        hi[i] = lo[i] + 0.2f + fabsf(rnd());
    }
    invert(H, H_inv, n);
}

static void test_box_qp_matches_brute_force(void)
{
    float H[NS * NS], H_inv[NS * NS], g[NS], lo[NS], hi[NS], u[NS], work[BOX_QP_WORK_FLOATS(NS)];
    int8_t status[NS], warm[NS];
    int16_t iwork[BOX_QP_WORK_INTS(NS)];
    int constrained = 0;
    for (int trial = 0; trial < 500; ++trial) {
        random_problem(H, H_inv, g, lo, hi, NS);
        box_qp_t qp = {NS, H, H_inv, lo, hi, 50, 1e-5f, work, iwork};
        for (int i = 0; i < NS; ++i) {
            warm[i] = (int8_t)((trial + i) % 3 - 1);   /* arbitrary warm starts must not matter */
        }
        const box_qp_result_t r = box_qp_solve(&qp, g, trial % 2 ? warm : NULL, u, status);
        CHECK(r.converged);
        constrained += r.iterations > 0;
        for (int i = 0; i < NS; ++i) {
            CHECK(u[i] >= lo[i] && u[i] <= hi[i]);
        }
        const float best = brute_force_cost(H, g, lo, hi, NS);
        CHECK(fabsf(cost(H, g, u, NS) - best) <= 1e-4f * (1.0f + fabsf(best)));
    }
    CHECK(constrained > 100);   /* the random problems do exercise the active set */
}

static void test_box_qp_without_inverse_matches_brute_force(void)
{
    /* H_inv = NULL (the firmware's dual of general inequalities): start from 0, free side only. */
    float H[NS * NS], H_inv[NS * NS], g[NS], lo[NS], hi[NS], u[NS], work[BOX_QP_WORK_FLOATS(NS)];
    int8_t status[NS];
    int16_t iwork[BOX_QP_WORK_INTS(NS)];
    for (int trial = 0; trial < 300; ++trial) {
        random_problem(H, H_inv, g, lo, hi, NS);
        for (int i = 0; i < NS; ++i) {
            lo[i] = 0.0f;                      /* multipliers: lambda >= 0, no upper bound */
            hi[i] = trial % 2 ? INFINITY : 1.0f;
        }
        box_qp_t qp = {NS, H, NULL, lo, hi, 50, 1e-5f, work, iwork};
        const box_qp_result_t r = box_qp_solve(&qp, g, NULL, u, status);
        CHECK(r.converged);
        for (int i = 0; i < NS; ++i) {
            CHECK(u[i] >= lo[i] && u[i] <= hi[i]);
        }
        float hi_brute[NS];
        for (int i = 0; i < NS; ++i) {
            hi_brute[i] = trial % 2 ? 1e6f : 1.0f;
        }
        const float best = brute_force_cost(H, g, lo, hi_brute, NS);
        CHECK(fabsf(cost(H, g, u, NS) - best) <= 1e-4f * (1.0f + fabsf(best)));
    }
}

static void test_box_qp_iteration_cap_stays_feasible(void)
{
    float H[NS * NS], H_inv[NS * NS], g[NS], lo[NS], hi[NS], u[NS], work[BOX_QP_WORK_FLOATS(NS)];
    int8_t status[NS];
    int16_t iwork[BOX_QP_WORK_INTS(NS)];
    int capped = 0;
    for (int trial = 0; trial < 200; ++trial) {
        random_problem(H, H_inv, g, lo, hi, NS);
        box_qp_t qp = {NS, H, H_inv, lo, hi, 1, 1e-5f, work, iwork};
        const box_qp_result_t r = box_qp_solve(&qp, g, NULL, u, status);
        capped += !r.converged;
        CHECK(r.iterations <= 1);
        for (int i = 0; i < NS; ++i) {
            CHECK(u[i] >= lo[i] && u[i] <= hi[i]);
        }
    }
    CHECK(capped > 0);
    /* NaN in g: no NaN out, still inside the box. */
    g[0] = NAN;
    box_qp_t qp = {NS, H, H_inv, lo, hi, 5, 1e-5f, work, iwork};
    (void)box_qp_solve(&qp, g, NULL, u, status);
    for (int i = 0; i < NS; ++i) {
        CHECK(u[i] >= lo[i] && u[i] <= hi[i]);
    }
}

/* The design's QP (N variables) with g scaled so that many bounds are active, from random warm
 * starts: the solution satisfies the KKT conditions (checked in double), whichever side the
 * factor is on and however often the iterations switch sides. */
static void test_box_qp_kkt_on_the_design_qp(void)
{
    enum { N = MPC_N_CONTROL };
    static float work[BOX_QP_WORK_FLOATS(N)];
    static int16_t iwork[BOX_QP_WORK_INTS(N)];
    float lo[N], hi[N], g[N], u[N];
    int8_t status[N], warm[N];
    int many = 0;
    for (int i = 0; i < N; ++i) {
        lo[i] = MPC_U_MIN;
        hi[i] = MPC_U_MAX;
    }
    box_qp_t qp = {N, &MPC_H[0][0], &MPC_H_INV[0][0], lo, hi, 100, 1e-5f, work, iwork};
    for (int trial = 0; trial < 600; ++trial) {
        static const float scales[] = {0.02f, 0.1f, 0.3f, 1.0f, 5.0f, 100.0f};
        const float scale = scales[trial % 6];
        float g_max = 0.0f;
        for (int i = 0; i < N; ++i) {
            g[i] = scale * rnd();
            g_max = fabsf(g[i]) > g_max ? fabsf(g[i]) : g_max;
            warm[i] = (int8_t)(trial % 3 == 0 ? 0 : (int)(rng_state % 3u) - 1);
        }
        const box_qp_result_t r = box_qp_solve(&qp, g, warm, u, status);
        CHECK(r.converged);
        int active = 0;
        for (int i = 0; i < N; ++i) {
            double grad = (double)g[i];
            for (int j = 0; j < N; ++j) {
                grad += (double)MPC_H[i][j] * (double)u[j];
            }
            const double tol = 2e-5 * (1.0 + (double)g_max);
            CHECK(u[i] >= lo[i] && u[i] <= hi[i]);
            if (status[i] == BOX_QP_FREE) {
                CHECK(fabs(grad) <= tol);
            } else {
                active++;
                CHECK(u[i] == (status[i] == BOX_QP_AT_LOWER ? lo[i] : hi[i]));
                CHECK((status[i] == BOX_QP_AT_LOWER ? grad : -grad) >= -tol);
            }
        }
        many += active >= N / 2;
    }
    CHECK(many > 60 && many < 540);   /* few and many bounds: both sides and the switch at n / 2 */
}

/* mpc_predict: the steps it keeps rebuild v* at every preview index, and its u_unc is -H^-1 g
 * for the g of mpc_compute_g (the two sets of gains folded offline agree). */
static void test_prediction_matches_the_reference_and_g(void)
{
    static mpc_core_t core;
    mpc_core_reset(&core);
    for (int i = 0; i < MPC_NX; ++i) {
        core.mu[i] = 0.1f * rnd();
    }
    int32_t last_step = 0;
    for (int s = 0; s < MPC_N_REF_STEPS; ++s) {
        last_step = MPC_REF_TICK[s] > last_step ? MPC_REF_TICK[s] : last_step;
    }
    for (int32_t tick = 0; tick <= last_step + 5; ++tick) {
        mpc_predict(&core, 0.5f, tick);
        CHECK(core.z1[MPC_NX] == 0.5f);
        for (int j = 0; j < MPC_N_PREVIEW; ++j) {
            float v = 0.0f;
            for (int r = 0; r < core.n_ref; ++r) {
                v += core.ref_j[r] <= j ? core.ref_dv[r] : 0.0f;
            }
            CHECK(fabsf(v - mpc_reference(tick + j)) <= 1e-6f);
        }
        mpc_compute_g(&core);
        for (int i = 0; i < MPC_N_CONTROL; ++i) {
            double u = 0.0, scale = 1.0;
            for (int j = 0; j < MPC_N_CONTROL; ++j) {
                u -= (double)MPC_H_INV[i][j] * (double)core.g[j];
                scale += fabs((double)MPC_H_INV[i][j] * (double)core.g[j]);
            }
            CHECK(fabs(u - (double)core.u_unc[i]) <= 1e-5 * scale);
        }
    }
}

static void test_shift_status(void)
{
    const int8_t s[4] = {1, 0, -1, 1};
    int8_t w[4];
    box_qp_shift_status(4, s, w);
    CHECK(w[0] == 0 && w[1] == -1 && w[2] == 1 && w[3] == 1);
}

static void test_conversions_saturate(void)
{
    CHECK(mpc_theta_rad(0) == -MPC_POT_RANGE_RAD);
    CHECK(mpc_theta_rad(POT_FULL_SCALE) == MPC_POT_RANGE_RAD);
    CHECK(mpc_theta_rad(POT_FULL_SCALE + 1000u) == MPC_POT_RANGE_RAD);
    CHECK(mpc_theta_rad(0xFFFFFFFFu) == MPC_POT_RANGE_RAD);
    CHECK(mpc_volts_to_dac(1e6f) == MPC_DAC_FULL_SCALE);
    CHECK(mpc_volts_to_dac(-1e6f) == 0u);
    CHECK(mpc_volts_to_dac(INFINITY) == MPC_DAC_FULL_SCALE);
    CHECK(mpc_volts_to_dac(NAN) == mpc_volts_to_dac(0.0f));
    CHECK(mpc_volts_to_dac(0.0f) == (MPC_DAC_FULL_SCALE + 1u) / 2u);   /* 2047.5 rounds to even 2048 */
    CHECK(mpc_dac_to_volts(MPC_DAC_FULL_SCALE + 5u) == MPC_MOTOR_VOLTS_MAX);
}

static void test_counter_delta_wraps(void)
{
    const uint32_t m = MPC_COUNTER_MASK;
    CHECK(mpc_count_delta(5u, m - 4u) == 10);          /* forwards through the wrap */
    CHECK(mpc_count_delta(m - 4u, 5u) == -10);         /* and backwards */
    CHECK(mpc_count_delta(100u, 100u) == 0);
    CHECK(mpc_count_delta((m >> 1) + 1u, 0u) == -(int32_t)(m >> 1) - 1);   /* exactly half: negative, as the oracle */
    CHECK(mpc_count_delta(m >> 1, 0u) == (int32_t)(m >> 1));
}

static hil_instance_t inst;

static void test_app_commands_and_task(void)
{
    char out[128];
    mpc_telemetry_t tm;
    hil_power_on(&inst);
    CHECK(inst.regs.pa12_odr_low == 0 && inst.regs.task_timer_en == 0);
    CHECK(inst.regs.dac_dhr == mpc_volts_to_dac(0.0f));
    hil_console(&inst, "MPC go", out, sizeof out);
    CHECK(strcmp(out, "unknown command: MPC go\n") == 0);
    hil_console(&inst, "  mpc   START \r\n", out, sizeof out);
    CHECK(strcmp(out, "MPC started\n") == 0);
    CHECK(inst.regs.pa12_odr_low == 1 && inst.regs.task_timer_en == 1);
    /* A reply longer than the buffer is truncated, never overrun. */
    char tiny[4];
    CHECK(hil_console(&inst, "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx", tiny,
                      sizeof tiny) == 3);
    /* Position is zeroed at the first tick, then unwrapped through the 16-bit wrap. */
    uint32_t position = 65000u;
    inst.regs.adc_dr = (uint32_t)POT_FULL_SCALE / 2u;
    inst.regs.tim_cnt = position & MPC_COUNTER_MASK;
    hil_tick(&inst, &tm);
    CHECK(tm.tick == 1 && tm.phi_rad == 0.0f);
    for (int i = 0; i < 30; ++i) {
        position += 900u;
        inst.regs.tim_cnt = position & MPC_COUNTER_MASK;
        hil_tick(&inst, &tm);
    }
    CHECK(fabsf(tm.phi_rad - 30.0f * 900.0f * MPC_RAD_PER_COUNT) < 1e-3f);
    CHECK(inst.regs.dac_dhr == mpc_volts_to_dac(inst.app.u0) || tm.u_next_volts == inst.app.u0);
    /* The task emits the stored u1 at the next tick. */
    const float stored = tm.u_next_volts;
    hil_tick(&inst, &tm);
    CHECK(inst.regs.dac_dhr == mpc_volts_to_dac(stored));
    CHECK(tm.u_next_volts >= MPC_U_MIN && tm.u_next_volts <= MPC_U_MAX);
    /* It prints its compute time per tick. */
    char serial[8192];
    hil_serial_read(&inst, serial, sizeof serial);
    CHECK(strstr(serial, "MPC 32: ") != NULL && strstr(serial, " us, qp ") != NULL);
    hil_console(&inst, "MPC stop", out, sizeof out);
    CHECK(strcmp(out, "MPC stopped\n") == 0);
    CHECK(inst.regs.pa12_odr_low == 0 && inst.regs.task_timer_en == 0 && inst.regs.dac_dhr == mpc_volts_to_dac(0.0f));
}

int main(void)
{
    test_box_qp_matches_brute_force();
    test_box_qp_without_inverse_matches_brute_force();
    test_box_qp_iteration_cap_stays_feasible();
    test_box_qp_kkt_on_the_design_qp();
    test_prediction_matches_the_reference_and_g();
    test_shift_status();
    test_conversions_saturate();
    test_counter_delta_wraps();
    test_app_commands_and_task();
    if (failures) {
        fprintf(stderr, "firmware unit tests: %d check(s) failed\n", failures);
        return 1;
    }
    printf("firmware unit tests: all passed (design %s, N = %d, MPC_N_INEQ = %d)\n", MPC_DESIGN_HASH, MPC_N_CONTROL,
           MPC_N_INEQ);
    return 0;
}
