/* The cost of one call through the C ABI: car_sample and car_inputs over 1024 states with
 * |x_i| < 1.2, gamma 1, eps 0.1 (as `cargo bench --bench float` times the Rust calls), median
 * of 15 rounds. Build as car.c (see docs/guide/src/c-abi.md); `bench` prints ns per call. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "car.h"

#define STATES 1024
#define ROUNDS 15
#define REPEAT 200

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int by_value(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void) {
    static double xs[STATES][CAR_STATES];
    srand(42);
    for (int j = 0; j < STATES; j++)
        for (int k = 0; k < CAR_STATES; k++) xs[j][k] = 2.4 * ((double)rand() / RAND_MAX - 0.5);
    car_settings s = car_default_settings();
    car_controller *c = NULL;
    if (car_create(&s, &c) != CAR_STATUS_OK) return 1;
    double sample_ns[ROUNDS], inputs_ns[ROUNDS], u[CAR_INPUTS], sink = 0.0;
    for (int r = 0; r < ROUNDS; r++) {
        double t0 = now();
        for (int n = 0; n < REPEAT; n++)
            for (int j = 0; j < STATES; j++) sink += (double)car_sample(c, 0.0, xs[j]);
        double t1 = now();
        for (int n = 0; n < REPEAT; n++)
            for (int j = 0; j < STATES; j++) {
                car_inputs(c, 0.001 * j, u);
                sink += u[0];
            }
        double t2 = now();
        sample_ns[r] = (t1 - t0) * 1e9 / (REPEAT * STATES);
        inputs_ns[r] = (t2 - t1) * 1e9 / (REPEAT * STATES);
    }
    qsort(sample_ns, ROUNDS, sizeof(double), by_value);
    qsort(inputs_ns, ROUNDS, sizeof(double), by_value);
    printf("car_sample %.1f ns, car_inputs %.1f ns (checksum %g)\n", sample_ns[ROUNDS / 2],
           inputs_ns[ROUNDS / 2], sink);
    car_free(c);
    return 0;
}
