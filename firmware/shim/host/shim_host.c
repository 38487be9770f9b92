/* The shim's protocol engine on the host, speaking over stdin/stdout (e.g. behind
 * `socat pty,raw,echo=0,link=PATH EXEC:build/host/shim_host`), with a wire instead of a board:
 * the potentiometer line is looped back to the ADC (the "board's DAC" reads what the bench
 * set), PA12 follows the shim's own drive, the console echoes lines. The quadrature generator
 * runs at its real rate in simulated timer periods. For interop tests of the C codec. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <sys/select.h>
#include <time.h>
#include <unistd.h>

#include "shim_app.h"

#define HOST_EDGE_RATE_HZ 200000u

static uint16_t pot;
static int drive;
static uint8_t console_out[256];
static size_t console_len;

static uint32_t now_us(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u);
}
static void set_pot(uint16_t c) { pot = c; }
static uint16_t dac_code(int *fresh) { *fresh = 1; return pot; }
static void drive_low(int on) { drive = on; }
static int level_high(void) { return !drive; }
static void console_write(const uint8_t *d, size_t n) {
    static const char prefix[] = "echo: ";
    if (console_len + n + sizeof prefix > sizeof console_out) return;
    memcpy(console_out + console_len, prefix, sizeof prefix - 1);
    console_len += sizeof prefix - 1;
    memcpy(console_out + console_len, d, n);
    console_len += n;
}
static size_t console_read(uint8_t *d, size_t max) {
    size_t n = console_len < max ? console_len : max;
    memcpy(d, console_out, n);
    memmove(console_out, console_out + n, console_len - n);
    console_len -= n;
    return n;
}
static void out(const uint8_t *d, size_t n) {
    while (n) {
        ssize_t w = write(STDOUT_FILENO, d, n);
        if (w <= 0) return;
        d += w;
        n -= (size_t)w;
    }
}

static const shim_hal hal = {now_us, set_pot, dac_code, drive_low, level_high, console_write, console_read, out,
                             HOST_EDGE_RATE_HZ, SHIM_CAP_CONSOLE | SHIM_CAP_TRIGGER_DRIVE, "hilbench shim (host)"};

int main(void) {
    static shim_app app;
    shim_app_init(&app, &hal);
    uint32_t last = now_us();
    for (;;) {
        fd_set rd;
        FD_ZERO(&rd);
        FD_SET(STDIN_FILENO, &rd);
        struct timeval tv = {0, 1000};
        int ready = select(STDIN_FILENO + 1, &rd, NULL, NULL, &tv);
        uint32_t t = now_us();
        uint64_t edges = (uint64_t)(t - last) * HOST_EDGE_RATE_HZ / 1000000u; /* timer periods elapsed */
        if (edges) {
            for (uint64_t i = 0; i < edges && quad_lag(&app.quad) != 0; i++) quad_step(&app.quad);
            last = t;
        }
        if (ready > 0) {
            uint8_t buf[512];
            ssize_t n = read(STDIN_FILENO, buf, sizeof buf);
            if (n <= 0) return 0; /* the bench closed the line */
            for (ssize_t i = 0; i < n; i++) shim_app_rx_byte(&app, buf[i], t);
        }
        shim_app_poll(&app);
    }
}
