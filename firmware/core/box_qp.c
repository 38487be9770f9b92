/* Portable MPC core: the box-QP active-set solver (see box_qp.h). Mirrors hilbench/mcu/box_qp.py. */
#include "box_qp.h"

#include <math.h>
#include <stddef.h>

float box_qp_dot(const float *a, const float *b, int n)
{
    float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
    int j = 0;
    for (; j + 4 <= n; j += 4) {
        s0 += a[j] * b[j];
        s1 += a[j + 1] * b[j + 1];
        s2 += a[j + 2] * b[j + 2];
        s3 += a[j + 3] * b[j + 3];
    }
    for (; j < n; ++j) {
        s0 += a[j] * b[j];
    }
    return (s0 + s1) + (s2 + s3);
}

/* Plain comparisons: fminf/fmaxf are library calls unless NaN semantics are given up. */
static inline float clamp(float x, float lo, float hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* In-place Cholesky of the m x m matrix a (row-major, stride m): lower factor L with a = L L'.
 * Returns 0 on success, -1 if a is not positive definite in float32. */
static int cholesky(float *a, int m)
{
    for (int j = 0; j < m; ++j) {
        float d = a[j * m + j];
        for (int k = 0; k < j; ++k) {
            d -= a[j * m + k] * a[j * m + k];
        }
        if (!(d > 0.0f)) {
            return -1;
        }
        d = sqrtf(d);
        a[j * m + j] = d;
        for (int i = j + 1; i < m; ++i) {
            float s = a[i * m + j];
            for (int k = 0; k < j; ++k) {
                s -= a[i * m + k] * a[j * m + k];
            }
            a[i * m + j] = s / d;
        }
    }
    return 0;
}

/* Solve L L' x = b in place (b becomes x). */
static void cholesky_solve(const float *l, int m, float *b)
{
    for (int i = 0; i < m; ++i) {
        float s = b[i];
        for (int k = 0; k < i; ++k) {
            s -= l[i * m + k] * b[k];
        }
        b[i] = s / l[i * m + i];
    }
    for (int i = m - 1; i >= 0; --i) {
        float s = b[i];
        for (int k = i + 1; k < m; ++k) {
            s -= l[k * m + i] * b[k];
        }
        b[i] = s / l[i * m + i];
    }
}

/* The minimiser over the free variables F with the fixed ones A at their bounds, two ways
 * that are equal in exact arithmetic; the cheaper one is taken (cost ~ size^3 of the factor):
 *
 *  - free side:  H_FF u_F = -(g_F + H_FA u_A)                     (Cholesky of H_FF, nf x nf)
 *  - fixed side: u = u_unc - P_:A w with P_AA w = u_unc_A - u_A,  P = H^-1
 *                (Cholesky of P_AA, na x na); then the gradient is H u + g = -E_A w, so the
 *                fixed bounds' multipliers come for free.
 *
 * Writes target (nf, in the order of free_idx); with the fixed side also grad_fixed (na, in the
 * order of fixed_idx) and returns 1; the free side returns 0; -1 if a factor is not positive
 * definite in float32. Without u_unc (no H^-1) only the free side is possible. */
static int subproblem(const box_qp_t *qp, const float *g, const float *u, const float *u_unc, const int16_t *free_idx,
                      int nf, const int16_t *fixed_idx, int na, float *factor, float *target, float *grad_fixed)
{
    const int n = qp->n;
    if (u_unc != NULL && na < nf) {
        float *w = grad_fixed;
        for (int a = 0; a < na; ++a) {
            const int i = fixed_idx[a];
            w[a] = u_unc[i] - u[i];
            for (int b = 0; b < na; ++b) {
                factor[a * na + b] = qp->H_inv[i * n + fixed_idx[b]];
            }
        }
        if (na > 0) {
            if (cholesky(factor, na) != 0) {
                return -1;
            }
            cholesky_solve(factor, na, w);
        }
        for (int f = 0; f < nf; ++f) {
            const float *p_row = &qp->H_inv[free_idx[f] * n];
            float t = u_unc[free_idx[f]];
            for (int a = 0; a < na; ++a) {
                t -= p_row[fixed_idx[a]] * w[a];
            }
            target[f] = t;
        }
        for (int a = 0; a < na; ++a) {
            grad_fixed[a] = -w[a];
        }
        return 1;
    }
    for (int f = 0; f < nf; ++f) {
        const int i = free_idx[f];
        const float *h_row = &qp->H[i * n];
        float rhs = g[i];
        for (int a = 0; a < na; ++a) {
            rhs += h_row[fixed_idx[a]] * u[fixed_idx[a]];
        }
        target[f] = -rhs;
        for (int b = 0; b < nf; ++b) {
            factor[f * nf + b] = h_row[free_idx[b]];
        }
    }
    if (cholesky(factor, nf) != 0) {
        return -1;
    }
    cholesky_solve(factor, nf, target);
    return 0;
}

/* 3. Active-set iterations from a feasible u with its statuses (u_unc: the unconstrained
 * minimiser, or NULL if there is no H^-1). */
static box_qp_result_t iterate(const box_qp_t *qp, const float *g, float *restrict u, int8_t *restrict status,
                               float tol, const float *u_unc)
{
    const int n = qp->n;
    const float *H = qp->H, *lo = qp->lo, *hi = qp->hi;
    float *factor = qp->work;           /* n x n: the subproblem's Cholesky factor */
    float *target = factor + n * n;     /* n: minimiser over the free variables */
    float *step = target + n;           /* n */
    float *mult = step + n;             /* n: multipliers of the fixed bounds */
    float *grad_fixed = mult + 2 * n;   /* n: gradient at the fixed bounds (fixed-side subproblem) */
    int16_t *free_idx = qp->iwork;      /* n: indices of the free variables */
    int16_t *fixed_idx = free_idx + n;  /* n: indices of the fixed variables */
    box_qp_result_t result = {0, 1};
    /* 3. Active-set iterations. */
    for (int it = 1; it <= qp->max_iter; ++it) {
        int nf = 0, na = 0;
        for (int i = 0; i < n; ++i) {
            if (status[i] == BOX_QP_FREE) {
                free_idx[nf++] = (int16_t)i;
            } else {
                fixed_idx[na++] = (int16_t)i;
            }
        }
        int have_grad = 0;
        if (nf > 0) {
            have_grad = subproblem(qp, g, u, u_unc, free_idx, nf, fixed_idx, na, factor, target, grad_fixed);
            if (have_grad < 0) {
                result.iterations = it;
                result.converged = 0;   /* lost definiteness in float32: keep the feasible u */
                return result;
            }
            float alpha = 1.0f;
            int block = -1, block_f = -1;
            for (int f = 0; f < nf; ++f) {
                const int i = free_idx[f];
                step[f] = target[f] - u[i];
                float r;
                if (step[f] < 0.0f && u[i] + step[f] < lo[i]) {
                    r = (lo[i] - u[i]) / step[f];
                } else if (step[f] > 0.0f && u[i] + step[f] > hi[i]) {
                    r = (hi[i] - u[i]) / step[f];
                } else {
                    continue;
                }
                if (r < alpha) {
                    alpha = r;
                    block = i;
                    block_f = f;
                }
            }
            for (int f = 0; f < nf; ++f) {
                u[free_idx[f]] += alpha * step[f];
            }
            if (block >= 0) {
                status[block] = step[block_f] < 0.0f ? BOX_QP_AT_LOWER : BOX_QP_AT_UPPER;
                u[block] = status[block] == BOX_QP_AT_LOWER ? lo[block] : hi[block];
                continue;
            }
        }
        /* KKT: at a lower bound the gradient must point up (>= 0), at an upper bound down. */
        for (int i = 0; i < n; ++i) {
            mult[i] = 0.0f;
        }
        for (int a = 0; a < na; ++a) {
            const int i = fixed_idx[a];
            const float grad = have_grad ? grad_fixed[a] : box_qp_dot(&H[i * n], u, n) + g[i];
            mult[i] = status[i] == BOX_QP_AT_LOWER ? grad : -grad;
        }
        int worst = 0;
        for (int i = 1; i < n; ++i) {
            if (mult[i] < mult[worst]) {
                worst = i;
            }
        }
        if (mult[worst] >= -tol) {
            result.iterations = it;
            return result;
        }
        status[worst] = BOX_QP_FREE;
    }
    result.iterations = qp->max_iter;
    result.converged = 0;
    return result;
}

box_qp_result_t box_qp_solve(const box_qp_t *qp, const float *g, const int8_t *warm, float *restrict u,
                             int8_t *restrict status)
{
    const int n = qp->n;
    const float *lo = qp->lo, *hi = qp->hi;
    box_qp_result_t result = {0, 1};
    if (qp->H_inv == NULL) {
        /* No inverse (a singular H, e.g. a dual): start from 0 in the box with the warm start's
         * statuses, or the bounds 0 sits on; only the free-side subproblem is used. */
        int finite = 1;
        float g_max = 0.0f;
        for (int i = 0; i < n; ++i) {
            finite = finite && fabsf(g[i]) <= 3.0e38f;   /* false for NaN and infinities */
            g_max = fabsf(g[i]) > g_max ? fabsf(g[i]) : g_max;
        }
        for (int i = 0; i < n; ++i) {
            u[i] = clamp(0.0f, lo[i], hi[i]);
            status[i] = warm != NULL ? warm[i]
                                     : (u[i] == lo[i] ? BOX_QP_AT_LOWER : (u[i] == hi[i] ? BOX_QP_AT_UPPER : BOX_QP_FREE));
            if (status[i] == BOX_QP_AT_LOWER) {
                u[i] = lo[i];
            } else if (status[i] == BOX_QP_AT_UPPER) {
                u[i] = hi[i];
            }
        }
        if (!finite) {
            result.converged = 0;
            return result;
        }
        return iterate(qp, g, u, status, qp->tol * (1.0f + g_max), NULL);
    }
    /* 1. Unconstrained minimiser, into the workspace slot box_qp_solve_unc keeps it in. */
    /* u = -H^-1 g as a sum of columns (H^-1 is symmetric: row j is column j): independent
     * lanes, which the host compiler vectorises, and no long dependency chain on the M4F. */
    float *u_unc = qp->work + n * n + 3 * n;
    for (int i = 0; i < n; ++i) {
        u_unc[i] = 0.0f;
    }
    for (int j = 0; j < n; ++j) {
        const float gj = g[j];
        const float *col = &qp->H_inv[j * n];
        for (int i = 0; i < n; ++i) {
            u_unc[i] -= col[i] * gj;
        }
    }
    return box_qp_solve_unc(qp, g, u_unc, warm, u, status);
}

box_qp_result_t box_qp_solve_unc(const box_qp_t *qp, const float *g, const float *u_unc_in, const int8_t *warm,
                                 float *restrict u, int8_t *restrict status)
{
    const int n = qp->n;
    const float *lo = qp->lo, *hi = qp->hi;
    float *u_unc = qp->work + n * n + 3 * n;   /* n: unconstrained minimiser (see iterate's layout) */
    box_qp_result_t result = {0, 1};

    int inside = 1, finite = 1;
    float g_max = 0.0f;
    for (int i = 0; i < n; ++i) {
        finite = finite && fabsf(g[i]) <= 3.0e38f && fabsf(u_unc_in[i]) <= 3.0e38f;   /* false for NaN, inf */
        g_max = fabsf(g[i]) > g_max ? fabsf(g[i]) : g_max;
        if (!(u_unc_in[i] >= lo[i] && u_unc_in[i] <= hi[i])) {
            inside = 0;
        }
    }
    if (inside || !finite) {
        inside = inside && finite;
        for (int i = 0; i < n; ++i) {
            status[i] = BOX_QP_FREE;
            /* non-finite g: a defined, feasible answer */
            u[i] = inside ? u_unc_in[i] : clamp(0.0f, lo[i], hi[i]);
        }
        result.converged = inside;
        return result;
    }
    /* 2. Clip, fix the clipped bounds and the warm start's bounds. */
    for (int i = 0; i < n; ++i) {
        u_unc[i] = u_unc_in[i];
        int8_t s = u_unc[i] < lo[i] ? BOX_QP_AT_LOWER : (u_unc[i] > hi[i] ? BOX_QP_AT_UPPER : BOX_QP_FREE);
        if (warm != NULL && warm[i] != BOX_QP_FREE) {
            s = warm[i];
        }
        status[i] = s;
        u[i] = clamp(u_unc[i], lo[i], hi[i]);
        if (s == BOX_QP_AT_LOWER) {
            u[i] = lo[i];
        } else if (s == BOX_QP_AT_UPPER) {
            u[i] = hi[i];
        }
    }
    return iterate(qp, g, u, status, qp->tol * (1.0f + g_max), u_unc);
}

void box_qp_shift_status(int n, const int8_t *status, int8_t *warm)
{
    for (int i = 0; i + 1 < n; ++i) {
        warm[i] = status[i + 1];
    }
    if (n > 0) {
        warm[n - 1] = status[n - 1];
    }
}
