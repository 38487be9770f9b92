/* The shim's protocol engine: requests in, replies out, through a small hardware interface.
 * The F446 build (stm32/main.c) and the host build (host/) supply the hardware functions. */
#ifndef SHIM_APP_H
#define SHIM_APP_H

#include <stddef.h>
#include <stdint.h>

#include "quad.h"
#include "shim_proto.h"

#define SHIM_WATCHDOG_US 100000u   /* no TICK for this long after one: outputs go safe */
#define SHIM_DAC_BITS 12u
#define SHIM_ADC_BITS 12u
#define SHIM_VREF_MV 3300u

typedef struct {
    uint32_t (*now_us)(void);                            /* free-running microseconds, wraps */
    void (*set_pot_code)(uint16_t code);                 /* potentiometer line, DAC code */
    uint16_t (*dac_code)(int *fresh);                    /* the board's DAC line, ADC code */
    void (*pa12_drive_low)(int on);                      /* open drain: 1 pulls low, 0 releases */
    int (*pa12_level_high)(void);                        /* the line's level */
    void (*console_write)(const uint8_t *data, size_t n);/* to the board's console RX */
    size_t (*console_read)(uint8_t *data, size_t max);   /* what the board printed since */
    void (*write)(const uint8_t *data, size_t n);        /* to the bench */
    uint32_t max_edge_rate_hz;
    uint16_t caps;
    const char *name;
} shim_hal;

typedef struct {
    quad_gen quad;
    shim_decoder dec;
    const shim_hal *hal;
    int hello_done;
    int have_seq;
    uint16_t last_seq;
    uint16_t errors;         /* sticky until the next TICK reply */
    uint32_t last_tick_us;
    int ticking;             /* a TICK arrived and the watchdog has not fired since */
    int driving;
    uint32_t corrupt_seen;
} shim_app;

void shim_app_init(shim_app *app, const shim_hal *hal);
/* One byte from the bench; t_rx_us: when it arrived (used for the delimiter). */
void shim_app_rx_byte(shim_app *app, uint8_t byte, uint32_t t_rx_us);
/* Handle one good payload (exposed for tests). */
void shim_app_handle(shim_app *app, const uint8_t *payload, size_t n, uint32_t t_rx_us);
/* Call often from the main loop: the watchdog. */
void shim_app_poll(shim_app *app);
/* Safe outputs: quadrature held, PA12 released (the potentiometer line keeps its value). */
void shim_app_safe(shim_app *app);

#endif
