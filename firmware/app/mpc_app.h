/* Application layer: the lab's 100 Hz MPC task, its sensor conversions and serial commands.
 *
 * The task (mpc_app_tick) runs in the handout's order: emit the stored u0, read the sensors,
 * observer step to mu_{1|0}, g = Gamma k, solve the QP, store u1, record the compute time (and
 * print it on the serial line like the lab's task). `MPC start` / `MPC stop` arrive as lines.
 */
#ifndef MPC_APP_H
#define MPC_APP_H

#include <stdint.h>

#include "mpc_core.h"

#define MPC_COUNTER_MASK ((uint32_t)(((uint64_t)1 << MPC_ENCODER_COUNTER_BITS) - 1u))
#define MPC_DAC_FULL_SCALE ((1u << MPC_DAC_BITS) - 1u)

/* What one task tick reports (the bench's mcu stream; the layout the host loader mirrors). */
typedef struct {
    uint32_t tick;          /* ticks since MPC start, 1 = first */
    uint32_t compute_cycles;
    float compute_s;
    int32_t qp_iterations;
    int32_t qp_converged;
    float u_next_volts;     /* u1, stored for the next tick */
    float phi_rad;          /* measured wheel angle, unwrapped */
    float theta_rad;        /* measured pendulum angle */
    float mu[MPC_NX];       /* mu_{k+1|k} */
} mpc_telemetry_t;

typedef struct {
    void *port;             /* the port's instance (port.h) */
    int running;
    uint32_t tick;
    float u0;               /* stored control action, emitted at the next tick */
    int32_t count;          /* unwrapped encoder count since MPC start */
    int32_t origin;         /* count at which the observer's local position is 0 (MPC_REBASE_STATE) */
    uint32_t last_cnt;
    int have_last_cnt;
    uint32_t dac_mid_code;
    mpc_core_t core;
    mpc_telemetry_t last;
} mpc_app_t;

/* Sensor and actuator conversions (saturating: out-of-range codes clamp to the full scale). */
float mpc_theta_rad(uint32_t adc_code);
uint32_t mpc_volts_to_dac(float u_volts);     /* rounded half to even like the oracle, saturated; NaN -> 0 V */
float mpc_dac_to_volts(uint32_t code);
int32_t mpc_count_delta(uint32_t cnt, uint32_t last_cnt);   /* signed step of the wrapping counter */

/* Power on: reset, DAC at 0 V, trigger released, task timer off. */
void mpc_app_init(mpc_app_t *app, void *port);
/* One console line; writes the reply (NUL-terminated) to out and returns its length. */
uint32_t mpc_app_console(mpc_app_t *app, const char *line, char *out, uint32_t out_size);
/* The task timer's callback; returns the tick's telemetry (also kept in app->last). */
const mpc_telemetry_t *mpc_app_tick(mpc_app_t *app);

#endif /* MPC_APP_H */
