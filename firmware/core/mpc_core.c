/* Portable MPC core: see mpc_core.h. Each step mirrors PythonFirmware.tick in hilbench/mcu/firmware.py. */
#include "mpc_core.h"

#include <math.h>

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

float mpc_solve(mpc_core_t *c, int *iterations, int *converged)
{
#if MPC_CONSTRAINED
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
