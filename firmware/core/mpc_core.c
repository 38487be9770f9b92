/* Portable MPC core: see mpc_core.h. Each step mirrors PythonFirmware.tick in hilbench/mcu/firmware.py. */
#include "mpc_core.h"

#include <math.h>
#include <stddef.h>

/* Multiplier tolerance of the active-set test, relative to 1 + max|g|: a few float32 epsilons
 * times cond(H) (about 1e2 for the default design). */
#define MPC_QP_TOL 1e-5f

void mpc_core_reset(mpc_core_t *c)
{
    for (int i = 0; i < MPC_NX; ++i) {
        c->mu[i] = 0.0f;
    }
    for (int i = 0; i < MPC_N_CONTROL; ++i) {
        c->status[i] = BOX_QP_FREE;
        c->warm[i] = BOX_QP_FREE;
        c->u[i] = 0.0f;
        c->g[i] = 0.0f;
        c->lo[i] = MPC_U_MIN;
        c->hi[i] = MPC_U_MAX;
    }
    c->qp.n = MPC_N_CONTROL;
    c->qp.H = &MPC_H[0][0];
    c->qp.H_inv = &MPC_H_INV[0][0];
    c->qp.lo = c->lo;
    c->qp.hi = c->hi;
    c->qp.max_iter = MPC_QP_MAX_ITER;
    c->qp.tol = MPC_QP_TOL;
    c->qp.work = c->qp_work;
    c->qp.iwork = c->qp_iwork;
#if MPC_N_INEQ > 0
    for (int r = 0; r < MPC_N_INEQ; ++r) {
        c->lam[r] = 0.0f;
        c->lam_status[r] = BOX_QP_AT_LOWER;
        c->lam_lo[r] = 0.0f;
        c->lam_hi[r] = INFINITY;
    }
    c->dual.n = MPC_N_INEQ;
    c->dual.H = &MPC_M_DUAL[0][0];
    c->dual.H_inv = NULL;     /* Lineq P Lineq' is singular when rows are dependent ([I; -I]) */
    c->dual.lo = c->lam_lo;
    c->dual.hi = c->lam_hi;
    c->dual.max_iter = MPC_QP_MAX_ITER;
    c->dual.tol = MPC_QP_TOL;
    c->dual.work = c->dual_work;
    c->dual.iwork = c->dual_iwork;
#endif
}

void mpc_observer_step(mpc_core_t *c, float u0, const float y[MPC_NY])
{
    float next[MPC_NX];
    for (int i = 0; i < MPC_NX; ++i) {
        float s = 0.0f;
        for (int j = 0; j < MPC_NX; ++j) {
            s += MPC_AOBS[i][j] * c->mu[j];
        }
        s += MPC_BOBS[i] * u0;
        for (int j = 0; j < MPC_NY; ++j) {
            s += MPC_LO[i][j] * y[j];
        }
        next[i] = s;
    }
    for (int i = 0; i < MPC_NX; ++i) {
        c->mu[i] = next[i];
    }
}

float mpc_reference(int32_t tick)
{
    float v = 0.0f;
    for (int i = 0; i < MPC_N_REF_STEPS; ++i) {
        if (MPC_REF_TICK[i] > tick) {
            break;
        }
        v = MPC_REF_VALUE[i];
    }
    return v;
}

void mpc_compute_g(mpc_core_t *c, float u0, int32_t tick)
{
    float *k = c->k;
    /* y_ref[j] = v*(tick + j): z*_i's state is at step k+i, its input at step k+i-1. */
    float y_prev = mpc_reference(tick);
    for (int j = 0; j < MPC_NX; ++j) {
        k[j] = c->mu[j];
    }
    k[MPC_NX] = u0;
    for (int i = 0; i < MPC_N_CONTROL; ++i) {
        const float y_next = mpc_reference(tick + i + 1);
        float *z = &k[MPC_NZ * (i + 1)];
        for (int j = 0; j < MPC_NX; ++j) {
            z[j] = MPC_NXV[j] * y_next;
        }
        z[MPC_NX] = MPC_NUV * y_prev;
        y_prev = y_next;
    }
    {
        /* z*_{N+1}: the steady state of y*_inf, taken as v* one step past the horizon. */
        const float y_inf = mpc_reference(tick + MPC_N_CONTROL + 1);
        float *z = &k[MPC_NZ * (MPC_N_CONTROL + 1)];
        for (int j = 0; j < MPC_NX; ++j) {
            z[j] = MPC_NXV[j] * y_inf;
        }
        z[MPC_NX] = MPC_NUV * y_inf;
    }
    for (int i = 0; i < MPC_N_CONTROL; ++i) {
        c->g[i] = box_qp_dot(MPC_GAMMA[i], k, MPC_NK);
    }
}

#if MPC_N_INEQ > 0
/* u <- u_f + t (u - u_f) with the largest t in [0, 1] that satisfies every row, u_f the design's
 * strictly feasible point: a defined, feasible answer whatever the dual solve returned. */
static void make_feasible(float *u)
{
    for (int pass = 0; pass < 4; ++pass) {
        float t = 1.0f;
        int violated = 0;
        for (int r = 0; r < MPC_N_INEQ; ++r) {
            const float excess = box_qp_dot(MPC_LINEQ[r], u, MPC_N_CONTROL) - MPC_MINEQ[r];
            if (!(excess <= 0.0f)) {
                /* a_r (u_f + t (u - u_f)) <= b_r  <=>  t <= slack_f / (slack_f + excess) */
                const float slack_f = MPC_MINEQ[r] - box_qp_dot(MPC_LINEQ[r], MPC_U_FEASIBLE, MPC_N_CONTROL);
                float tr = slack_f / (slack_f + excess);
                if (!(tr >= 0.0f)) {
                    tr = 0.0f;   /* NaN in u */
                }
                t = tr < t ? tr : t;
                violated = 1;
            }
        }
        if (!violated) {
            return;
        }
        t *= 0.999999f;   /* strictly inside, whatever the rounding of the last evaluation */
        for (int i = 0; i < MPC_N_CONTROL; ++i) {
            u[i] = t > 0.0f ? MPC_U_FEASIBLE[i] + t * (u[i] - MPC_U_FEASIBLE[i]) : MPC_U_FEASIBLE[i];
        }
    }
    for (int i = 0; i < MPC_N_CONTROL; ++i) {
        u[i] = MPC_U_FEASIBLE[i];
    }
}

/* min 1/2 u'Hu + g'u s.t. Lineq u <= mineq. u = u_unc - P Lineq' lambda, and lambda >= 0 solves
 * the dual min 1/2 lambda' (Lineq P Lineq') lambda + d' lambda with d = mineq - Lineq u_unc:
 * a box QP, started from the last tick's active constraints. */
static float solve_general(mpc_core_t *c, int *iterations, int *converged)
{
    float *u = c->u;
    for (int i = 0; i < MPC_N_CONTROL; ++i) {
        u[i] = 0.0f;
    }
    for (int j = 0; j < MPC_N_CONTROL; ++j) {
        for (int i = 0; i < MPC_N_CONTROL; ++i) {
            u[i] -= MPC_H_INV[j][i] * c->g[j];
        }
    }
    int feasible = 1;
    for (int r = 0; r < MPC_N_INEQ; ++r) {
        c->d[r] = MPC_MINEQ[r] - box_qp_dot(MPC_LINEQ[r], u, MPC_N_CONTROL);
        feasible = feasible && c->d[r] >= 0.0f;
    }
    if (feasible) {
        for (int r = 0; r < MPC_N_INEQ; ++r) {
            c->lam[r] = 0.0f;
            c->lam_status[r] = BOX_QP_AT_LOWER;
        }
        *iterations = 0;
        *converged = 1;
        return u[0];
    }
    for (int r = 0; r < MPC_N_INEQ; ++r) {
        c->lam_warm[r] = c->lam_status[r];
    }
    const box_qp_result_t res = box_qp_solve(&c->dual, c->d, c->lam_warm, c->lam, c->lam_status);
    for (int r = 0; r < MPC_N_INEQ; ++r) {
        if (c->lam[r] != 0.0f) {
            for (int i = 0; i < MPC_N_CONTROL; ++i) {
                u[i] -= c->lam[r] * MPC_PLT[r][i];
            }
        }
    }
    make_feasible(u);
    *iterations = res.iterations;
    *converged = res.converged;
    return u[0];
}
#endif

float mpc_solve(mpc_core_t *c, int *iterations, int *converged)
{
#if MPC_CONSTRAINED && MPC_N_INEQ > 0
    return solve_general(c, iterations, converged);
#elif MPC_CONSTRAINED
    box_qp_shift_status(MPC_N_CONTROL, c->status, c->warm);
    const box_qp_result_t r = box_qp_solve(&c->qp, c->g, c->warm, c->u, c->status);
    *iterations = r.iterations;
    *converged = r.converged;
    return c->u[0];
#else
    /* Handout part 1: the unconstrained MPC, its first move clipped to the bounds. */
    const float s = box_qp_dot(MPC_H_INV[0], c->g, MPC_N_CONTROL);
    *iterations = 0;
    *converged = 1;
    return -s < MPC_U_MIN ? MPC_U_MIN : (-s > MPC_U_MAX ? MPC_U_MAX : -s);
#endif
}
