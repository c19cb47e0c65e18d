/* The car's sampled loop in float (the `carf` export), as car.c runs it in double: every
 * constant a float, so that each operation is the f32 one of liestab::integrate::rk4_step.
 * The controller lives in static storage, so the same program links with the host's library
 * and with the no_std one on a Cortex-M4 (firmware/). Prints the final state (%.9g: float
 * round-trips). */
#include <stdio.h>
#include <stdlib.h>

#include "carf.h"

#define N CARF_STATES
#define M CARF_INPUTS

/* No allocation: carf_init into static storage (carf_create needs std). */
static _Alignas(16) unsigned char storage[2048];

static int closed_loop(carf_controller *c, float t, const float x[N], float dx[N]) {
    float u[M], f[M * N];
    carf_status s = carf_inputs(c, t, u);
    if (s == CARF_STATUS_OK) s = carf_fields(c, x, f);
    if (s != CARF_STATUS_OK) return (int)s;
    for (int k = 0; k < N; k++) {
        float acc = f[k] * u[0];
        for (int i = 1; i < M; i++) acc += f[i * N + k] * u[i];
        dx[k] = acc;
    }
    return 0;
}

static int rk4_step(carf_controller *c, float t, float x[N], float h) {
    float k1[N], k2[N], k3[N], k4[N], y[N];
    int s;
    if ((s = closed_loop(c, t, x, k1))) return s;
    for (int k = 0; k < N; k++) y[k] = x[k] + k1[k] * (0.5f * h);
    if ((s = closed_loop(c, t + 0.5f * h, y, k2))) return s;
    for (int k = 0; k < N; k++) y[k] = x[k] + k2[k] * (0.5f * h);
    if ((s = closed_loop(c, t + 0.5f * h, y, k3))) return s;
    for (int k = 0; k < N; k++) y[k] = x[k] + k3[k] * h;
    if ((s = closed_loop(c, t + h, y, k4))) return s;
    for (int k = 0; k < N; k++) x[k] = x[k] + (k1[k] + k2[k] * 2.0f + k3[k] * 2.0f + k4[k]) * (h / 6.0f);
    return 0;
}

int main(int argc, char **argv) {
    int periods = argc > 1 ? atoi(argv[1]) : 40;
    int steps = argc > 2 ? atoi(argv[2]) : 50;
    carf_settings settings = carf_default_settings();
    settings.gamma = 1.0;
    settings.eps = 0.5;
    settings.frequencies[CARF_COLUMN_DRIVE_STEER][0] = 7;
    settings.frequencies[CARF_COLUMN_DRIVE_STEER_DRIVE][0] = 1;
    settings.frequencies[CARF_COLUMN_DRIVE_STEER_DRIVE][1] = 4;
    if (carf_controller_size() > sizeof storage || carf_controller_align() > 16) return 3;
    if (carf_init(storage, sizeof storage, &settings) != CARF_STATUS_OK) return 2;
    carf_controller *c = (carf_controller *)storage;
    float x[N] = {0.3f, -0.2f, 0.2f, -0.1f};
    float eps = (float)settings.eps, h = eps / (float)steps;
    for (int j = 0; j < periods; j++) {
        /* The time since the sample: in float an absolute time loses the phase. */
        carf_status s = carf_sample(c, 0.0f, x);
        for (int k = 0; s == CARF_STATUS_OK && k < steps; k++)
            s = (carf_status)rk4_step(c, (float)k * h, x, h);
        if (s != CARF_STATUS_OK) {
            fprintf(stderr, "period %d: status %d: %s\n", j, (int)s, carf_status_message((int)s));
            return 1;
        }
    }
    for (int k = 0; k < N; k++) printf("%s%s = %.9g", k ? " " : "", carf_state_name(k), (double)x[k]);
    printf("\n");
    return 0;
}
