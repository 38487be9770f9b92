/* Portable MPC core: observer (eq. 8), reference preview, g = Gamma k (eq. 17) and the QP.
 *
 * No HAL, no allocation, float32 as on the Cortex-M4F. Sizes and matrices come from the
 * generated mpc_params.h (`hilbench design --header`), never typed in by hand.
 */
#ifndef MPC_CORE_H
#define MPC_CORE_H

#include <stdint.h>

#include "box_qp.h"
#include "mpc_params.h"

/* MPC_N_INEQ = 0 (the default design): the armature-voltage limits are bounds on the decision
 * vector (the handout's recommendation) and the QP is a box QP. MPC_N_INEQ > 0: general
 * inequalities Lineq u <= mineq (a header generated with general_inequalities=True), solved
 * through their dual, a box QP in the multipliers (lambda >= 0), by the same solver. */
typedef struct {
    float mu[MPC_NX];                 /* mu_{k+1|k} after mpc_observer_step */
    float z1[MPC_NZ];                 /* [mu; u0] */
    int16_t ref_j[MPC_N_PREVIEW];     /* the steps of v* in the preview: at preview index ref_j[s] */
    float ref_dv[MPC_N_PREVIEW];      /* v* changes by ref_dv[s] (index 0: the level at this tick) */
    int n_ref;                        /* steps in ref_j / ref_dv */
    float u_unc[MPC_N_CONTROL];       /* unconstrained minimiser -H^-1 g */
    float g[MPC_N_CONTROL];           /* filled by mpc_solve only when u_unc leaves the box */
    float u[MPC_N_CONTROL];           /* QP solution u_1 .. u_N */
    int8_t status[MPC_N_CONTROL];     /* its active set */
    int8_t warm[MPC_N_CONTROL];
    float lo[MPC_N_CONTROL], hi[MPC_N_CONTROL];
    float qp_work[BOX_QP_WORK_FLOATS(MPC_N_CONTROL)];
    int16_t qp_iwork[BOX_QP_WORK_INTS(MPC_N_CONTROL)];
    box_qp_t qp;
#if MPC_N_INEQ > 0
    float lam[MPC_N_INEQ];            /* multipliers of Lineq u <= mineq */
    int8_t lam_status[MPC_N_INEQ];    /* AT_LOWER: inactive constraint (lambda = 0) */
    int8_t lam_warm[MPC_N_INEQ];
    float d[MPC_N_INEQ];              /* mineq - Lineq u_unc: the dual's linear term */
    float lam_lo[MPC_N_INEQ], lam_hi[MPC_N_INEQ];
    float dual_work[BOX_QP_WORK_FLOATS(MPC_N_INEQ)];
    int16_t dual_iwork[BOX_QP_WORK_INTS(MPC_N_INEQ)];
    box_qp_t dual;
#endif
} mpc_core_t;

/* Zero the estimate and the warm start; bind the QP to the design's H and bounds. */
void mpc_core_reset(mpc_core_t *c);

/* Eq. 8: mu <- Aobs mu + Bobs u0 + Lo y, y = [phi, theta]. */
void mpc_observer_step(mpc_core_t *c, float u0, const float y[MPC_NY]);

/* v* at task tick `tick` (0 before the first step). */
float mpc_reference(int32_t tick);

/* The prediction for the tick `tick`: z1 = [mu; u0], the steps of v* at ticks tick .. tick + N + 1
 * and from them the unconstrained minimiser u_unc = -H^-1 Gamma k, k = [z1; z*] (eq. 17), with
 * the gains folded offline (MPC_K_Z1T, MPC_K_STEP): N (nz + 1 + steps) multiply-adds. */
void mpc_predict(mpc_core_t *c, float u0, int32_t tick);

/* g = Gamma k for the last mpc_predict (MPC_G_Z1T, MPC_G_STEP), into c->g. */
void mpc_compute_g(mpc_core_t *c);

/* Solve the QP for the last mpc_predict (constrained: u_unc if inside the box, else the
 * warm-started box QP on g; unconstrained design: u_unc's first move clipped).
 * Returns u_1 and fills iterations / converged. */
float mpc_solve(mpc_core_t *c, int *iterations, int *converged);

#endif /* MPC_CORE_H */
