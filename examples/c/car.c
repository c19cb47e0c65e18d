/* The front-wheel car's sampled closed loop in C, through the exported controller:
 * sample the state at each t_j = j eps, hold the coefficients, integrate the car with RK4
 * (the same stages as liestab::integrate::rk4_step) under the inputs until t_j + eps.
 *
 *   car [periods [steps_per_period]]   the run; prints the final state (%.17g)
 *   car errors                          each refusal's status code and message
 *
 * Build (from the repository's root): see docs/guide/src/c-abi.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "auv.h"
#include "car.h"

#define N CAR_STATES
#define M CAR_INPUTS

/* The controller lives in static storage (as on a microcontroller): no allocation. */
static _Alignas(16) unsigned char storage[4096];

/* xdot = f(x) u(t): the inputs from the held coefficients, the fields at x. */
static int closed_loop(car_controller *c, double t, const double x[N], double dx[N]) {
    double u[M], f[M * N];
    car_status s = car_inputs(c, t, u);
    if (s == CAR_STATUS_OK) s = car_fields(c, x, f);
    if (s != CAR_STATUS_OK) return (int)s;
    for (int k = 0; k < N; k++) {
        double acc = f[k] * u[0];
        for (int i = 1; i < M; i++) acc += f[i * N + k] * u[i];
        dx[k] = acc;
    }
    return 0;
}

/* One classical RK4 step of size h, in rk4_step's order of operations. */
static int rk4_step(car_controller *c, double t, double x[N], double h) {
    double k1[N], k2[N], k3[N], k4[N], y[N];
    int s;
    if ((s = closed_loop(c, t, x, k1))) return s;
    for (int k = 0; k < N; k++) y[k] = x[k] + k1[k] * (0.5 * h);
    if ((s = closed_loop(c, t + 0.5 * h, y, k2))) return s;
    for (int k = 0; k < N; k++) y[k] = x[k] + k2[k] * (0.5 * h);
    if ((s = closed_loop(c, t + 0.5 * h, y, k3))) return s;
    for (int k = 0; k < N; k++) y[k] = x[k] + k3[k] * h;
    if ((s = closed_loop(c, t + h, y, k4))) return s;
    for (int k = 0; k < N; k++) x[k] = x[k] + (k1[k] + k2[k] * 2.0 + k3[k] * 2.0 + k4[k]) * (h / 6.0);
    return 0;
}

/* The settings of the example: gamma eps = 0.5 < 1 (sampling), valid frequencies. */
static car_settings example_settings(void) {
    car_settings s = car_default_settings();
    s.gamma = 1.0;
    s.eps = 0.5;
    s.frequencies[CAR_COLUMN_DRIVE_STEER][0] = 7;
    s.frequencies[CAR_COLUMN_DRIVE_STEER_DRIVE][0] = 1;
    s.frequencies[CAR_COLUMN_DRIVE_STEER_DRIVE][1] = 4;
    return s;
}

static car_controller *init_or_exit(const car_settings *settings) {
    char message[512];
    if (car_controller_size() > sizeof storage || car_controller_align() > 16) {
        fprintf(stderr, "storage too small: %zu bytes needed\n", car_controller_size());
        exit(2);
    }
    car_status s = car_init(storage, sizeof storage, settings);
    if (s != CAR_STATUS_OK) {
        car_check_settings(settings, message, sizeof message);
        fprintf(stderr, "init: status %d: %s\n", (int)s, message);
        exit(1);
    }
    return (car_controller *)storage;
}

static int run(int periods, int steps) {
    car_settings settings = example_settings();
    car_controller *c = init_or_exit(&settings);
    double x[N] = {0.3, -0.2, 0.2, -0.1};
    double h = settings.eps / steps;
    for (int j = 0; j < periods; j++) {
        double tj = (double)j * settings.eps;
        car_status s = car_sample(c, tj, x);
        for (int k = 0; s == CAR_STATUS_OK && k < steps; k++)
            s = (car_status)rk4_step(c, tj + (double)k * h, x, h);
        if (s != CAR_STATUS_OK) {
            char message[512];
            car_last_error(c, message, sizeof message);
            fprintf(stderr, "period %d: status %d: %s\n", j, (int)s, message);
            return 1;
        }
    }
    for (int k = 0; k < N; k++) printf("%s%s = %.17g", k ? " " : "", car_state_name(k), x[k]);
    printf("\n");
    return 0;
}

/* Prints one refusal as `label: code: sentence | full message`. */
static void report(const char *label, int s, const char *full) {
    printf("%s: %d: %s | %s\n", label, s, car_status_message(s), full);
}

/* pi / 2 rounded to double (M_PI is not ISO C). */
#define HALF_PI 1.5707963267948966

/* The underwater vehicle's frame is singular at |x5| = pi/2 (det F = 1 / cos x5). */
static void auv_errors(void) {
    char message[512];
    static _Alignas(16) unsigned char auv_storage[4096];
    auv_settings settings = auv_default_settings();
    settings.target[AUV_STATE_X5] = HALF_PI;
    report("auv target", (int)auv_check_settings(&settings, message, sizeof message), message);
    settings.target[AUV_STATE_X5] = 0.0;
    if (auv_controller_size() > sizeof auv_storage ||
        auv_init(auv_storage, sizeof auv_storage, &settings) != AUV_STATUS_OK)
        exit(2);
    auv_controller *c = (auv_controller *)auv_storage;
    double steep[AUV_STATES] = {0.0, 0.0, 0.0, 0.0, HALF_PI, 0.0};
    auv_sample(c, 0.0, steep);
    report("auv singular", (int)auv_last_error(c, message, sizeof message), message);
    double u[AUV_INPUTS];
    auv_inputs(c, 0.1, u);
    report("auv unsampled", (int)auv_last_error(c, message, sizeof message), message);
}

static int errors(void) {
    char message[512];
    car_settings settings = example_settings();
    settings.eps = -1.0;
    report("eps", (int)car_check_settings(&settings, message, sizeof message), message);
    settings = example_settings();
    settings.frequencies[CAR_COLUMN_DRIVE_STEER_DRIVE][1] = 3;
    report("frequencies", (int)car_check_settings(&settings, message, sizeof message), message);
    settings = example_settings();
    car_controller *c = init_or_exit(&settings);
    double nan_state[N] = {0.0, NAN, 0.0, 0.0};
    car_sample(c, 0.5, nan_state);
    report("nan", (int)car_last_error(c, message, sizeof message), message);
    double x[N] = {0.3, -0.2, 0.2, -0.1}, u[M];
    car_sample(c, 0.0, x);
    car_inputs(c, INFINITY, u);
    report("time", (int)car_last_error(c, message, sizeof message), message);
    report("null", (int)car_sample(c, 0.0, NULL), "");
    /* Only to show the refusal: ISO C leaves a misaligned pointer itself undefined, but
     * C compilers for common targets form it, and the library checks before reading. */
    double buffer[N + 1] = {0};
    report("misaligned", (int)car_sample(c, 0.0, (const double *)((const char *)buffer + 1)), "");
    report("unknown", 1234, "");
    auv_errors();
    return 0;
}

int main(int argc, char **argv) {
    if (argc > 1 && strcmp(argv[1], "errors") == 0) return errors();
    int periods = argc > 1 ? atoi(argv[1]) : 40;
    int steps = argc > 2 ? atoi(argv[2]) : 50;
    return run(periods, steps);
}
