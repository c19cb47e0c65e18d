/* Times F(x) of the underwater vehicle: CasADi's generated C against liestab's generated Rust
 * (through its C entry point), in the same loop over 1024 varying states, consuming every result.
 * Prints the median nanoseconds per evaluation of 15 repetitions as JSON. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <time.h>

#include "casadi_auv_frame.h"

void liestab_underwater_frame(const double *x, double *out);

#define STATES 1024
#define ITERS 2000000
#define REPS 15

static double states[STATES][6];
static volatile double sink;

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double d = *(const double *)a - *(const double *)b;
    return (d > 0) - (d < 0);
}

static void call_casadi(const double *x, double *out) {
    const casadi_real *arg[1] = {x};
    casadi_real *res[1] = {out};
    casadi_int iw[casadi_auv_frame_SZ_IW > 0 ? casadi_auv_frame_SZ_IW : 1];
    casadi_real w[casadi_auv_frame_SZ_W > 0 ? casadi_auv_frame_SZ_W : 1];
    casadi_auv_frame(arg, res, iw, w, 0);
}

static double bench(void (*f)(const double *, double *)) {
    double out[36], acc = 0.0, t[REPS];
    for (int r = 0; r < REPS; r++) {
        double start = now();
        for (int i = 0; i < ITERS; i++) {
            f(states[i & (STATES - 1)], out);
            acc += out[(i * 7) % 36] + out[24];
        }
        t[r] = (now() - start) / ITERS * 1e9;
    }
    sink = acc;
    extern void qsort(void *, size_t, size_t, int (*)(const void *, const void *));
    qsort(t, REPS, sizeof(double), cmp);
    return t[REPS / 2];
}

int main(void) {
    uint64_t s = 0x2545F4914F6CDD1DULL;
    for (int i = 0; i < STATES; i++)
        for (int k = 0; k < 6; k++) {
            s ^= s << 13; s ^= s >> 7; s ^= s << 17;
            states[i][k] = 1.2 * (2.0 * ((s >> 11) * (1.0 / 9007199254740992.0)) - 1.0);
        }
    double a[36], b[36], diff = 0.0;
    for (int i = 0; i < STATES; i++) {
        call_casadi(states[i], a);
        liestab_underwater_frame(states[i], b);
        for (int k = 0; k < 36; k++) diff = fmax(diff, fabs(a[k] - b[k]));
    }
    double c = bench(call_casadi), l = bench(liestab_underwater_frame);
    double c2 = bench(call_casadi), l2 = bench(liestab_underwater_frame);
    printf("{\"casadi_ns\": %.3f, \"liestab_ns\": %.3f, \"casadi_ns_again\": %.3f, "
           "\"liestab_ns_again\": %.3f, \"max_abs_diff\": %.3e}\n", c, l, c2, l2, diff);
    return 0;
}
