/* Quadrature generator: A/B lines stepped by a timer interrupt toward a commanded count.
 *
 * One call of quad_step() per timer period emits at most one edge, so the edge rate is capped
 * at the timer rate (QUAD_RATE_HZ on the F446 build). The generator never skips an edge: a
 * commanded count that moves faster than the cap makes it lag (quad_lag() != 0) and catch up
 * when the command slows, so the board's counter never loses a count. The state of A/B is the
 * Gray code of position & 3 (00, 01, 11, 10 forward), so exactly one line changes per edge and
 * a counter in x4 encoder mode counts each edge once. */
#ifndef SHIM_QUAD_H
#define SHIM_QUAD_H

#include <stdint.h>

typedef struct {
    volatile int32_t target;    /* commanded edges since the origin (main context writes) */
    volatile int32_t position;  /* edges emitted so far (the timer interrupt writes) */
} quad_gen;

/* bit 0: line A, bit 1: line B */
static inline uint8_t quad_ab(int32_t position) {
    static const uint8_t gray[4] = {0u, 1u, 3u, 2u};
    return gray[(uint32_t)position & 3u];
}

static inline void quad_init(quad_gen *q, int32_t position) { q->target = q->position = position; }

/* One timer period: move one edge toward the target; returns the A/B levels to drive. */
static inline uint8_t quad_step(quad_gen *q) {
    uint32_t pos = (uint32_t)q->position;
    int32_t ahead = (int32_t)((uint32_t)q->target - pos);   /* wraps like the board's counter */
    if (ahead > 0) pos++;
    else if (ahead < 0) pos--;
    q->position = (int32_t)pos;
    return quad_ab((int32_t)pos);
}

/* Edges still to emit (signed): non-zero at a new command means the last one was not reached. */
static inline int32_t quad_lag(const quad_gen *q) { return (int32_t)((uint32_t)q->target - (uint32_t)q->position); }

/* Stop where the lines are now (safe state): no further edges. */
static inline void quad_hold(quad_gen *q) { q->target = q->position; }

#endif
