/* Fixed-step RK4 over CasADi's generated closed-loop right-hand side `NAME(t, x) -> xdot`, with
 * the stage arithmetic of liestab's `rk4_step` (same order of operations, same time grid:
 * t_k = k h, the last step ends exactly at t_end). Times `repeats` runs and prints the median
 * and the final state as one JSON line.
 *
 * usage: rk4_driver auv|car STEPS T_END REPEATS x0_1 ... x0_n
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "casadi_closed_loop.h"

typedef int (*casadi_fn)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
typedef int (*work_fn)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);

#define MAXN 16

static casadi_fn f;
static casadi_int iw[256];
static casadi_real w[4096];

static void rhs(double t, const double *x, double *out) {
    const casadi_real *arg[2] = {&t, x};
    casadi_real *res[1] = {out};
    f(arg, res, iw, w, 0);
}

static int cmp(const void *a, const void *b) {
    double d = *(const double *)a - *(const double *)b;
    return (d > 0) - (d < 0);
}

int main(int argc, char **argv) {
    if (argc < 5) {
        fprintf(stderr, "usage: rk4_driver auv|car STEPS T_END REPEATS x0...\n");
        return 2;
    }
    work_fn work;
    int n;
    if (strcmp(argv[1], "auv") == 0) {
        f = auv_rhs;
        work = auv_rhs_work;
        n = 6;
    } else {
        f = car_rhs;
        work = car_rhs_work;
        n = 4;
    }
    casadi_int sz_arg, sz_res, sz_iw, sz_w;
    work(&sz_arg, &sz_res, &sz_iw, &sz_w);
    if (sz_iw > 256 || sz_w > 4096 || argc < 5 + n) {
        fprintf(stderr, "work arrays too small or x0 missing\n");
        return 2;
    }
    long steps = atol(argv[2]);
    double t_end = atof(argv[3]);
    int repeats = atoi(argv[4]);
    double x0[MAXN];
    for (int i = 0; i < n; i++) x0[i] = atof(argv[5 + i]);
    double h = t_end / (double)steps;
    double *times = malloc(sizeof(double) * repeats);
    double x[MAXN];
    for (int rep = 0; rep < repeats; rep++) {
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        memcpy(x, x0, sizeof(double) * n);
        double k1[MAXN], k2[MAXN], k3[MAXN], k4[MAXN], y[MAXN];
        for (long k = 0; k < steps; k++) {
            double tk = (double)k * h;
            double hk = (k + 1 == steps) ? t_end - tk : h;
            rhs(tk, x, k1);
            for (int i = 0; i < n; i++) y[i] = x[i] + k1[i] * (0.5 * hk);
            rhs(tk + 0.5 * hk, y, k2);
            for (int i = 0; i < n; i++) y[i] = x[i] + k2[i] * (0.5 * hk);
            rhs(tk + 0.5 * hk, y, k3);
            for (int i = 0; i < n; i++) y[i] = x[i] + k3[i] * hk;
            rhs(tk + hk, y, k4);
            for (int i = 0; i < n; i++)
                x[i] = x[i] + (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (hk / 6.0);
        }
        clock_gettime(CLOCK_MONOTONIC, &b);
        times[rep] = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
    }
    qsort(times, repeats, sizeof(double), cmp);
    printf("{\"median_s\": %.6e, \"rhs_evals\": %ld, \"final\": [", times[repeats / 2], 4 * steps);
    for (int i = 0; i < n; i++) printf("%s%.15e", i ? ", " : "", x[i]);
    printf("]}\n");
    free(times);
    return 0;
}
