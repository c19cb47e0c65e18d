/* Fixed-step RK4 over a closed-loop right-hand side, with the stage arithmetic of liestab's
 * `rk4_step` (same order of operations, same time grid: t_k = k h, the last step ends exactly
 * at t_end). Times `repeats` runs and prints the median and the final state as one JSON line.
 *
 * The right-hand sides:
 *   auv, car                  CasADi's generated `NAME_rhs(t, x) -> xdot` (continuous feedback)
 *   auv_sampled, car_sampled  CasADi's `NAME_coef(x) -> a`, called at every sampling time
 *                             t_j = j eps (every PER steps, from k = 0), and the held-coefficient
 *                             `NAME_held(t, x, a) -> xdot` in every stage (sampled feedback)
 *   auv_hand                  Fig. 1a's closed forms written by hand (hand_auv.h), continuous
 *
 * usage: rk4_driver NAME STEPS T_END REPEATS PER x0_1 ... x0_n   (PER: steps per period,
 *        used by the sampled right-hand sides) */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "casadi_closed_loop.h"
#include "hand_auv.h"

typedef int (*casadi_fn)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
typedef int (*work_fn)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);
typedef void (*rhs_fn)(double t, const double *x, double *out);
typedef void (*sample_fn)(const double *x);

#define MAXN 16

static casadi_fn f, coef;
static casadi_int iw[256];
static casadi_real w[4096];
/* The coefficients a(x(t_j)) held over the current period. */
static double held[MAXN];

static void casadi_rhs(double t, const double *x, double *out) {
    const casadi_real *arg[2] = {&t, x};
    casadi_real *res[1] = {out};
    f(arg, res, iw, w, 0);
}

static void casadi_held_rhs(double t, const double *x, double *out) {
    const casadi_real *arg[3] = {&t, x, held};
    casadi_real *res[1] = {out};
    f(arg, res, iw, w, 0);
}

static void casadi_sample(const double *x) {
    const casadi_real *arg[1] = {x};
    casadi_real *res[1] = {held};
    coef(arg, res, iw, w, 0);
}

static void hand_rhs(double t, const double *x, double *out) { hand_auv_rhs(t, x, out); }

/* The one RK4 loop: `steps` steps from x0 over [0, t_end] into x; with `sample`, the
 * coefficients are sampled at the start of every `per`-th step. Inlined into each caller, so
 * that a right-hand side from this file is inlined into it too. */
static inline __attribute__((always_inline)) void rk4_run(rhs_fn rhs, sample_fn sample, long per,
                                                          int n, const double *x0, long steps,
                                                          double t_end, double *x) {
    double h = t_end / (double)steps;
    double k1[MAXN], k2[MAXN], k3[MAXN], k4[MAXN], y[MAXN];
    memcpy(x, x0, sizeof(double) * n);
    long to_period = 0;
    for (long k = 0; k < steps; k++) {
        double tk = (double)k * h;
        double hk = (k + 1 == steps) ? t_end - tk : h;
        if (sample) {
            if (to_period == 0) {
                to_period = per;
                sample(x);
            }
            to_period--;
        }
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
}

static void run_casadi(int n, const double *x0, long steps, double t_end, double *x) {
    rk4_run(casadi_rhs, NULL, 0, n, x0, steps, t_end, x);
}

static void run_casadi_sampled(long per, int n, const double *x0, long steps, double t_end,
                               double *x) {
    rk4_run(casadi_held_rhs, casadi_sample, per, n, x0, steps, t_end, x);
}

static void run_hand(int n, const double *x0, long steps, double t_end, double *x) {
    rk4_run(hand_rhs, NULL, 0, n, x0, steps, t_end, x);
}

static int cmp(const void *a, const void *b) {
    double d = *(const double *)a - *(const double *)b;
    return (d > 0) - (d < 0);
}

static int check_work(work_fn work) {
    casadi_int sz_arg, sz_res, sz_iw, sz_w;
    work(&sz_arg, &sz_res, &sz_iw, &sz_w);
    return sz_iw <= 256 && sz_w <= 4096;
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: rk4_driver NAME STEPS T_END REPEATS PER x0...\n");
        return 2;
    }
    const char *name = argv[1];
    int kind; /* 0 continuous CasADi, 1 sampled CasADi, 2 by hand */
    int n;
    int ok = 1;
    if (strcmp(name, "auv") == 0) {
        kind = 0, n = 6, f = auv_rhs, ok = check_work(auv_rhs_work);
    } else if (strcmp(name, "car") == 0) {
        kind = 0, n = 4, f = car_rhs, ok = check_work(car_rhs_work);
    } else if (strcmp(name, "auv_sampled") == 0) {
        kind = 1, n = 6, f = auv_held, coef = auv_coef;
        ok = check_work(auv_held_work) && check_work(auv_coef_work);
    } else if (strcmp(name, "car_sampled") == 0) {
        kind = 1, n = 4, f = car_held, coef = car_coef;
        ok = check_work(car_held_work) && check_work(car_coef_work);
    } else if (strcmp(name, "auv_hand") == 0) {
        kind = 2, n = 6;
    } else {
        fprintf(stderr, "unknown right-hand side %s\n", name);
        return 2;
    }
    if (!ok || argc < 6 + n) {
        fprintf(stderr, "work arrays too small or x0 missing\n");
        return 2;
    }
    long steps = atol(argv[2]);
    double t_end = atof(argv[3]);
    int repeats = atoi(argv[4]);
    long per = atol(argv[5]);
    if (steps < 1 || repeats < 1 || (kind == 1 && per < 1)) {
        fprintf(stderr, "STEPS, REPEATS and (sampled) PER must be positive\n");
        return 2;
    }
    double x0[MAXN];
    for (int i = 0; i < n; i++) x0[i] = atof(argv[6 + i]);
    double *times = malloc(sizeof(double) * repeats);
    double x[MAXN];
    for (int rep = 0; rep < repeats; rep++) {
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        if (kind == 0)
            run_casadi(n, x0, steps, t_end, x);
        else if (kind == 1)
            run_casadi_sampled(per, n, x0, steps, t_end, x);
        else
            run_hand(n, x0, steps, t_end, x);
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
